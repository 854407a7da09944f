#include "blockflow/engine/study/tune.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <climits>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/integers.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/load/values.h"
#include "blockflow/engine/random.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/study/cluster.h"
#include "blockflow/engine/study/diagram_parameters.h"
#include "blockflow/engine/study/study_file.h"

namespace blockflow {

namespace fs = std::filesystem;
using namespace loader_internal;

// ---------------------------------------------------------------------------
// Tuning.

namespace {
TuneSpec LoadTuneSpecFrom(const std::string& path, const YAML::Node& root, DiagnosticList& errors);
}  // namespace

TuneSpec LoadTuneSpec(const std::string& path) {
  DiagnosticList errors;
  const YAML::Node root = ReadStudyFile(path, errors);
  return LoadTuneSpecFrom(path, root, errors);
}

TuneSpec LoadTuneSpecFromString(const std::string& yaml, const std::string& file) {
  DiagnosticList errors;
  const YAML::Node root = ReadStudyText(yaml, file, errors);
  return LoadTuneSpecFrom(file, root, errors);
}

namespace {
TuneSpec LoadTuneSpecFrom(const std::string& path, const YAML::Node& root, DiagnosticList& errors) {
  TuneSpec spec;
  const Origin origin{path};
  const std::string dir = fs::path(path).parent_path().string();
  spec.base = ParseStudy(path, root, "a tune file", {"tune", "objective", "scenarios", "abc"}, errors,
                         [&](const RawEntry& e) {
    if (e.key == "tune") {
      if (!e.value.IsMap() || e.value.size() == 0) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "tune: is a map of block.param: [lower, upper]");
        return;
      }
      for (const RawEntry& p : MapEntries(e.value, origin, "tune", errors)) {
        TuneParameter t;
        t.name = p.key;
        t.loc = p.loc();
        if (PairOf(p.value, origin, "bounds of " + p.key, &t.lower, &t.upper, errors)) {
          if (!(t.lower < t.upper))
            errors.Add(ErrorKind::kOutOfRange, p.value_loc(), "bounds of " + p.key + ": lower must be < upper");
          spec.parameters.push_back(t);
        }
      }
    } else if (e.key == "objective") {
      spec.objective = ParseMeasures(e, false, errors);
    } else if (e.key == "scenarios") {
      if (!e.value.IsSequence()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "scenarios: is a list");
        return;
      }
      for (const YAML::Node& s : e.value) {
        TuneScenario sc;
        if (!s.IsMap()) {
          errors.Add(ErrorKind::kBadValue, LocOf(s, origin), "a scenario is a map {name, set, params, t_end}");
          continue;
        }
        StudyHeader h;
        for (const RawEntry& k : MapEntries(s, origin, "a scenario", errors)) {
          if (k.key != "name" && k.key != "set" && k.key != "params" && k.key != "t_end") {
            errors.Add(ErrorKind::kUnknownKey, k.loc(),
                       "unknown key '" + k.key + "' in a scenario; it has name, set, params, t_end");
            continue;
          }
          ParseStudyKey(k, dir, h, errors);
        }
        sc.name = h.name;
        sc.load = h.load;
        spec.scenarios.push_back(sc);
      }
    } else if (e.key == "abc") {
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "abc: is a map {colony_size, limit, max_cycles, seed}");
        return;
      }
      // Each setting, its range and where it goes.
      struct Setting {
        const char* key;
        long long lo, hi;
        std::function<void(long long)> set;
      };
      const std::vector<Setting> settings = {
          {"colony_size", 4, 10'000, [&](long long v) { spec.abc.colony_size = static_cast<int>(v); }},
          {"limit", 0, 1'000'000'000, [&](long long v) { spec.abc.limit = static_cast<int>(v); }},
          {"max_cycles", 0, 1'000'000'000, [&](long long v) { spec.abc.max_cycles = static_cast<int>(v); }},
          {"max_evaluations", 0, 1'000'000'000'000,
           [&](long long v) { spec.abc.max_evaluations = static_cast<long>(v); }},
          {"seed", 0, kMaxSeed, [&](long long v) { spec.abc.seed = static_cast<std::uint32_t>(v); }},
      };
      for (const RawEntry& k : MapEntries(e.value, origin, "abc", errors)) {
        auto setting = std::find_if(settings.begin(), settings.end(),
                                    [&](const Setting& known) { return k.key == known.key; });
        if (setting == settings.end()) {
          std::vector<std::string> keys;
          for (const Setting& known : settings) keys.push_back(known.key);
          errors.Add(ErrorKind::kUnknownKey, k.loc(),
                     "unknown ABC setting '" + k.key + "'" + DidYouMean(k.key, keys) + "; settings: " + JoinNames(keys));
          continue;
        }
        if (std::optional<long long> v = IntegerOf(k.value, origin, "abc " + k.key, setting->lo, setting->hi, errors))
          setting->set(*v);
      }
    }
  });
  const SourceLoc top = LocOf(root, origin);
  if (spec.parameters.empty()) errors.Add(ErrorKind::kMissingKey, top, "missing 'tune:' (what to tune)");
  if (spec.objective.empty()) errors.Add(ErrorKind::kMissingKey, top, "missing 'objective:'");
  if (spec.scenarios.empty()) spec.scenarios.push_back({"nominal", {}});
  try {
    spec.abc.Validate(std::max<int>(1, static_cast<int>(spec.parameters.size())));
  } catch (const std::invalid_argument& e) {
    errors.Add(ErrorKind::kOutOfRange, top, e.what());
  }
  errors.ThrowIfAny();
  return spec;
}
}  // namespace

