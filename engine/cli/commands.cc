#include "blockflow/engine/cli/commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "blockflow/engine/study/test_runner.h"
#include "blockflow/engine/study/diagram_run.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/tools/graph.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/study/metrics.h"
#include "blockflow/engine/tools/plot.h"
#include "blockflow/engine/tools/reference.h"
#include "blockflow/engine/units.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/engine/study/cluster.h"
#include "blockflow/engine/study/sweep.h"
#include "blockflow/engine/study/sweep_ranks.h"
#include "blockflow/engine/study/tune.h"
#include "blockflow/engine/study/tolerance_check.h"
#include "blockflow/solvers/solver_options.h"

namespace blockflow {

namespace fs = std::filesystem;

void GivePluginConsent(LoadOptions& load, bool allow) {
  load.allow_plugins = allow;
  load.before_plugin = [](const std::string& path, const SourceLoc& named_at) {
    std::cerr << "loading plugin " << path << " (named at " << named_at.ToString() << ")\n";
  };
}

namespace {

// The loader's warnings (direct rate crossings), with their places.
void PrintWarnings(const LoadedDiagram& loaded) {
  for (const Diagnostic& w : loaded.warnings) std::cerr << FormatDiagnostic(w) << "\n";
}

// A JSON string's body: quotes, backslashes and control characters escaped
// (a diagram's name is the user's text).
std::string JsonEscape(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string SolverTypeName(const SolverConfig& config) { return FindSolverOption("type")->get(config); }

std::string DescribeCompiled(const CompiledDiagram& c) {
  std::ostringstream os;
  os << "compiled: " << c.compiled_calls << " of " << c.compiled_calls + c.interpreted_calls
     << " calls of the schedule, ";
  if (c.from_cache) os << "loaded from " << c.path;
  else os << "compiled in " << std::setprecision(3) << c.compile_seconds << " s into " << c.path;
  return os.str();
}

void PrintRunStats(const RunArgs& args, const LoadedDiagram& loaded, const Simulator& sim, double wall,
                   const std::string& out) {
  const SolverStats s = sim.solver_stats();
  const std::string name = loaded.name.empty() ? args.diagram : loaded.name;
  if (args.stats == "json") {
    std::ostringstream os;
    os.precision(17);
    os << "{\"diagram\": \"" << JsonEscape(name) << "\", \"t_end\": " << loaded.options.t_end
       << ", \"solver\": \"" << SolverTypeName(loaded.options.solver) << "\", \"major_steps\": "
       << sim.num_major_steps() << ", \"steps\": " << s.steps << ", \"rhs_evaluations\": "
       << s.rhs_evaluations << ", \"jacobian_evaluations\": " << s.jacobian_evaluations
       << ", \"restarts\": " << s.restarts << ", \"failed_steps\": " << s.failed_steps
       << ", \"zero_crossings\": " << s.zero_crossings << ", \"wall_s\": " << wall
       << ", \"compiled\": " << (sim.compiled() ? "true" : "false") << ", \"notes\": \""
       << JsonEscape(sim.solver_notes()) << "\"}\n";
    std::cout << os.str() << std::flush;
    return;
  }
  if (args.stats == "none" || args.quiet) return;
  std::cerr << "ran " << name << " to t = " << loaded.options.t_end << " s: " << sim.num_major_steps()
            << " major steps; " << SolverTypeName(loaded.options.solver) << ": " << s.steps << " steps, "
            << s.rhs_evaluations << " rhs evaluations, " << s.jacobian_evaluations << " Jacobians, "
            << s.restarts << " restarts, " << s.failed_steps << " failed steps, " << s.zero_crossings
            << " zero crossings; " << std::setprecision(3) << wall << " s wall";
  if (out != "-") std::cerr << " -> " << out;
  std::cerr << "\n";
  if (const std::string notes = sim.solver_notes(); !notes.empty()) std::cerr << notes << "\n";
  if (const CompiledDiagram* c = sim.compiled()) std::cerr << DescribeCompiled(*c) << "\n";
}

}  // namespace

int RunCommand(RunArgs args, const BlockRegistry& registry) {
  if (args.t_end) args.load.t_end = args.t_end;
  LoadedDiagram loaded = LoadDiagram(args.diagram, registry, args.load);
  PrintWarnings(loaded);
  std::string out = args.out;
  if (out.empty()) out = (fs::path("out") / fs::path(args.diagram).stem()).string() + ".csv";
  if (out == "-" && args.stats == "json")
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--stats json"},
                     "--stats json writes to standard output, which --out - takes for the log; "
                     "write the log to a file");
  const std::vector<std::string> inputs = InputsOf(loaded, args.load);
  PrepareOutputFile(out, inputs);
  const std::string format = CheckLogFormat(out, args.format);  // refused before the run
  if (!args.events.empty()) {
    if (args.events == out) throw WriteError(args.events, "is the log's file too; name another");
    PrepareOutputFile(args.events, inputs);
  }
  // The simulator (and its solver's memory) first: a failure there leaves
  // an existing log as it was.
  Simulator sim(*loaded.diagram, loaded.options);
  if (!args.library.empty()) {
    try {
      sim.UseCompiled(LoadCompiledDiagram(*loaded.diagram, args.library));
    } catch (const CompileError& e) {
      throw InputError(ErrorKind::kBadValue, SourceLoc{"--compiled-library " + args.library}, e.what());
    }
  }
  std::unique_ptr<LogSink> sink = MakeLogSink(out, format, MetadataOf(loaded));
  MemorySink kept;  // the rows, for --check-tolerance
  TeeSink both(*sink, kept);
  sim.SetLog(loaded.log_signals, args.check_tolerance ? static_cast<LogSink*>(&both) : sink.get());
  EventCsv events;
  if (!args.events.empty()) sim.SetEventLog(&events);
  // The events up to the end, or up to a failure, are written either way.
  auto write_events = [&] {
    if (args.events.empty()) return;
    WriteFileAtomically(args.events, events.text());
    if (!args.quiet) std::cerr << "wrote " << events.count() << " events to " << args.events << "\n";
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    sim.Run();
  } catch (const SimulationError& e) {
    std::cerr << "error: " << e.what() << "\n";
    if (out != "-") std::cerr << "the log up to the failure is in " << out << "\n";
    write_events();
    return 1;
  } catch (const Interrupted& e) {
    std::cerr << e.what() << (out != "-" ? "; the log up to there is in " + out : std::string()) << "\n";
    write_events();
    return InterruptExitCode(e.signal());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_events();
  PrintRunStats(args, loaded, sim, wall, out);
  if (args.check_tolerance) {
    try {
      std::cerr << Describe(CheckTolerance(loaded, kept)) << "\n";
    } catch (const SimulationError& e) {
      std::cerr << "tolerance check: the run with tighter tolerances failed: " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}

int CompileCommand(const CompileArgs& args, const BlockRegistry& registry, std::ostream& os) {
  LoadedDiagram loaded = LoadDiagram(args.diagram, registry, args.load);
  PrintWarnings(loaded);
  const std::vector<std::string> inputs = InputsOf(loaded, args.load);
  PrepareOutputFile(args.out, inputs);
  if (!args.source.empty()) PrepareOutputFile(args.source, inputs);
  CompiledDiagram c;
  try {
    c = CompileDiagramTo(*loaded.diagram, args.out, args.source);
  } catch (const CompileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  os << "wrote " << AbsolutePath(args.out) << ": " << c.compiled_calls << " of "
     << c.compiled_calls + c.interpreted_calls << " calls of the schedule compiled, in " << std::setprecision(3)
     << c.compile_seconds << " s\n";
  if (!args.source.empty()) os << "wrote " << AbsolutePath(args.source) << "\n";
  return 0;
}

int CheckCommand(const std::string& diagram, const LoadOptions& load, const BlockRegistry& registry) {
  LoadedDiagram loaded = LoadDiagram(diagram, registry, load);
  PrintWarnings(loaded);
  const Diagram& d = *loaded.diagram;
  std::cout << diagram << ": ok, " << d.num_blocks() << " blocks, "
            << d.num_continuous_states() << " continuous states, "
            << d.num_discrete_states() << " discrete states, rates:";
  if (d.rates().empty()) std::cout << " none";
  for (const SampleTime& r : d.rates()) std::cout << " " << r.ToString();
  std::cout << "\n";
  return 0;
}

int GraphCommand(const GraphArgs& args, const BlockRegistry& registry) {
  LoadedDiagram loaded = LoadDiagram(args.diagram, registry, args.load);
  RefuseToOverwriteInput(args.out, InputsOf(loaded, args.load));
  try {
    WriteGraph(DiagramDot(loaded), args.out);
  } catch (const MissingProgram& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << args.out << "\n";
  return 0;
}

void SetPlotPanels(PlotRequest& request, const std::vector<std::string>& panels) {
  if (panels.empty()) return;
  request.panels.clear();
  if (!request.signals.empty()) request.panels.push_back({request.signals, request.ylabel, request.references});
  for (const std::string& spec : panels) {
    PlotPanel panel;
    for (size_t start = 0, comma = 0; comma != std::string::npos; start = comma + 1) {
      comma = spec.find(',', start);
      panel.signals.push_back(spec.substr(start, comma == std::string::npos ? comma : comma - start));
    }
    if (std::find(panel.signals.begin(), panel.signals.end(), "") != panel.signals.end())
      throw InputError(ErrorKind::kBadValue, SourceLoc{"--panel " + spec},
                       "a panel is SIGNAL[,SIGNAL...], with no empty signal");
    request.panels.push_back(std::move(panel));
  }
  if (request.signals.empty()) {
    request.panels[0].ylabel = request.ylabel;
    request.panels[0].references = request.references;
  }
}

int PlotCommand(const PlotRequest& request) {
  RefuseToOverwriteInput(request.out, request.csv);
  try {
    Plot(request);
  } catch (const InputError&) {
    throw;
  } catch (const WriteError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << request.out << "\n";
  return 0;
}

namespace {

// A number, a quantity ("57 deg") or nothing.
bool ParseQuantity(const std::string& text, double* value) {
  std::string unit;
  if (!SplitQuantity(text, value, &unit)) return false;
  if (unit.empty()) return true;
  auto u = ParseUnit(unit, nullptr);
  if (!u) return false;
  *value *= u->factor;
  return true;
}

}  // namespace

int StatsCommand(const StatsArgs& args, std::ostream& os) {
  const SourceLoc where{args.csv};
  CsvTable table;
  try {
    table = ReadCsv(args.csv);
  } catch (const std::runtime_error& e) {
    throw InputError(ErrorKind::kBadValue, where, e.what());
  }
  if (table.columns.empty() || table.columns[0] != "t")
    throw InputError(ErrorKind::kBadValue, where, "the first column must be t");
  // A log that ends early says so: the statistics are of the part that ran.
  if (!table.stopped.empty())
    std::cerr << "note: " << args.csv << " ends with '# stopped: " << table.stopped
              << "': the statistics cover the run up to there\n";
  if (table.truncated)
    std::cerr << "note: the last line of " << args.csv
              << " has no line end (its writer was stopped in the middle of it); it was not read\n";
  // Expand each signal to its columns.
  std::vector<int> columns;
  for (const std::string& s : args.signals)
    for (int c : ColumnsOf(table, s, args.csv)) columns.push_back(c);
  if (!args.minus.empty() && args.minus.size() != 1 && args.minus.size() != columns.size())
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--minus"},
                     "give one --minus, or one per column (" + std::to_string(columns.size()) + ")");
  double scale = 1.0;
  if (!args.unit.empty()) {
    std::string err;
    auto u = ParseUnit(args.unit, &err);
    if (!u) throw InputError(ErrorKind::kBadUnit, SourceLoc{"--unit"}, err);
    scale = 1.0 / u->factor;
  }
  if (!args.target.empty() && args.target.size() != 1 && args.target.size() != columns.size())
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--target"},
                     "give one --target, or one per column (" + std::to_string(columns.size()) + ")");
  const std::vector<double>& t = table.data[0];
  const double t0 = args.from.value_or(t.empty() ? 0.0 : t.front());
  const double t1 = args.to.value_or(t.empty() ? 0.0 : t.back());
  const bool step = !args.target.empty();
  const char* sep = args.as_csv ? "," : "";
  auto cell = [&](const std::string& text, int width) {
    if (args.as_csv) os << sep << text;
    else os << std::setw(width) << text;
  };
  auto number = [&](double v) {
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
  };
  if (args.as_csv) os << "signal";
  else os << std::left << std::setw(24) << "signal" << std::right;
  // The statistics are in --unit when it is given, and their heads say so.
  const std::string in_unit = args.unit.empty() ? "" : " (" + args.unit + ")";
  cell("samples", 9);
  for (const char* h : {"AME", "STD", "RMS"}) cell(h + in_unit, 15);
  if (step)
    for (const char* h : {"rise_s", "settling_s", "overshoot_%"}) cell(h, 13);
  os << "\n";
  for (size_t k = 0; k < columns.size(); ++k) {
    const std::vector<double>& y = table.data[columns[k]];
    std::vector<double> e = y;
    if (!args.minus.empty()) {
      const std::string& m = args.minus[args.minus.size() == 1 ? 0 : k];
      double offset = 0.0;
      if (int c = table.Find(m); c >= 0) {
        for (size_t i = 0; i < e.size(); ++i) e[i] -= table.data[c][i];
      } else if (ParseQuantity(m, &offset)) {
        for (double& v : e) v -= offset;
      } else {
        throw InputError(ErrorKind::kBadValue, SourceLoc{"--minus"},
                         "'" + m + "' is neither a number nor a column");
      }
    }
    ErrorStats st;
    try {
      st = WindowStats(t, e, t0, t1);
    } catch (const std::invalid_argument& ex) {
      throw InputError(ErrorKind::kOutOfRange, SourceLoc{"--from/--to"}, ex.what());
    }
    if (args.as_csv) os << table.columns[columns[k]];
    else os << std::left << std::setw(24) << table.columns[columns[k]] << std::right;
    cell(std::to_string(st.samples), 9);
    for (double v : {st.ame, st.std, st.rms}) cell(number(v * scale), 15);
    if (step) {
      double target = 0.0;
      const std::string& text = args.target[args.target.size() == 1 ? 0 : k];
      if (!ParseQuantity(text, &target))
        throw InputError(ErrorKind::kBadValue, SourceLoc{"--target"}, "'" + text + "' is not a number");
      const StepInfo info = MeasureStep(t, y, y.empty() ? 0.0 : y.front(), target, args.step_time);
      for (double v : {info.rise_time, info.settling_time, info.overshoot_percent}) cell(number(v), 13);
    }
    os << "\n";
  }
  return 0;
}

int TestCommand(const TestArgs& args, const BlockRegistry& registry, std::ostream& os) {
  std::vector<std::string> files = FindDiagramTests(args.paths);
  if (files.empty())
    throw InputError(ErrorKind::kIncludeMissing, SourceLoc{},
                     "no *.test.yaml files found in the given paths");
  if (!args.junit.empty()) {
    // Never a report over a test file, its diagram, overlays or goldens:
    // refused before anything runs, as bad input.
    std::vector<std::string> inputs;
    for (const std::string& file : files) {
      std::vector<std::string> more = DiagramTestInputs(file);
      inputs.insert(inputs.end(), more.begin(), more.end());
    }
    try {
      RefuseToOverwriteInput(args.junit, inputs);
    } catch (const WriteError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  DiagramTestOptions options;
  options.update_golden = args.update_golden;
  options.golden_dir = args.golden_dir;
  GivePluginConsent(options.load, args.allow_plugins);
  options.load.compiled = args.compiled;
  const DiagramTestReport report = RunDiagramTests(files, registry, options, os, std::cerr);
  int code = report.ExitCode();
  if (!args.junit.empty()) {
    try {
      WriteJUnit(report.results, args.junit);
      os << "wrote " << AbsolutePath(args.junit) << "\n";
    } catch (const WriteError& e) {
      std::cerr << "error: " << e.what() << "\n";
      code = std::max(code, 1);
    }
  }
  os.flush();
  if (report.interrupted) std::cerr << report.InterruptMessage() << "\n";
  return code;
}

namespace {

// The MPI ranks when mpirun started the program, or `mpi` asks for them
// (docs/cluster.md#mpi); else null.
std::unique_ptr<StudyTransport> Ranks(bool mpi) {
  return mpi || StartedByMpi() ? OpenMpiTransport(nullptr, nullptr) : nullptr;
}

// Inside a catch of what escaped a study's work on a rank: a refusal every
// rank made (RanksDisagree) is said by rank 0 (-1: rethrow), whose exit
// code (2) is the job's, and ends the others quietly (0: mpirun would end
// rank 0 before it spoke if one of them exited with an error first);
// anything else ends the job, whose other ranks would wait for this one
// forever (in MPI_Finalize).
int RankFailure(StudyTransport& ranks) {
  try {
    throw;
  } catch (const RanksDisagree&) {
    return ranks.rank() == 0 ? -1 : 0;
  } catch (...) {
    if (ranks.size() > 1) ranks.Abort(ReportEscaped());
    return -1;
  }
}

}  // namespace

int TuneCommand(const TuneArgs& args, const BlockRegistry& registry, std::ostream& os) {
  TuneSpec spec = LoadTuneSpec(args.file);
  GivePluginConsent(spec.base.load, args.allow_plugins);
  spec.base.load.compiled = args.compiled;
  RefuseToOverwriteTuneInputs(spec, args.out_dir);  // before the search, not after it
  TuneOutcome outcome;
  // Under MPI, rank 0 writes before it says anything: when a rank dies,
  // mpirun kills the others soon after telling them to stop.
  std::optional<std::vector<std::string>> written;
  if (const std::unique_ptr<StudyTransport> ranks = Ranks(args.mpi)) {
    // Every rank runs the search; rank 0 says and writes what it found.
    try {
      CheckSameInputs(*ranks, HashFiles(TuneFilesRead(spec, registry)), args.file);
      outcome = RunTune(spec, registry, args.threads, !args.quiet && ranks->rank() == 0, ranks.get());
    } catch (...) {
      if (const int code = RankFailure(*ranks); code >= 0) return code;
      throw;
    }
    if (ranks->rank() != 0) return 0;
    if (!outcome.nothing_found()) written = WriteTuneOutputs(spec, outcome, registry, args.out_dir);
    os << "ranks: " << ranks->size() << "\n";
  } else {
    outcome = RunTune(spec, registry, args.threads, !args.quiet);
  }
  for (const std::string& w : outcome.warnings) std::cerr << "warning: " << w << "\n";
  if (outcome.nothing_found()) {
    if (outcome.interrupted) {
      std::cerr << "tune interrupted by " << SignalName(outcome.interrupted)
                << " before any evaluation finished; nothing written\n";
      return InterruptExitCode(outcome.interrupted);
    }
    std::cerr << "error: " << spec.base.name << ": every evaluation failed (" << outcome.failed_runs
              << " failed runs, and the diagram's own values); no overlay written\n";
    return 1;
  }
  os << std::setprecision(8) << spec.base.name << ": objective " << outcome.before << " at the diagram's values, "
     << outcome.best_cost() << " tuned; " << outcome.abc.evaluations << " evaluations ("
     << outcome.failed_runs << " failed runs), "
     << std::setprecision(3) << outcome.seconds << " s on " << outcome.threads << " threads\n";
  os << std::setprecision(8);
  if (outcome.kept_own_values) {
    os << "  no candidate did better than the diagram's own values";
    if (!outcome.abc.best.empty()) os << " (the best: " << outcome.abc.best_cost << ")";
    os << ": the overlay keeps them\n";
  }
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
    os << "  " << spec.parameters[j].name << ": " << outcome.initial[j];
    if (!outcome.kept_own_values) os << " -> " << outcome.abc.best[j];
    os << "   (bounds [" << spec.parameters[j].lower << ", " << spec.parameters[j].upper << "])\n";
  }
  if (!written) written = WriteTuneOutputs(spec, outcome, registry, args.out_dir);
  for (const std::string& path : *written) os << (path.starts_with("(") ? "" : "wrote ") << path << "\n";
  if (outcome.interrupted) {
    std::cerr << "tune interrupted by " << SignalName(outcome.interrupted) << " after "
              << (outcome.abc.history.empty() ? 0 : outcome.abc.history.size() - 1) << " of "
              << spec.abc.max_cycles << " cycles; the best values so far are in "
              << TuneOutputPaths(spec, args.out_dir)[0] << "\n";
    return InterruptExitCode(outcome.interrupted);
  }
  return 0;
}

namespace {

// A sweep's summary: `out`, or out/<sweep>.summary.csv.
std::string SummaryPath(const std::string& sweep_file, const std::string& out) {
  if (!out.empty()) return out;
  std::string stem = fs::path(sweep_file).filename().string();
  stem = stem.substr(0, stem.find('.'));
  return "out/" + stem + ".summary.csv";
}

}  // namespace

int SweepCommand(const SweepArgs& args, const BlockRegistry& registry, std::ostream& os) {
  SweepSpec spec = LoadSweepSpec(args.file);
  GivePluginConsent(spec.base.load, args.allow_plugins);
  spec.base.load.compiled = args.compiled;
  size_t begin = 0, end = spec.runs;
  if (!args.runs.empty()) std::tie(begin, end) = ParseRunRange(args.runs, spec.runs);
  const std::string out = SummaryPath(args.file, args.out);
  // Refused before the runs, not after them.
  RefuseToOverwriteInput(out, StudyInputs(spec.base));
  std::string runs_dir = args.save_runs;
  if (runs_dir.empty() && spec.save_runs)
    runs_dir = (fs::path(out).parent_path() / fs::path(out).stem()).string() + ".runs";
  // Formats this build cannot write are refused before the runs.
  const SweepFormats formats = CheckSweepFormats(out, args.format);
  SweepOutcome outcome;
  if (const std::unique_ptr<StudyTransport> transport = Ranks(args.mpi)) {
    // docs/cluster.md#mpi: rank 0 writes; the others run their chunks.
    RankSweepOptions o;
    o.threads = args.threads;
    o.runs_dir = runs_dir;
    o.runs_format = formats.runs;
    o.checkpoint = transport->rank() == 0 ? out : "";
    o.checkpoint_format = formats.summary;
    try {
      CheckSameInputs(*transport, HashFiles(StudyFilesRead(spec.base, registry)), args.file);
      outcome = RunSweepOnRanks(spec, registry, *transport, begin, end, o);  // rank 0 wrote `out`
    } catch (...) {
      if (const int code = RankFailure(*transport); code >= 0) return code;
      throw;
    }
    if (transport->rank() != 0) return 0;
    os << "ranks: " << transport->size() << "\n";
    PrintSweepAggregate(outcome, os);
  } else {
    outcome = RunSweep(spec, registry, args.threads, begin, end, !args.quiet, runs_dir, formats.runs);
    PrintSweepAggregate(outcome, os);
    WriteSweepSummary(outcome, out, formats.summary);
  }
  os << "wrote " << out << "\n";
  if (outcome.interrupted) {
    std::cerr << "sweep interrupted by " << SignalName(outcome.interrupted) << " after " << outcome.runs.size()
              << " of " << outcome.planned << " runs; the finished ones are in " << out << "\n";
    return InterruptExitCode(outcome.interrupted);
  }
  if (!outcome.save_failure.empty()) {
    std::cerr << "error: " << outcome.save_failure
              << (outcome.save_failures > 1 ? " (and " + std::to_string(outcome.save_failures - 1) + " more run files)" : "")
              << "\n";
    return 1;
  }
  if (!outcome.runs.empty() && outcome.failed() == outcome.runs.size()) {
    std::cerr << "error: every run of the sweep failed (run " << outcome.runs[0].index << ": "
              << outcome.runs[0].outcome.failure << ")\n";
    return 1;
  }
  return 0;
}

int ReportEscaped() {
  try {
    throw;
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
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int SweepMergeCommand(const SweepMergeArgs& args, const BlockRegistry& registry, std::ostream& os) {
  SweepSpec spec = LoadSweepSpec(args.file);
  GivePluginConsent(spec.base.load, args.allow_plugins);
  size_t begin = 0, end = spec.runs;
  if (!args.runs.empty()) std::tie(begin, end) = ParseRunRange(args.runs, spec.runs);
  const std::string out = SummaryPath(args.file, args.out);
  // Neither the sweep's files nor a shard is overwritten.
  std::vector<std::string> inputs = StudyInputs(spec.base);
  inputs.insert(inputs.end(), args.shards.begin(), args.shards.end());
  RefuseToOverwriteInput(out, inputs);
  const SweepFormats formats = CheckSweepFormats(out, "");
  const SweepOutcome outcome = MergeSweepShards(spec, registry, args.shards, begin, end);
  PrintSweepAggregate(outcome, os);
  WriteSweepSummary(outcome, out, formats.summary);
  os << "wrote " << out << "\n";
  return 0;
}

int BlocksCommand(const std::string& type, const BlockRegistry& registry, std::ostream& os, bool markdown) {
  if (markdown) {
    if (!type.empty())
      throw InputError(ErrorKind::kBadValue, SourceLoc{"--markdown"}, "--markdown writes every type; give no TYPE");
    os << ReferenceMarkdown(registry);
    return 0;
  }
  if (type.empty()) {
    size_t w = 0;
    for (const std::string& n : registry.TypeNames()) w = std::max(w, n.size());
    for (const std::string& n : registry.TypeNames())
      os << std::left << std::setw(static_cast<int>(w) + 2) << n
         << registry.Find(n)->descriptor.summary << "\n";
    return 0;
  }
  const BlockType* t = registry.Find(type);
  if (!t) {
    throw InputError(ErrorKind::kUnknownBlockType, SourceLoc{},
                     "unknown block type '" + type + "'" +
                         DidYouMean(type, registry.TypeNames()) +
                         "; 'blockflow blocks' lists them");
  }
  PrintBlockReference(t->descriptor, os);
  return 0;
}

int SolversCommand(std::ostream& os) {
  PrintSolverReference(os);
  return 0;
}

}  // namespace blockflow
