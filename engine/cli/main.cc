// blockflow: the command line.
//
//   blockflow run DIAGRAM.yaml [--set block.param=value ...] [--params FILE.yaml]
//                              [--t-end T] [--log block.port ...] [--out FILE.csv|mat|h5] [--format F]
//   blockflow check DIAGRAM.yaml
//   blockflow graph DIAGRAM.yaml --out FIG.svg|png|dot
//   blockflow blocks [TYPE] [--markdown]
//   blockflow solvers
//   blockflow test PATH... [--junit FILE.xml] [--update-golden [--golden-dir DIR]]
//   blockflow tune FILE.tune.yaml [--threads N] [--out-dir DIR]
//   blockflow sweep FILE.sweep.yaml [--threads N] [--runs A:B] [--out FILE.csv|mat|h5]
//                                   [--save-runs DIR [--format F]]
//   blockflow sweep merge FILE.sweep.yaml SHARD.csv... [--runs A:B] [--out FILE.csv|mat|h5]
//   mpirun -np N blockflow sweep|tune FILE ...   (the ranks share the runs, docs/cluster.md)
//   blockflow plot FILE.csv --signal NAME ... [--panel NAME,NAME ...] [--reference NAME]
//                           [--legend TEXT ...] [--steps NAME] [--logx] [--logy]
//                           [--vs FILE2.csv] --out FIG.png|svg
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

#include "blockflow/engine/cli/commands.h"
#include "blockflow/engine/cli/program.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/tools/plot.h"
#include "blockflow/engine/plugin.h"