namespace {

// One scenario, loaded and ready to evaluate candidates.
struct Evaluator {
  LoadedDiagram loaded;
  std::vector<ParameterRef> refs;  // a diagram parameter's has block -1
  // The diagram parameters tuned (engine/study/diagram_parameters.h), and
  // each one's index in a candidate.
  std::unique_ptr<DiagramParameters> dparams;
  std::vector<size_t> dparam_index;
  std::unique_ptr<MeasureSet> measures;
  std::unique_ptr<BatchRunner> runner;
};

// The parameters of a tune file in one loaded diagram; every problem goes
// to `errors`, citing the parameter's entry.
std::vector<ParameterRef> TunedParameters(const TuneSpec& spec, const Diagram& d, DiagnosticList& errors) {
  std::vector<ParameterRef> refs;
  for (const TuneParameter& p : spec.parameters) {
    if (DiagramParameters::Names(p.name)) {
      refs.push_back(ParameterRef{p.name});
      continue;
    }
    try {
      refs.push_back(FindParameterRef(d, p.name));
    } catch (const std::invalid_argument& e) {
      errors.Add(ErrorKind::kUnknownParameter, p.loc, "cannot tune '" + p.name + "': " + e.what());
    }
  }
  return refs;
}

// Both bounds admitted by the parameter's rule (its constraint is an
// interval, so every value between is too), and no whole number.
void CheckBounds(const TuneSpec& spec, const Diagram& d, const std::vector<ParameterRef>& refs,
                 DiagnosticList& errors) {
  for (size_t j = 0; j < refs.size(); ++j) {
    const TuneParameter& p = spec.parameters[j];
    if (refs[j].block < 0) continue;  // a diagram parameter: CheckDiagramBounds
    const ValueRule& rule = RuleOf(d, refs[j]);
    if (rule.integer) {
      errors.Add(ErrorKind::kBadValue, p.loc,
                 "cannot tune '" + p.name + "': it is a whole number, and the bee colony searches "
                 "real numbers (sweep it on a grid instead)");
      continue;
    }
    for (const auto& [end, value] : {std::pair{"lower", p.lower}, std::pair{"upper", p.upper}})
      if (std::string problem = rule.Check(value); !problem.empty())
        errors.Add(ErrorKind::kOutOfRange, p.loc,
                   "bounds of " + p.name + ": the " + end + " bound " + problem);
  }
}

// A warning for each diagram value outside its bounds: the search starts
// from the nearest bound, and may not find anything as good.
// The diagram parameters' bounds, each with the others at their values:
// what they derive is admitted by every block parameter they reach. Between
// the bounds a candidate's derivation may still be refused (an expression
// need not be monotonic): that run fails, with the reason.
void CheckDiagramBounds(const TuneSpec& spec, const Evaluator& ev, DiagnosticList& errors) {
  const DiagramParameters& dp = *ev.dparams;
  for (size_t k = 0; k < dp.size(); ++k) {
    const TuneParameter& p = spec.parameters[ev.dparam_index[k]];
    for (const auto& [end, value] : {std::pair{"lower", p.lower}, std::pair{"upper", p.upper}}) {
      std::vector<double> values;
      for (size_t i = 0; i < dp.size(); ++i) values.push_back(i == k ? value : dp.nominal(i));
      try {
        dp.Derive(values);
      } catch (const InputError& e) {
        errors.Add(ErrorKind::kOutOfRange, p.loc,
                   "bounds of " + p.name + ": the " + end + " bound " + Number(value) + ": " +
                       (e.diagnostics().empty() ? e.what() : e.diagnostics().front().message));
      } catch (const std::invalid_argument& e) {
        errors.Add(ErrorKind::kOutOfRange, p.loc,
                   "bounds of " + p.name + ": the " + end + " bound " + Number(value) + " " + e.what());
      }
    }
  }
}

// A tuned parameter's value in the diagram: entry `index` (0 when whole).
std::vector<double> DiagramValue(const Evaluator& ev, size_t j) {
  const ParameterRef& r = ev.refs[j];
  if (r.block >= 0) return ev.loaded.diagram->block(r.block).parameter(r.param).value;
  for (size_t k = 0; k < ev.dparam_index.size(); ++k)
    if (ev.dparam_index[k] == j) return {ev.dparams->nominal(k)};
  return {};
}

std::vector<std::string> OutOfBounds(const TuneSpec& spec, const Evaluator& ev) {
  const std::vector<ParameterRef>& refs = ev.refs;
  std::vector<std::string> warnings;
  for (size_t j = 0; j < refs.size(); ++j) {
    const TuneParameter& p = spec.parameters[j];
    const std::vector<double> value = DiagramValue(ev, j);
    for (size_t i = 0; i < value.size(); ++i) {
      if (refs[j].index >= 0 && static_cast<int>(i) != refs[j].index) continue;
      if (value[i] >= p.lower && value[i] <= p.upper) continue;
      warnings.push_back(p.loc.ToString() + ": " + p.name +
                         (refs[j].index < 0 && value.size() > 1 ? "[" + std::to_string(i) + "]" : "") + " is " +
                         Number(value[i]) + " in the diagram, outside its bounds [" + Number(p.lower) + ", " +
                         Number(p.upper) + "]: the search starts from the nearest bound, and the overlay "
                         "keeps the diagram's values unless a candidate does better");
      break;
    }
  }
  return warnings;
}

std::vector<Evaluator> Prepare(const TuneSpec& spec, const BlockRegistry& registry, int threads) {
  std::vector<Evaluator> out;
  for (const TuneScenario& sc : spec.scenarios) {
    Evaluator ev;
    ev.loaded = LoadDiagram(spec.base.diagram, registry, Merge(spec.base.load, sc.load));
    DiagnosticList errors;
    ev.refs = TunedParameters(spec, *ev.loaded.diagram, errors);
    std::vector<std::string> names;
    std::vector<SourceLoc> locs;
    for (size_t j = 0; j < spec.parameters.size(); ++j)
      if (DiagramParameters::Names(spec.parameters[j].name)) {
        names.push_back(spec.parameters[j].name);
        locs.push_back(spec.parameters[j].loc);
        ev.dparam_index.push_back(j);
      }
    ev.dparams = std::make_unique<DiagramParameters>(spec.base.diagram, registry, Merge(spec.base.load, sc.load),
                                                     *ev.loaded.diagram, names, locs, errors);
    // The rules are the block types': the same in every scenario.
    if (out.empty()) CheckBounds(spec, *ev.loaded.diagram, ev.refs, errors);
    if (errors.empty() && !ev.dparams->empty()) CheckDiagramBounds(spec, ev, errors);
    errors.ThrowIfAny();
    ev.measures = std::make_unique<MeasureSet>(*ev.loaded.diagram, spec.objective);
    BatchRunner::Options o;
    o.threads = threads;
    o.simulation = ev.loaded.options;
    // The run with the diagram's own values sets none of them, the others all.
    for (const ParameterRef& ref : ev.refs) DeclareTunable(*ev.loaded.diagram, ref, o.simulation);
    ev.dparams->DeclareTunable(o.simulation);
    o.log = ev.measures->log();
    ev.runner = std::make_unique<BatchRunner>(*ev.loaded.diagram, o);
    out.push_back(std::move(ev));
  }
  return out;
}

// Thrown by the cost of a batch that a request to stop cut short.
struct SearchInterrupted {};

}  // namespace

