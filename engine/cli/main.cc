// blockflow: the command line.
//
//   blockflow run DIAGRAM.yaml [--set block.param=value ...] [--params FILE.yaml]
//                              [--t-end T] [--out FILE.csv]
//   blockflow check DIAGRAM.yaml
//   blockflow graph DIAGRAM.yaml --out FIG.svg|png|dot
//   blockflow blocks [TYPE]
//   blockflow test PATH... [--junit FILE.xml] [--update-golden [--golden-dir DIR]]
//   blockflow tune FILE.tune.yaml [--threads N] [--out-dir DIR]
//   blockflow sweep FILE.sweep.yaml [--threads N] [--runs A:B] [--out FILE.csv]
//   blockflow plot FILE.csv --signal NAME ... [--vs FILE2.csv] --out FIG.png|svg
//   blockflow stats FILE.csv --signal NAME [--from T0] [--to T1] [--minus X] [--unit U]
//
// run, check, graph, blocks, test, tune and sweep take --plugin LIB.so
// (repeatable): a shared library of block types (engine/plugin.h); all but
// blocks take --allow-plugins, the consent to load the plugins a diagram
// names (README, "Trust and safety").
//
// Exit codes: 0 success, 1 a simulation failure or a write that failed, 2
// bad input, 128 + the signal after SIGINT (130) or SIGTERM (143).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/cli/commands.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/tools/plot.h"
#include "blockflow/engine/plugin.h"

