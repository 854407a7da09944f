// The subcommands of the blockflow program. Each returns its exit code:
// 0 success, 1 simulation failure, 2 bad input (InputError is thrown).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/tools/plot.h"
#include "blockflow/engine/registry.h"

namespace blockflow {

struct RunArgs {
  std::string diagram;
  LoadOptions load;
  std::optional<double> t_end;
  std::string out;
  std::string format;            // the log's format, "" by the extension (engine/logs/log_formats.h)
  bool quiet = false;
  std::string events;            // the zero-crossing events' CSV ("" none)
  std::string stats = "text";    // text, json (on standard output) or none
  bool check_tolerance = false;  // rerun at tolerances / 10 and report the difference
  std::string library;           // --compiled-library: run with this compiled library
};

// The user's word on plugins, as the command line gives it: `allow` is
// --allow-plugins; each plugin a diagram names is announced on stderr
// before it is loaded.
void GivePluginConsent(LoadOptions& load, bool allow);


int RunCommand(RunArgs args, const BlockRegistry& registry);
int CheckCommand(const std::string& diagram, const LoadOptions& load, const BlockRegistry& registry);

// `blockflow compile DIAGRAM -o LIB.so`: the diagram's compiled schedule as
// a library (docs/compiled.md), and its source with --source.
struct CompileArgs {
  std::string diagram;
  LoadOptions load;
  std::string out;
  std::string source;
};
int CompileCommand(const CompileArgs& args, const BlockRegistry& registry, std::ostream& os);

struct GraphArgs {
  std::string diagram;
  LoadOptions load;
  std::string out;  // .svg, .png or .dot
};

// 0 when the picture is written; 2 when dot is missing (or the diagram is
// bad: InputError); 1 when dot fails.
int GraphCommand(const GraphArgs& args, const BlockRegistry& registry);
struct StatsArgs {
  std::string csv;
  std::vector<std::string> signals;  // columns, or a port name for all its columns
  std::vector<std::string> minus;    // a number, a quantity or a column; one, or one per column
  std::optional<double> from, to;
  std::string unit;                  // print in this unit (e.g. deg)
  std::vector<std::string> target;   // step targets: also rise, settling time and overshoot
  double step_time = 0.0;            // when the step is applied
  bool as_csv = false;               // machine-readable output
};

int StatsCommand(const StatsArgs& args, std::ostream& os);

// Sets the request's stacked panels from `--panel SIGNAL[,SIGNAL...]`
// entries, in order, after the panel of its --signal entries when there
// are any; the first panel keeps --ylabel and --reference. Nothing when
// there is no --panel. Throws InputError for an empty signal ("a,,b").
void SetPlotPanels(PlotRequest& request, const std::vector<std::string>& panels);

// Draws the plot; 0 when it is written, 1 when gnuplot is missing or fails.
int PlotCommand(const PlotRequest& request);

struct TestArgs {
  std::vector<std::string> paths;  // test files or directories
  std::string junit;               // JUnit XML to write
  bool update_golden = false;
  std::string golden_dir;          // with update_golden: golden files may also go under it
  bool allow_plugins = false;      // load the plugins the diagrams name (--allow-plugins)
  bool compiled = false;           // run compiled (--compiled)
};

// 0 when every expectation holds, 1 when one fails (or the JUnit report
// cannot be written), 2 on bad input (a --junit that is one of the inputs
// among it), 128 + the signal when interrupted (the results and the JUnit
// report of what ran are still written).
int TestCommand(const TestArgs& args, const BlockRegistry& registry, std::ostream& os);

struct TuneArgs {
  std::string file;
  int threads = 0;
  std::string out_dir = "out/tune";
  bool quiet = false;
  bool allow_plugins = false;  // load the plugins the diagram names (--allow-plugins)
  bool compiled = false;       // run compiled (--compiled)
  bool mpi = false;            // share each cycle's runs among MPI ranks (--mpi; also when mpirun started it)
};
int TuneCommand(const TuneArgs& args, const BlockRegistry& registry, std::ostream& os);

struct SweepArgs {
  std::string file;
  int threads = 0;
  std::string runs;  // "A:B" (a range of run indices), or all
  std::string out;   // the summary: .csv (default out/<sweep>.summary.csv), .mat or .h5
  std::string save_runs;  // a directory for one log per run
  std::string format;     // the run logs' format ("" the summary's: csv, or .mat/.h5 by --out)
  bool quiet = false;
  bool allow_plugins = false;  // load the plugins the diagram names (--allow-plugins)
  bool compiled = false;       // run compiled (--compiled)
  bool mpi = false;            // share the runs among MPI ranks (--mpi; also when mpirun started it)
};
int SweepCommand(const SweepArgs& args, const BlockRegistry& registry, std::ostream& os);

// Inside a catch: says on stderr what escaped a command and returns its
// exit code: 2 bad input, 1 a write that failed or a failure the engine
// does not know (a plugin's), 128 + the signal when interrupted.
int ReportEscaped();

// `blockflow sweep merge FILE.sweep.yaml SHARD.csv...` (MergeSweepShards).
struct SweepMergeArgs {
  std::string file;                 // the sweep file the shards ran
  std::vector<std::string> shards;  // their CSV summaries
  std::string runs;                 // "A:B": the runs merged, or all
  std::string out;                  // as SweepArgs::out
  bool allow_plugins = false;
};
int SweepMergeCommand(const SweepMergeArgs& args, const BlockRegistry& registry, std::ostream& os);

// The types, one type's reference, or (markdown) docs/blocks.md.
int BlocksCommand(const std::string& type, const BlockRegistry& registry, std::ostream& os, bool markdown = false);
// The solver options.
int SolversCommand(std::ostream& os);

}  // namespace blockflow