bool TuneOutcome::nothing_found() const {
  return !std::isfinite(before) && (abc.best.empty() || !std::isfinite(abc.best_cost));
}

TuneOutcome RunTune(const TuneSpec& spec, const BlockRegistry& registry, int threads, bool progress,
                    StudyTransport* ranks) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Evaluator> scenarios = Prepare(spec, registry, threads);
  // Ctrl-C ends the search after the runs in progress, between batches too.
  const InterruptibleScope interruptible;
  TuneOutcome outcome;
  outcome.threads = scenarios[0].runner->threads();
  for (size_t j = 0; j < scenarios[0].refs.size(); ++j)
    outcome.initial.push_back(DiagramValue(scenarios[0], j).at(std::max(0, scenarios[0].refs[j].index)));
  outcome.warnings = OutOfBounds(spec, scenarios[0]);
  std::vector<double> lower, upper;
  for (const TuneParameter& p : spec.parameters) {
    lower.push_back(p.lower);
    upper.push_back(p.upper);
  }
  // The cost of a batch: every candidate on every scenario. Progress is
  // reported for the whole search: its evaluations as ABC plans them.
  double best_so_far = INFINITY;
  const int sources = spec.abc.colony_size / 2;
  long planned = (1 + sources + static_cast<long>(spec.abc.max_cycles) * 2 * sources) *
                 static_cast<long>(scenarios.size());
  if (spec.abc.max_evaluations > 0)
    planned = std::min(planned, (1 + spec.abc.max_evaluations) * static_cast<long>(scenarios.size()));
  long runs_done = 0;
  BatchRunner::Progress overall =
      progress ? StderrProgress("tune " + fs::path(spec.base.file).stem().string(), [&] { return best_so_far; })
               : nullptr;
  // What the search has found in the batches that finished: kept here, for
  // a search cut short by a request to stop.
  AbcResult finished;
  auto cost = [&](const std::vector<std::vector<double>>& candidates, bool own_values) {
    std::vector<double> total(candidates.size(), 0.0);
    long failed = 0;
    for (Evaluator& ev : scenarios) {
      // The candidates' diagram parameters, derived before the batch (one
      // thread, in candidate order); a refusal fails that candidate's run.
      std::vector<std::vector<std::vector<double>>> derived(candidates.size());
      std::vector<std::string> refused(candidates.size());
      if (!own_values && !ev.dparams->empty())
        for (size_t i = 0; i < candidates.size(); ++i) {
          std::vector<double> values;
          for (size_t j : ev.dparam_index) values.push_back(candidates[i][j]);
          try {
            derived[i] = ev.dparams->Derive(values);
          } catch (const InputError& e) {
            refused[i] = e.diagnostics().empty() ? e.what() : e.diagnostics().front().message;
          } catch (const std::invalid_argument& e) {
            refused[i] = e.what();
          }
        }
      auto setup = [&](size_t i, Context& c) {
        if (own_values) return;
        if (!refused[i].empty()) throw std::invalid_argument("the candidate's diagram parameters: " + refused[i]);
        if (!ev.dparams->empty()) ev.dparams->Apply(derived[i], c);
        for (size_t j = 0; j < ev.refs.size(); ++j)
          if (ev.refs[j].block >= 0) SetParameter(c, ev.refs[j], candidates[i][j]);
      };
      auto measure = [&](size_t, const MemorySink& sink) {
        std::vector<double> v = ev.measures->Evaluate(sink);
        return std::vector<double>{std::accumulate(v.begin(), v.end(), 0.0)};
      };
      BatchRunner::Progress report = nullptr;
      if (overall)
        report = [&](const BatchProgress& p) {
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          const size_t done = static_cast<size_t>(runs_done) + p.done;
          // Scouts add a run now and then: never show more than planned until the end.
          overall({std::min<size_t>(done, planned - 1), static_cast<size_t>(planned), seconds});
        };
      std::vector<RunOutcome> runs = ranks ? RunOnRanks(*ranks, *ev.runner, candidates.size(), setup, measure, report)
                                           : ev.runner->Run(0, candidates.size(), setup, measure, report);
      runs_done += static_cast<long>(candidates.size());
      for (size_t i = 0; i < runs.size(); ++i) {
        if (runs[i].interrupted) throw SearchInterrupted{};
        total[i] += runs[i].ok ? runs[i].values[0] : INFINITY;
        failed += !runs[i].ok;
      }
    }
    if (!own_values) {
      outcome.failed_runs += failed;
      finished.evaluations += static_cast<long>(candidates.size());
      for (size_t i = 0; i < candidates.size(); ++i)
        if (finished.best.empty() || total[i] < finished.best_cost) {
          finished.best = candidates[i];
          finished.best_cost = total[i];
        }
    }
    for (double v : total) best_so_far = std::min(best_so_far, v);
    return total;
  };
  try {
    outcome.before = NAN;
    outcome.before = cost({outcome.initial}, /* own_values = */ true)[0];
    AbcOptions abc = spec.abc;
    abc.initial = outcome.initial;
    outcome.abc = MinimizeAbc(
        lower, upper, [&](const std::vector<std::vector<double>>& c) { return cost(c, false); }, abc,
        [&](const AbcCycle& row) { finished.history.push_back(row); });
  } catch (const SearchInterrupted&) {
    outcome.interrupted = InterruptSignal() != 0 ? InterruptSignal() : SIGINT;
    outcome.abc = finished;
  }
  // Never worse than the diagram's own values.
  outcome.kept_own_values =
      std::isfinite(outcome.before) && (outcome.abc.best.empty() || !(outcome.abc.best_cost <= outcome.before));
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (overall) overall({static_cast<size_t>(planned), static_cast<size_t>(planned), outcome.seconds});
  return outcome;
}