int main(int argc, char** argv) {
  using namespace blockflow;
  CLI::App app{"blockflow: block-diagram simulation (Simulink semantics, SUNDIALS CVODE)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blockflow 0.1.0");

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate a diagram and write its log as CSV");
  run_cmd->add_option("diagram", run.diagram, "the diagram (YAML)")->required();
  run_cmd->add_option("--set", run.load.sets, "override a parameter: block.param=value (repeatable)");
  run_cmd->add_option("--params", run.load.overlay_files, "a YAML overlay of parameters and blocks (repeatable)");
  run_cmd->add_option("--t-end", run.t_end, "final time in s");
  run_cmd->add_option("--out", run.out, "the CSV to write ('-' for standard output; default out/<diagram>.csv)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "print nothing but errors");

  std::string check_diagram;
  LoadOptions check_load;
  CLI::App* check_cmd = app.add_subcommand("check", "Validate a diagram without running it");
  check_cmd->add_option("diagram", check_diagram, "the diagram (YAML)")->required();
  check_cmd->add_option("--set", check_load.sets, "override a parameter: block.param=value");
  check_cmd->add_option("--params", check_load.overlay_files, "a YAML overlay");

  GraphArgs graph;
  CLI::App* graph_cmd = app.add_subcommand("graph", "Draw a diagram through Graphviz");
  graph_cmd->add_option("diagram", graph.diagram, "the diagram (YAML)")->required();
  graph_cmd->add_option("--out", graph.out, "the picture: .svg or .png (through dot), or .dot (its DOT text)")
      ->required();
  graph_cmd->add_option("--set", graph.load.sets, "override a parameter: block.param=value");
  graph_cmd->add_option("--params", graph.load.overlay_files, "a YAML overlay");

  StatsArgs stats;
  CLI::App* stats_cmd = app.add_subcommand("stats", "AME, STD and RMS of logged signals over a window");
  stats_cmd->add_option("csv", stats.csv, "a CSV written by blockflow run")->required();
  stats_cmd->add_option("--signal", stats.signals, "a column (plant.angles[0]) or a port for all its columns")
      ->required();
  stats_cmd->add_option("--from", stats.from, "window start in s (default: the first row)");
  stats_cmd->add_option("--to", stats.to, "window end in s (default: the last row)");
  stats_cmd->add_option("--minus", stats.minus,
                        "subtract a value (\"57 deg\") or a column; one, or one per column");
  stats_cmd->add_option("--unit", stats.unit, "print in this unit, e.g. deg");
  stats_cmd->add_option("--target", stats.target,
                        "a step's final value (\"57 deg\"): also print rise time (10-90 %), 2 % settling "
                        "time and overshoot; one, or one per column");
  stats_cmd->add_option("--step-time", stats.step_time, "when the step is applied (for the settling time)");
  stats_cmd->add_flag("--csv", stats.as_csv, "print CSV");

  TestArgs test;
  CLI::App* test_cmd = app.add_subcommand("test", "Run diagram tests (*.test.yaml files, or directories of them)");
  test_cmd->add_option("paths", test.paths, "test files or directories")->required();
  test_cmd->add_option("--junit", test.junit, "write JUnit XML here");
  CLI::Option* update_golden =
      test_cmd->add_flag("--update-golden", test.update_golden,
                         "rewrite golden CSVs from this run (only under each test file's directory)");
  test_cmd->add_option("--golden-dir", test.golden_dir,
                       "with --update-golden: also allow writing golden CSVs under this directory")
      ->needs(update_golden);

  TuneArgs tune;
  CLI::App* tune_cmd = app.add_subcommand("tune", "Tune a diagram's parameters with an artificial bee colony");
  tune_cmd->add_option("file", tune.file, "a tune file (YAML)")->required();
  tune_cmd->add_option("--threads", tune.threads, "worker threads (default: all cores)");
  tune_cmd->add_option("--out-dir", tune.out_dir, "where the best values, history and plot go (default out/tune)");
  tune_cmd->add_flag("-q,--quiet", tune.quiet, "no progress bar");

  SweepArgs sweep;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Run a grid or Monte Carlo sweep of a diagram");
  sweep_cmd->add_option("file", sweep.file, "a sweep file (YAML)")->required();
  sweep_cmd->add_option("--threads", sweep.threads, "worker threads (default: all cores)");
  sweep_cmd->add_option("--runs", sweep.runs,
                        "run indices [A, B) as A:B, or A: to the end; digits only (default: all)");
  sweep_cmd->add_option("--out", sweep.out, "the summary CSV (default out/<sweep>.summary.csv)");
  sweep_cmd->add_option("--save-runs", sweep.save_runs, "write each run's CSV into this directory");
  sweep_cmd->add_flag("-q,--quiet", sweep.quiet, "no progress bar");

  PlotRequest plot;
  std::vector<std::string> plot_vs;
  std::string plot_csv;
  CLI::App* plot_cmd = app.add_subcommand("plot", "Plot logged signals over time through gnuplot");
  plot_cmd->add_option("csv", plot_csv, "a CSV written by blockflow run")->required();
  plot_cmd->add_option("--signal", plot.signals, "a column, or a port for all its columns (repeatable)")->required();
  plot_cmd->add_option("--vs", plot_vs, "the same signals from another run (repeatable)");
  plot_cmd->add_option("--label", plot.labels, "a legend label per run, in order (repeatable)");
  plot_cmd->add_option("--out", plot.out, "the figure, .png or .svg")->required();
  plot_cmd->add_option("--title", plot.title, "the title");
  plot_cmd->add_option("--ylabel", plot.ylabel, "the value axis label");
  plot_cmd->add_option("--unit", plot.unit, "show values in this unit, e.g. deg");
  plot_cmd->add_option("--from", plot.from, "start time in s");
  plot_cmd->add_option("--to", plot.to, "end time in s");

  std::string type;
  CLI::App* blocks_cmd = app.add_subcommand("blocks", "List the block types, or describe one");
  blocks_cmd->add_option("type", type, "a block type");

  // Plugins run code: they are loaded only with the user's consent, given
  // on the command line (README, "Trust and safety").
  std::vector<std::string> plugins;
  bool allow_plugins = false;
  for (CLI::App* cmd : {run_cmd, check_cmd, graph_cmd, blocks_cmd, test_cmd, tune_cmd, sweep_cmd})
    cmd->add_option("--plugin", plugins, "a shared library of block types to load (repeatable; its code runs)");
  for (CLI::App* cmd : {run_cmd, check_cmd, graph_cmd, test_cmd, tune_cmd, sweep_cmd})
    cmd->add_flag("--allow-plugins", allow_plugins,
                  "load the plugins (shared libraries, whose code runs) that the diagram names under plugins:");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  InstallInterruptHandlers();
  for (LoadOptions* load : {&run.load, &check_load, &graph.load}) GivePluginConsent(*load, allow_plugins);
  test.allow_plugins = tune.allow_plugins = sweep.allow_plugins = allow_plugins;
  BlockRegistry registry = BuiltinBlockRegistry();
  int code = 0;
  try {
    for (const std::string& plugin : plugins) LoadPlugin(plugin, registry, SourceLoc{"--plugin " + plugin});
    if (*run_cmd) code = RunCommand(run, registry);
    else if (*check_cmd) code = CheckCommand(check_diagram, check_load, registry);
    else if (*graph_cmd) code = GraphCommand(graph, registry);
    else if (*blocks_cmd) code = BlocksCommand(type, registry, std::cout);
    else if (*stats_cmd) code = StatsCommand(stats, std::cout);
    else if (*test_cmd) code = TestCommand(test, registry, std::cout);
    else if (*tune_cmd) code = TuneCommand(tune, registry, std::cout);
    else if (*plot_cmd) {
      plot.csv = {plot_csv};
      plot.csv.insert(plot.csv.end(), plot_vs.begin(), plot_vs.end());
      code = PlotCommand(plot);
    } else if (*sweep_cmd) {
      code = SweepCommand(sweep, registry, std::cout);
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const WriteError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const Interrupted& e) {
    std::cerr << e.what() << "\n";
    return InterruptExitCode(e.signal());
  } catch (const std::exception& e) {
    // A plugin's block may fail in ways the engine does not know.
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  // What went to standard output must have arrived: a full disk or a closed
  // pipe is an error, not a success.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "error: could not write standard output" << (errno ? std::string(": ") + std::strerror(errno) : "")
              << "\n";
    return code == 0 ? 1 : code;
  }
  return code;
}