namespace blockflow {
namespace {

// Every subcommand's arguments, as the command line fills them.
struct Arguments {
  RunArgs run;
  std::string check_diagram;
  LoadOptions check_load;
  GraphArgs graph;
  CompileArgs compile;
  StatsArgs stats;
  TestArgs test;
  TuneArgs tune;
  SweepArgs sweep;
  SweepMergeArgs sweep_merge;
  PlotRequest plot;
  std::string plot_csv;
  std::vector<std::string> plot_vs;
  std::vector<std::string> plot_panels;
  std::string block_type;
  bool markdown = false;
  std::vector<std::string> plugins;
  bool allow_plugins = false;
  bool compiled = false;
};

// The subcommands, once declared.
struct Subcommands {
  CLI::App *run, *compile, *check, *graph, *stats, *test, *tune, *sweep, *sweep_merge, *plot, *blocks, *solvers;
};

// --set and --params, for every command that loads one diagram.
void AddLoadOptions(CLI::App& cmd, LoadOptions& load) {
  cmd.add_option("--set", load.sets, "override a parameter: block.param=value (repeatable)");
  cmd.add_option("--params", load.overlay_files, "a YAML overlay of parameters and blocks (repeatable)");
}

CLI::App* DeclareRun(CLI::App& app, RunArgs& run) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate a diagram and write its log (CSV, MAT or HDF5)");
  cmd->add_option("diagram", run.diagram, "the diagram (YAML)")->required();
  AddLoadOptions(*cmd, run.load);
  cmd->add_option("--t-end", run.t_end, "final time in s");
  cmd->add_option("--log", run.load.log,
                  "a port to log, block.port, in place of the diagram's log: list (repeatable)");
  cmd->add_option("--out", run.out,
                  "the log to write: .csv ('-' for standard output; default out/<diagram>.csv), .mat or .h5");
  cmd->add_option("--format", run.format,
                  "the log's format, when not by --out's extension: csv, mat (= mat73), mat73, mat5 or h5");
  cmd->add_flag("-q,--quiet", run.quiet, "print nothing but errors");
  cmd->add_option("--events", run.events,
                  "write the zero-crossing events (t, block, function, direction) to this CSV");
  cmd->add_option("--stats", run.stats,
                  "the solver's statistics: text (on standard error, the default), json (on standard output) "
                  "or none")
      ->check(CLI::IsMember({"text", "json", "none"}));
  cmd->add_flag("--check-tolerance", run.check_tolerance,
                "run again with rtol and atol (or a fixed step h) divided by 10 and report the largest "
                "difference of the logged signals");
  cmd->add_option("--compiled-library", run.library,
                  "run with this library, written by blockflow compile for this diagram (refused otherwise)");
  cmd->footer("Solvers and their options: blockflow solvers; set one with --set solver.type=ode45, "
              "--set solver.rtol=1e-8 (docs/solvers.md).");
  return cmd;
}

CLI::App* DeclareCompile(CLI::App& app, CompileArgs& compile) {
  CLI::App* cmd = app.add_subcommand("compile", "Compile a diagram's schedule into a shared library (docs/compiled.md)");
  cmd->add_option("diagram", compile.diagram, "the diagram (YAML)")->required();
  AddLoadOptions(*cmd, compile.load);
  cmd->add_option("-o,--out", compile.out, "the library to write (LIB.so)")->required();
  cmd->add_option("--source", compile.source, "also write the generated C++ here");
  return cmd;
}

CLI::App* DeclareCheck(CLI::App& app, Arguments& a) {
  CLI::App* cmd = app.add_subcommand("check", "Validate a diagram without running it");
  cmd->add_option("diagram", a.check_diagram, "the diagram (YAML)")->required();
  AddLoadOptions(*cmd, a.check_load);
  return cmd;
}

CLI::App* DeclareGraph(CLI::App& app, GraphArgs& graph) {
  CLI::App* cmd = app.add_subcommand("graph", "Draw a diagram through Graphviz");
  cmd->add_option("diagram", graph.diagram, "the diagram (YAML)")->required();
  cmd->add_option("--out", graph.out, "the picture: .svg or .png (through dot), or .dot (its DOT text)")
      ->required();
  AddLoadOptions(*cmd, graph.load);
  return cmd;
}

CLI::App* DeclareStats(CLI::App& app, StatsArgs& stats) {
  CLI::App* cmd = app.add_subcommand("stats", "AME, STD and RMS of logged signals over a window");
  cmd->add_option("csv", stats.csv, "a CSV written by blockflow run")->required();
  cmd->add_option("--signal", stats.signals, "a column (plant.angles[0]) or a port for all its columns")
      ->required();
  cmd->add_option("--from", stats.from, "window start in s (default: the first row)");
  cmd->add_option("--to", stats.to, "window end in s (default: the last row)");
  cmd->add_option("--minus", stats.minus, "subtract a value (\"57 deg\") or a column; one, or one per column");
  cmd->add_option("--unit", stats.unit, "print in this unit, e.g. deg");
  cmd->add_option("--target", stats.target,
                  "a step's final value (\"57 deg\"): also print rise time (10-90 %), 2 % settling "
                  "time and overshoot; one, or one per column");
  cmd->add_option("--step-time", stats.step_time, "when the step is applied (for the settling time)");
  cmd->add_flag("--csv", stats.as_csv, "print CSV");
  return cmd;
}

CLI::App* DeclareTest(CLI::App& app, TestArgs& test) {
  CLI::App* cmd = app.add_subcommand("test", "Run diagram tests (*.test.yaml files, or directories of them)");
  cmd->add_option("paths", test.paths, "test files or directories")->required();
  cmd->add_option("--junit", test.junit, "write JUnit XML here");
  CLI::Option* update_golden =
      cmd->add_flag("--update-golden", test.update_golden,
                    "rewrite golden CSVs from this run (only under each test file's directory)");
  cmd->add_option("--golden-dir", test.golden_dir,
                  "with --update-golden: also allow writing golden CSVs under this directory")
      ->needs(update_golden);
  return cmd;
}

CLI::App* DeclareTune(CLI::App& app, TuneArgs& tune) {
  CLI::App* cmd = app.add_subcommand("tune", "Tune a diagram's parameters with an artificial bee colony");
  cmd->add_option("file", tune.file, "a tune file (YAML)")->required();
  cmd->add_option("--threads", tune.threads, "worker threads (default: all cores)");
  cmd->add_option("--out-dir", tune.out_dir, "where the best values, history and plot go (default out/tune)");
  cmd->add_flag("-q,--quiet", tune.quiet, "no progress bar");
  cmd->add_flag("--mpi", tune.mpi,
                "share each cycle's evaluations among the ranks of an MPI job (the default when mpirun "
                "started it; docs/cluster.md)");
  return cmd;
}

CLI::App* DeclareSweep(CLI::App& app, SweepArgs& sweep) {
  CLI::App* cmd = app.add_subcommand("sweep", "Run a grid or Monte Carlo sweep of a diagram");
  // Required unless `merge` follows (checked in RunChosen).
  cmd->add_option("file", sweep.file, "a sweep file (YAML)");
  cmd->add_option("--threads", sweep.threads, "worker threads (default: all cores)");
  cmd->add_option("--runs", sweep.runs, "run indices [A, B) as A:B, or A: to the end; digits only (default: all)");
  cmd->add_option("--out", sweep.out,
                  "the summary: .csv (default out/<sweep>.summary.csv), .mat or .h5 (by its extension)");
  cmd->add_option("--save-runs", sweep.save_runs, "write each run's log into this directory");
  cmd->add_option("--format", sweep.format,
                  "the run logs' format: csv, mat (= mat73), mat73, mat5 or h5 (default: the summary's); "
                  "a .mat summary takes its MAT version");
  cmd->add_flag("-q,--quiet", sweep.quiet, "no progress bar");
  cmd->add_flag("--mpi", sweep.mpi,
                "share the runs among the ranks of an MPI job (the default when mpirun started it; "
                "docs/cluster.md)");
  return cmd;
}

CLI::App* DeclareSweepMerge(CLI::App& sweep, SweepMergeArgs& merge) {
  CLI::App* cmd = sweep.add_subcommand(
      "merge", "Join the summaries of a sweep's shards (--runs A:B) into the summary of one run of them all");
  cmd->add_option("file", merge.file, "the sweep file (YAML) the shards ran")->required();
  cmd->add_option("shards", merge.shards, "the shards' CSV summaries, in any order")->required();
  cmd->add_option("--runs", merge.runs, "the runs [A, B) to merge as A:B, or A: to the end (default: all)");
  cmd->add_option("--out", merge.out,
                  "the summary: .csv (default out/<sweep>.summary.csv), .mat or .h5 (by its extension)");
  return cmd;
}

CLI::App* DeclarePlot(CLI::App& app, Arguments& a) {
  PlotRequest& plot = a.plot;
  CLI::App* cmd = app.add_subcommand("plot", "Plot logged signals over time through gnuplot");
  cmd->add_option("csv", a.plot_csv, "a CSV written by blockflow run")->required();
  cmd->add_option("--signal", plot.signals, "a column, or a port for all its columns (repeatable)");
  cmd->add_option("--panel", a.plot_panels,
                  "a stacked panel of signals, SIGNAL[,SIGNAL...], under the --signal panel if any (repeatable)");
  cmd->add_option("--reference", plot.references,
                  "a column or port drawn dashed in the first panel, the reference (repeatable)");
  cmd->add_option("--legend", plot.legend,
                  "the key's name of each line of the first run, in order (repeatable; default: the columns)");
  cmd->add_option("--steps", plot.steps,
                  "draw this signal as steps (held columns are found in the data; repeatable)");
  cmd->add_flag("--logx", plot.logx, "a log time axis");
  cmd->add_flag("--logy", plot.logy, "log value axes");
  cmd->add_option("--vs", a.plot_vs, "the same signals from another run (repeatable)");
  cmd->add_option("--label", plot.labels, "a legend label per run, in order (repeatable)");
  cmd->add_option("--out", plot.out, "the figure, .png or .svg")->required();
  cmd->add_option("--title", plot.title, "the title");
  cmd->add_option("--ylabel", plot.ylabel, "the value axis label (of the first panel)");
  cmd->add_option("--unit", plot.unit, "show values in this unit, e.g. deg (every panel)");
  cmd->add_option("--from", plot.from, "start time in s");
  cmd->add_option("--to", plot.to, "end time in s");
  return cmd;
}

CLI::App* DeclareBlocks(CLI::App& app, Arguments& a) {
  CLI::App* cmd = app.add_subcommand("blocks", "List the block types, or describe one");
  cmd->add_option("type", a.block_type, "a block type");
  cmd->add_flag("--markdown", a.markdown, "write the reference of every type and solver option (docs/blocks.md)");
  return cmd;
}

// Plugins run code: they are loaded only with the user's consent, given on
// the command line (README, "Trust and safety").
void DeclarePluginOptions(const Subcommands& c, Arguments& a) {
  for (CLI::App* cmd : {c.run, c.test, c.tune, c.sweep})
    cmd->add_flag("--compiled", a.compiled,
                  "run the diagram compiled to machine code (the same results; compiled once per diagram "
                  "structure and cached, docs/compiled.md)");
  for (CLI::App* cmd : {c.run, c.compile, c.check, c.graph, c.blocks, c.test, c.tune, c.sweep, c.sweep_merge})
    cmd->add_option("--plugin", a.plugins, "a shared library of block types to load (repeatable; its code runs)");
  for (CLI::App* cmd : {c.run, c.compile, c.check, c.graph, c.test, c.tune, c.sweep, c.sweep_merge})
    cmd->add_flag("--allow-plugins", a.allow_plugins,
                  "load the plugins (shared libraries, whose code runs) that the diagram names under plugins:");
}

Subcommands Declare(CLI::App& app, Arguments& a) {
  Subcommands c;
  c.run = DeclareRun(app, a.run);
  c.compile = DeclareCompile(app, a.compile);
  c.check = DeclareCheck(app, a);
  c.graph = DeclareGraph(app, a.graph);
  c.stats = DeclareStats(app, a.stats);
  c.test = DeclareTest(app, a.test);
  c.tune = DeclareTune(app, a.tune);
  c.sweep = DeclareSweep(app, a.sweep);
  c.sweep_merge = DeclareSweepMerge(*c.sweep, a.sweep_merge);
  c.plot = DeclarePlot(app, a);
  c.blocks = DeclareBlocks(app, a);
  c.solvers = app.add_subcommand("solvers", "The solvers and the options of a diagram's solver: section");
  DeclarePluginOptions(c, a);
  return c;
}

// Runs the subcommand chosen; its exit code.
int RunChosen(const Subcommands& c, Arguments& a, BlockRegistry registry) {
  for (LoadOptions* load : {&a.run.load, &a.check_load, &a.graph.load, &a.compile.load})
    GivePluginConsent(*load, a.allow_plugins);
  a.test.allow_plugins = a.tune.allow_plugins = a.sweep.allow_plugins = a.sweep_merge.allow_plugins =
      a.allow_plugins;
  a.run.load.compiled = a.compiled;
  a.test.compiled = a.tune.compiled = a.sweep.compiled = a.compiled;
  for (const std::string& plugin : a.plugins) LoadPlugin(plugin, registry, SourceLoc{"--plugin " + plugin});
  if (*c.run) return RunCommand(a.run, registry);
  if (*c.compile) return CompileCommand(a.compile, registry, std::cout);
  if (*c.check) return CheckCommand(a.check_diagram, a.check_load, registry);
  if (*c.graph) return GraphCommand(a.graph, registry);
  if (*c.blocks) return BlocksCommand(a.block_type, registry, std::cout, a.markdown);
  if (*c.solvers) return SolversCommand(std::cout);
  if (*c.stats) return StatsCommand(a.stats, std::cout);
  if (*c.test) return TestCommand(a.test, registry, std::cout);
  if (*c.tune) return TuneCommand(a.tune, registry, std::cout);
  if (*c.sweep_merge) return SweepMergeCommand(a.sweep_merge, registry, std::cout);
  if (*c.sweep) {
    if (a.sweep.file.empty())
      throw InputError(ErrorKind::kMissingKey, SourceLoc{"sweep"}, "a sweep file is required: blockflow sweep FILE.sweep.yaml");
    return SweepCommand(a.sweep, registry, std::cout);
  }
  a.plot.csv = {a.plot_csv};
  a.plot.csv.insert(a.plot.csv.end(), a.plot_vs.begin(), a.plot_vs.end());
  SetPlotPanels(a.plot, a.plot_panels);
  return PlotCommand(a.plot);
}

// What went to standard output must have arrived: a full disk or a closed
// pipe is an error, not a success.
int CheckStandardOutput(int code) {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "error: could not write standard output" << (errno ? std::string(": ") + std::strerror(errno) : "")
              << "\n";
    return code == 0 ? 1 : code;
  }
  return code;
}

}  // namespace

int BlockflowMain(int argc, char** argv, BlockRegistry registry) {
  CLI::App app{"blockflow: block-diagram simulation (Simulink semantics, SUNDIALS CVODE)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blockflow 0.1.0");
  Arguments arguments;
  const Subcommands subcommands = Declare(app, arguments);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  InstallInterruptHandlers();
  int code = 0;
  try {
    code = RunChosen(subcommands, arguments, std::move(registry));
  } catch (...) {
    return ReportEscaped();
  }
  return CheckStandardOutput(code);
}

}  // namespace blockflow