namespace {

// Text of the tune file (paths, set texts) in a comment of the overlay: on
// one line, each control character shown as '?', so that none can end the
// comment and add YAML to the overlay.
std::string OneLine(const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return s;
}

// A word of a shell command as it is shown: bare when it holds only safe
// characters, else in single quotes (a quote written '\'').
std::string ShellWord(const std::string& text) {
  const std::string s = OneLine(text);
  const bool bare = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./=:,+-@%", c) != nullptr;
  });
  if (bare) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string TuneUseCommand(const TuneSpec& spec, const std::string& overlay) {
  std::string c = "blockflow run " + ShellWord(spec.base.diagram);
  for (const std::string& o : spec.base.load.overlay_files) c += " --params " + ShellWord(o);
  c += " --params " + ShellWord(overlay);
  for (const std::string& set : spec.base.load.sets) c += " --set " + ShellWord(set);
  return c;
}

namespace {

// <dir>/<stem>: the tune file's name without .yaml and .tune.
std::string TuneOutputBase(const TuneSpec& spec, const std::string& dir) {
  std::string stem = fs::path(spec.base.file).filename().string();
  for (const char* suffix : {".yaml", ".tune"})
    if (stem.size() > std::strlen(suffix) && stem.compare(stem.size() - std::strlen(suffix), std::strlen(suffix), suffix) == 0)
      stem.resize(stem.size() - std::strlen(suffix));
  return (fs::path(dir) / stem).string();
}

std::vector<LoadOptions> ScenarioLoads(const TuneSpec& spec) {
  std::vector<LoadOptions> loads;
  for (const TuneScenario& sc : spec.scenarios) loads.push_back(sc.load);
  return loads;
}

}  // namespace

std::vector<std::string> TuneOutputPaths(const TuneSpec& spec, const std::string& dir) {
  const std::string base = TuneOutputBase(spec, dir);
  return {base + ".params.yaml", base + ".history.csv", base + ".history.png", base + ".history.gp"};
}

std::vector<std::string> TuneFilesRead(const TuneSpec& spec, const BlockRegistry& registry) {
  return StudyFilesRead(spec.base, registry, ScenarioLoads(spec));
}

void RefuseToOverwriteTuneInputs(const TuneSpec& spec, const std::string& dir) {
  const std::vector<std::string> inputs = StudyInputs(spec.base, ScenarioLoads(spec));
  for (const std::string& path : TuneOutputPaths(spec, dir)) RefuseToOverwriteInput(path, inputs);
}

std::string TuneHistoryPlotScript(const std::string& title, const std::string& csv, const std::string& png) {
  std::ostringstream script;
  script << "set terminal png size 800,480\n"
         << "set output " << GnuplotString(png) << "\n"
         << "set datafile separator ','\nset key autotitle columnhead\n"
         << "set title " << GnuplotString(title) << " noenhanced\n"
         << "set xlabel 'cycle'\nset ylabel 'objective'\nset logscale y\nset grid\n"
         << "plot " << GnuplotString(csv) << " using 1:2 with lines lw 2 title 'best', "
         << "'' using 1:3 with lines title 'mean of the colony'\n";
  return script.str();
}

std::vector<std::string> WriteTuneOutputs(const TuneSpec& spec, const TuneOutcome& outcome,
                                          const BlockRegistry& registry, const std::string& dir) {
  if (outcome.nothing_found())
    throw std::runtime_error(spec.base.name + ": every evaluation failed" +
                             (outcome.interrupted ? " or was interrupted" : "") + "; no overlay is written");
  const std::vector<std::string> paths = TuneOutputPaths(spec, dir);
  const std::string& overlay = paths[0];
  const std::string& history = paths[1];
  const std::string& png = paths[2];
  const std::string& script = paths[3];
  RefuseToOverwriteTuneInputs(spec, dir);
  std::vector<std::string> written;

  // The overlay: every tuned parameter's whole value, by block; the
  // diagram's own values when nothing did better.
  const LoadOptions first = Merge(spec.base.load, spec.scenarios[0].load);
  LoadedDiagram loaded = LoadDiagram(spec.base.diagram, registry, first);
  std::map<std::string, std::map<std::string, std::vector<double>>> blocks;
  std::map<std::string, double> parameters;  // the diagram's own
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
    if (DiagramParameters::Names(spec.parameters[j].name)) {
      parameters[spec.parameters[j].name] = outcome.kept_own_values ? outcome.initial[j] : outcome.abc.best[j];
      continue;
    }
    ParameterRef r = FindParameterRef(*loaded.diagram, spec.parameters[j].name);
    const Block& b = loaded.diagram->block(r.block);
    auto& value = blocks[b.name()][b.parameter(r.param).name];
    if (value.empty()) value = b.parameter(r.param).value;
    if (outcome.kept_own_values) continue;
    if (r.index >= 0) value[r.index] = outcome.abc.best[j];
    else std::fill(value.begin(), value.end(), outcome.abc.best[j]);
  }
  const long cycles = outcome.abc.history.empty() ? 0 : static_cast<long>(outcome.abc.history.size()) - 1;
  {
    std::ostringstream out;
    out << std::setprecision(17);
    out << "# Tuned by `blockflow tune " << OneLine(spec.base.file) << "` (ABC: colony " << spec.abc.colony_size
        << ", " << cycles << " cycles, seed " << spec.abc.seed << ").\n";
    if (outcome.interrupted)
      out << "# Interrupted by " << SignalName(outcome.interrupted) << " after " << cycles << " of "
          << spec.abc.max_cycles << " cycles: the best values so far.\n";
    if (outcome.kept_own_values)
      out << "# No candidate did better than the diagram's own values (objective " << outcome.before
          << "; the best candidate " << outcome.abc.best_cost << "): they are kept.\n";
    else
      out << "# Objective " << outcome.before << " before, " << outcome.abc.best_cost << " after, "
          << outcome.abc.evaluations << " evaluations.\n";
    out << "# Use: " << TuneUseCommand(spec, overlay) << "\n";
    if (!parameters.empty()) out << "parameters:\n";
    for (const auto& [name, value] : parameters) out << "  " << name << ": " << value << "\n";
    if (!blocks.empty()) out << "blocks:\n";
    for (const auto& [block, params] : blocks) {
      out << "  " << block << ":\n";
      for (const auto& [name, value] : params) {
        out << "    " << name << ": [";
        for (size_t i = 0; i < value.size(); ++i) out << (i ? ", " : "") << value[i];
        out << "]\n";
      }
    }
    out << "# History of the search (also in " << fs::path(history).filename().string() << "):\n"
        << "#   cycle, best, mean, evaluations\n";
    for (const AbcCycle& c : outcome.abc.history)
      out << "#   " << c.cycle << ", " << c.best << ", " << c.mean << ", " << c.evaluations << "\n";
    WriteFileAtomically(overlay, out.str());
    written.push_back(overlay);
  }
  // The overlay is accepted by the loader, like any --params file.
  LoadOptions with_overlay = first;
  with_overlay.overlay_files.push_back(overlay);
  try {
    LoadDiagram(spec.base.diagram, registry, with_overlay);
  } catch (const InputError& e) {
    throw std::runtime_error("the tuned overlay " + overlay + " is refused by the loader:\n" + e.what());
  }
  {
    std::ostringstream out;
    out << std::setprecision(17) << "cycle,best,mean,evaluations\n";
    for (const AbcCycle& c : outcome.abc.history)
      out << c.cycle << ',' << c.best << ',' << c.mean << ',' << c.evaluations << '\n';
    WriteFileAtomically(history, out.str());
    written.push_back(history);
  }
  if (!HaveProgram("gnuplot")) {
    written.push_back("(no plot: gnuplot is not installed)");
    return written;
  }
  // gnuplot reads the script we write; the spec's name reaches it only as
  // a string literal.
  WriteFileAtomically(script, TuneHistoryPlotScript("ABC convergence: " + spec.base.name, history, png));
  std::error_code ec;
  fs::remove(png, ec);
  const ProgramResult plotted = RunProgram({"gnuplot", script});
  fs::remove(script, ec);
  if (plotted.ok() && fs::exists(png, ec) && fs::file_size(png, ec) > 0)
    written.push_back(png);
  else
    written.push_back("(no plot: gnuplot failed" +
                      (plotted.error.empty() ? "" : ": " + plotted.error.substr(0, plotted.error.find('\n'))) + ")");
  return written;
}

}  // namespace blockflow
