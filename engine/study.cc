#include "engine/study.h"

#include <algorithm>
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

#include "engine/external.h"
#include "engine/files.h"
#include "engine/integers.h"
#include "engine/interrupt.h"
#include "engine/loader_values.h"
#include "engine/random.h"
#include "engine/signal_ref.h"
#include "engine/study_file.h"

namespace blockflow {

namespace fs = std::filesystem;
using namespace loader_internal;

namespace {

std::string Suggestion(const std::string& name, const std::vector<std::string>& known) {
  std::string close = ClosestName(name, known);
  return close.empty() ? "" : " (did you mean '" + close + "'?)";
}

std::string List(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// A number (with units and expressions) from a node, or NaN with a diagnostic.
double NumberOf(const YAML::Node& node, const Origin& origin, const std::string& what,
                DiagnosticList& errors) {
  ParamValue v;
  if (!NodeToValue(node, origin, "any", Scope{}, what, &v, errors)) return NAN;
  if (v.shape == ParamValue::Shape::kString || v.size() != 1 || !std::isfinite(v.data[0])) {
    errors.Add(ErrorKind::kBadValue, LocOf(node, origin), what + ": expected a finite number");
    return NAN;
  }
  return v.data[0];
}

// A whole number in [lo, hi] from a node, or nothing with a diagnostic
// (the range is checked before any conversion).
std::optional<long long> IntegerOf(const YAML::Node& node, const Origin& origin, const std::string& what,
                                   long long lo, long long hi, DiagnosticList& errors) {
  const double v = NumberOf(node, origin, what, errors);
  if (!std::isfinite(v)) return std::nullopt;
  std::optional<long long> n = ExactInteger(v, lo, hi);
  if (!n) {
    std::ostringstream os;
    os << std::setprecision(17) << what << " must be a whole number in [" << lo << ", " << hi << "], got " << v;
    errors.Add(ErrorKind::kOutOfRange, LocOf(node, origin), os.str());
  }
  return n;
}

constexpr long long kMaxSeed = 4294967295LL;  // seeds are in [0, 2^32)

// A number as the messages print it.
std::string Number(double v) {
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}

// A pair [a, b] of numbers.
bool PairOf(const YAML::Node& node, const Origin& origin, const std::string& what, double* a,
            double* b, DiagnosticList& errors) {
  if (!node.IsSequence() || node.size() != 2) {
    errors.Add(ErrorKind::kBadValue, LocOf(node, origin), what + ": expected [a, b]");
    return false;
  }
  *a = NumberOf(node[0], origin, what, errors);
  *b = NumberOf(node[1], origin, what, errors);
  return std::isfinite(*a) && std::isfinite(*b);
}

const std::vector<std::string> kMeasureKinds = {"itae", "final", "ame", "std", "rms"};

Measure ParseMeasure(const YAML::Node& node, const Origin& origin, bool named,
                     DiagnosticList& errors) {
  Measure m;
  m.loc = LocOf(node, origin);
  if (!node.IsMap() || node.size() == 0) {
    errors.Add(ErrorKind::kBadValue, m.loc,
               "a measure is a map such as {itae: plant.angles, reference: ref.y}");
    return m;
  }
  std::vector<RawEntry> entries = MapEntries(node, origin, "a measure", errors);
  // The kind is the key that names the signal; `name` may come first.
  bool have_kind = false;
  for (const RawEntry& e : entries) {
    auto kind = std::find(kMeasureKinds.begin(), kMeasureKinds.end(), e.key);
    if (kind != kMeasureKinds.end()) {
      if (have_kind) errors.Add(ErrorKind::kBadValue, e.loc(), "a measure has one kind");
      have_kind = true;
      m.kind = static_cast<Measure::Kind>(kind - kMeasureKinds.begin());
      m.signal = e.value.IsScalar() ? e.value.Scalar() : "";
      if (m.name.empty()) m.name = e.key + " " + m.signal;
      continue;
    }
    if (e.key == "name" && named) m.name = e.value.IsScalar() ? e.value.Scalar() : "";
    else if (e.key == "reference" || e.key == "minus") m.reference = e.value.IsScalar() ? e.value.Scalar() : "";
    else if (e.key == "control") m.control = e.value.IsScalar() ? e.value.Scalar() : "";
    else if (e.key == "w1") m.w1 = NumberOf(e.value, origin, "w1", errors);
    else if (e.key == "w2") m.w2 = NumberOf(e.value, origin, "w2", errors);
    else if (e.key == "weight") m.weight = NumberOf(e.value, origin, "weight", errors);
    else if (e.key == "from") m.from = NumberOf(e.value, origin, "from", errors);
    else if (e.key == "to") m.to = NumberOf(e.value, origin, "to", errors);
    else {
      std::vector<std::string> keys = {"reference", "minus", "control", "w1", "w2", "weight", "from", "to"};
      if (named) keys.push_back("name");
      keys.insert(keys.end(), kMeasureKinds.begin(), kMeasureKinds.end());
      errors.Add(ErrorKind::kUnknownKey, e.loc(),
                 "unknown key '" + e.key + "' in a measure" + Suggestion(e.key, keys) +
                     "; a measure starts with one of: " + List(kMeasureKinds));
    }
  }
  if (!have_kind)
    errors.Add(ErrorKind::kMissingKey, m.loc, "a measure needs one of: " + List(kMeasureKinds));
  return m;
}

std::vector<Measure> ParseMeasures(const RawEntry& e, bool named, DiagnosticList& errors) {
  std::vector<Measure> out;
  if (!e.value.IsSequence() || e.value.size() == 0) {
    errors.Add(ErrorKind::kBadValue, e.value_loc(), e.key + ": is a list of measures");
    return out;
  }
  for (const YAML::Node& n : e.value) out.push_back(ParseMeasure(n, e.origin, named, errors));
  return out;
}

// Header keys, then the study's own; reports unknown keys.
template <class F>
StudyBase ParseStudy(const std::string& path, const YAML::Node& root, const std::string& what,
                     const std::vector<std::string>& own_keys, DiagnosticList& errors, F&& own) {
  StudyBase base;
  base.file = path;
  const std::string dir = fs::path(path).parent_path().string();
  StudyHeader header;
  std::vector<std::string> keys = StudyKeys();
  keys.insert(keys.end(), own_keys.begin(), own_keys.end());
  for (const RawEntry& e : MapEntries(root, Origin{path}, what, errors)) {
    if (ParseStudyKey(e, dir, header, errors)) continue;
    if (std::find(own_keys.begin(), own_keys.end(), e.key) != own_keys.end()) {
      own(e);
      continue;
    }
    errors.Add(ErrorKind::kUnknownKey, e.loc(),
               "unknown key '" + e.key + "'" + Suggestion(e.key, keys) + "; " + what + " has: " + List(keys));
  }
  const SourceLoc top = LocOf(root, Origin{path});
  if (!header.has_format) errors.Add(ErrorKind::kFileFormat, top, "missing 'file_format: 1'");
  if (!header.has_diagram) errors.Add(ErrorKind::kMissingKey, top, "missing 'diagram:'");
  base.name = header.name.empty() ? fs::path(path).filename().string() : header.name;
  base.diagram = header.diagram;
  base.load = header.load;
  return base;
}

LoadOptions Merge(const LoadOptions& a, const LoadOptions& b) {
  LoadOptions m = a;
  m.sets.insert(m.sets.end(), b.sets.begin(), b.sets.end());
  m.overlay_files.insert(m.overlay_files.end(), b.overlay_files.begin(), b.overlay_files.end());
  if (b.t_end) m.t_end = b.t_end;
  return m;
}

// Columns of the log a Simulator writes for `log`, by port.
struct LogLayout {
  std::vector<PortRef> ports;
  std::vector<int> offset;  // first column of each port
  int columns = 0;
  int Add(const Diagram& d, PortRef p) {
    for (size_t i = 0; i < ports.size(); ++i)
      if (ports[i] == p) return offset[i];
    ports.push_back(p);
    offset.push_back(columns);
    columns += d.block(p.block).output(p.port).width;
    return offset.back();
  }
};

// "plant.angles" (every channel) or "plant.angles[1]" -> log columns.
std::vector<int> Resolve(const Diagram& d, const std::string& signal, const SourceLoc& loc,
                         LogLayout& layout, DiagnosticList& errors) {
  std::string why;
  const std::optional<SignalRef> ref = ParseSignalRef(signal, &why);
  if (!ref) {
    errors.Add(ErrorKind::kBadValue, loc, why);
    return {};
  }
  const int b = d.FindBlock(ref->block);
  const int p = b < 0 ? -1 : d.block(b).FindOutput(ref->port);
  if (p < 0) {
    errors.Add(ErrorKind::kUnknownPort, loc, "'" + signal + "' is not an output of the diagram");
    return {};
  }
  const int width = d.block(b).output(p).width;
  if (ref->index >= width) {
    errors.Add(ErrorKind::kUnknownPort, loc, "'" + signal + "': the port has " + std::to_string(width) + " channels");
    return {};
  }
  const int first = layout.Add(d, {b, p});
  std::vector<int> cols;
  for (int i = 0; i < width; ++i)
    if (ref->index < 0 || i == ref->index) cols.push_back(first + i);
  return cols;
}

// Mean and (population) standard deviation, by two passes: the
// deviations are summed once the mean is known, so that a spread small
// against the mean (1e9 +- 1) keeps its digits, where the mean of the
// squares minus the squared mean cancels to nothing. NaN for no values.
std::pair<double, double> MeanAndStd(const std::vector<double>& values) {
  if (values.empty()) return {NAN, NAN};
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double dev = 0;
  for (double v : values) dev += (v - mean) * (v - mean);
  return {mean, std::sqrt(dev / n)};
}

}  // namespace

MeasureSet::MeasureSet(const Diagram& diagram, const std::vector<Measure>& measures)
    : measures_(measures) {
  DiagnosticList errors;
  LogLayout layout;
  for (const Measure& m : measures_) {
    Columns c;
    c.signal = Resolve(diagram, m.signal, m.loc, layout, errors);
    if (!m.reference.empty()) {
      c.reference = Resolve(diagram, m.reference, m.loc, layout, errors);
      if (!c.reference.empty() && c.reference.size() != c.signal.size())
        errors.Add(ErrorKind::kWidthMismatch, m.loc,
                   "'" + m.reference + "' has " + std::to_string(c.reference.size()) +
                       " channels and '" + m.signal + "' " + std::to_string(c.signal.size()));
    }
    if (!m.control.empty()) c.control = Resolve(diagram, m.control, m.loc, layout, errors);
    columns_.push_back(std::move(c));
  }
  errors.ThrowIfAny();
  log_ = layout.ports;
}

std::vector<double> MeasureSet::Evaluate(const MemorySink& sink) const {
  const std::vector<double>& t = sink.times();
  std::vector<double> out;
  for (size_t k = 0; k < measures_.size(); ++k) {
    const Measure& m = measures_[k];
    const Columns& c = columns_[k];
    const double from = m.from.value_or(-INFINITY), to = m.to.value_or(INFINITY);
    auto inside = [&](size_t r) {
      return (t[r] >= from || SameHit(t[r], from)) && (t[r] <= to || SameHit(t[r], to));
    };
    auto error = [&](size_t r, size_t ch) {
      return sink.value(r, c.signal[ch]) - (c.reference.empty() ? 0.0 : sink.value(r, c.reference[ch]));
    };
    double value = 0.0;
    if (t.empty()) throw std::invalid_argument("the run logged nothing");
    if (m.kind == Measure::Kind::kFinal) {
      for (int col : c.signal) value += sink.value(t.size() - 1, col);
    } else if (m.kind == Measure::Kind::kItae) {
      for (size_t r = 1; r < t.size(); ++r) {
        if (!inside(r) || !inside(r - 1)) continue;
        const double dt = t[r] - t[r - 1];
        for (size_t ch = 0; ch < c.signal.size(); ++ch)
          value += m.w1 * 0.5 * dt * (t[r] * std::fabs(error(r, ch)) + t[r - 1] * std::fabs(error(r - 1, ch)));
        // The control is held from one sample to the next.
        for (int col : c.control) value += m.w2 * dt * sink.value(r - 1, col) * sink.value(r - 1, col);
      }
    } else {
      std::vector<double> window;
      for (size_t ch = 0; ch < c.signal.size(); ++ch) {
        window.clear();
        for (size_t r = 0; r < t.size(); ++r)
          if (inside(r)) window.push_back(error(r, ch));
        if (window.empty()) throw std::invalid_argument(m.name + ": no sample in the window");
        const auto [mean, sd] = MeanAndStd(window);
        double sq = 0;
        for (double e : window) sq += e * e;
        if (m.kind == Measure::Kind::kAme) value += std::fabs(mean);
        else if (m.kind == Measure::Kind::kRms) value += std::sqrt(sq / static_cast<double>(window.size()));
        else value += sd;
      }
    }
    out.push_back(m.weight * value);
  }
  return out;
}

// ---------------------------------------------------------------------------
// Tuning.

TuneSpec LoadTuneSpec(const std::string& path) {
  DiagnosticList errors;
  YAML::Node root = ReadStudyFile(path, errors);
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
                     "unknown ABC setting '" + k.key + "'" + Suggestion(k.key, keys) + "; settings: " + List(keys));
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

namespace {

// One scenario, loaded and ready to evaluate candidates.
struct Evaluator {
  LoadedDiagram loaded;
  std::vector<ParameterRef> refs;
  std::unique_ptr<MeasureSet> measures;
  std::unique_ptr<BatchRunner> runner;
};

// The parameters of a tune file in one loaded diagram; every problem goes
// to `errors`, citing the parameter's entry.
std::vector<ParameterRef> TunedParameters(const TuneSpec& spec, const Diagram& d, DiagnosticList& errors) {
  std::vector<ParameterRef> refs;
  for (const TuneParameter& p : spec.parameters) {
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
std::vector<std::string> OutOfBounds(const TuneSpec& spec, const Diagram& d,
                                     const std::vector<ParameterRef>& refs) {
  std::vector<std::string> warnings;
  for (size_t j = 0; j < refs.size(); ++j) {
    const TuneParameter& p = spec.parameters[j];
    const std::vector<double>& value = d.block(refs[j].block).parameter(refs[j].param).value;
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
    // The rules are the block types': the same in every scenario.
    if (out.empty()) CheckBounds(spec, *ev.loaded.diagram, ev.refs, errors);
    errors.ThrowIfAny();
    ev.measures = std::make_unique<MeasureSet>(*ev.loaded.diagram, spec.objective);
    BatchRunner::Options o;
    o.threads = threads;
    o.simulation = ev.loaded.options;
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

TuneOutcome RunTune(const TuneSpec& spec, const BlockRegistry& registry, int threads, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Evaluator> scenarios = Prepare(spec, registry, threads);
  // Ctrl-C ends the search after the runs in progress, between batches too.
  const InterruptibleScope interruptible;
  TuneOutcome outcome;
  outcome.threads = scenarios[0].runner->threads();
  const Diagram& first = *scenarios[0].loaded.diagram;
  for (const ParameterRef& r : scenarios[0].refs)
    outcome.initial.push_back(first.block(r.block).parameter(r.param).value.at(std::max(0, r.index)));
  outcome.warnings = OutOfBounds(spec, first, scenarios[0].refs);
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
      auto setup = [&](size_t i, Context& c) {
        if (own_values) return;
        for (size_t j = 0; j < ev.refs.size(); ++j) SetParameter(c, ev.refs[j], candidates[i][j]);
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
      std::vector<RunOutcome> runs = ev.runner->Run(0, candidates.size(), setup, measure, report);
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

std::vector<std::string> StudyInputs(const StudyBase& base, const std::vector<LoadOptions>& more) {
  std::vector<std::string> inputs = {base.file, base.diagram};
  inputs.insert(inputs.end(), base.load.overlay_files.begin(), base.load.overlay_files.end());
  for (const LoadOptions& load : more)
    inputs.insert(inputs.end(), load.overlay_files.begin(), load.overlay_files.end());
  return inputs;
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
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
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
    out << "# Tuned by `blockflow tune " << spec.base.file << "` (ABC: colony " << spec.abc.colony_size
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
    out << "# Use: blockflow run " << spec.base.diagram << " --params " << overlay << "\n"
        << "blocks:\n";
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

// ---------------------------------------------------------------------------
// Sweeps.

SweepSpec LoadSweepSpec(const std::string& path) {
  DiagnosticList errors;
  YAML::Node root = ReadStudyFile(path, errors);
  SweepSpec spec;
  const Origin origin{path};
  bool have_grid = false, have_mc = false;
  spec.base = ParseStudy(path, root, "a sweep file",
                         {"grid", "monte_carlo", "noise", "metrics", "save_runs", "seed"}, errors,
                         [&](const RawEntry& e) {
    if (e.key == "grid") {
      have_grid = true;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "grid: is a map of block.param: values");
        return;
      }
      for (const RawEntry& a : MapEntries(e.value, origin, "grid", errors)) {
        SweepAxis axis;
        axis.name = a.key;
        axis.loc = a.loc();
        if (a.value.IsSequence()) {
          for (const YAML::Node& v : a.value) axis.values.push_back(NumberOf(v, origin, a.key, errors));
        } else if (a.value.IsMap() && a.value["from"] && a.value["to"] && a.value["count"]) {
          const double from = NumberOf(a.value["from"], origin, a.key + " from", errors);
          const double to = NumberOf(a.value["to"], origin, a.key + " to", errors);
          const std::optional<long long> count =
              IntegerOf(a.value["count"], origin, a.key + " count", 1, kMaxAxisValues, errors);
          if (!count) continue;
          for (long long i = 0; i < *count; ++i)
            axis.values.push_back(*count == 1 ? from
                                              : from + (to - from) * static_cast<double>(i) /
                                                           static_cast<double>(*count - 1));
        } else {
          errors.Add(ErrorKind::kBadValue, a.value_loc(),
                     a.key + ": expected a list of values or {from, to, count}");
          continue;
        }
        if (axis.values.empty()) errors.Add(ErrorKind::kBadValue, a.value_loc(), a.key + ": no values");
        spec.grid.push_back(axis);
      }
    } else if (e.key == "monte_carlo") {
      have_mc = true;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "monte_carlo: is a map {runs, seed, parameters}");
        return;
      }
      for (const RawEntry& k : MapEntries(e.value, origin, "monte_carlo", errors)) {
        if (k.key == "runs") {
          if (std::optional<long long> runs = IntegerOf(k.value, origin, "runs", 1, kMaxSweepRuns, errors))
            spec.runs = static_cast<size_t>(*runs);
        } else if (k.key == "seed") {
          if (std::optional<long long> seed = IntegerOf(k.value, origin, "seed", 0, kMaxSeed, errors))
            spec.seed = static_cast<std::uint32_t>(*seed);
        } else if (k.key == "parameters") {
          if (!k.value.IsMap()) {
            errors.Add(ErrorKind::kBadValue, k.value_loc(), "parameters: is a map of block.param: distribution");
            continue;
          }
          for (const RawEntry& p : MapEntries(k.value, origin, "parameters", errors)) {
            SweepDraw d;
            d.name = p.key;
            d.loc = p.loc();
            YAML::Node dist = p.value;
            bool scale = false;
            if (dist.IsMap() && dist.size() == 1 && dist["scale"]) {
              scale = true;
              dist = dist["scale"];
            }
            if (dist.IsMap() && dist.size() == 1 && dist["uniform"]) {
              d.kind = scale ? SweepDraw::Kind::kScaleUniform : SweepDraw::Kind::kUniform;
              if (!PairOf(dist["uniform"], origin, p.key + " uniform", &d.a, &d.b, errors)) continue;
              if (!(d.a <= d.b)) {
                errors.Add(ErrorKind::kOutOfRange, LocOf(dist["uniform"], origin),
                           p.key + " uniform: [a, b] needs a <= b, got [" + Number(d.a) + ", " + Number(d.b) + "]");
                continue;
              }
            } else if (dist.IsMap() && dist.size() == 1 && dist["normal"]) {
              d.kind = scale ? SweepDraw::Kind::kScaleNormal : SweepDraw::Kind::kNormal;
              if (!PairOf(dist["normal"], origin, p.key + " normal", &d.a, &d.b, errors)) continue;
              if (!(d.b >= 0)) {
                errors.Add(ErrorKind::kOutOfRange, LocOf(dist["normal"], origin),
                           p.key + " normal: [mean, std] needs std >= 0, got " + Number(d.b));
                continue;
              }
            } else {
              errors.Add(ErrorKind::kBadValue, p.value_loc(),
                         p.key + ": expected {uniform: [a, b]}, {normal: [mean, std]} or "
                                 "{scale: {uniform: [a, b]}} (nominal * (1 + draw))");
              continue;
            }
            spec.draws.push_back(d);
          }
        } else {
          errors.Add(ErrorKind::kUnknownKey, k.loc(),
                     "unknown key '" + k.key + "' in monte_carlo; it has runs, seed, parameters");
        }
      }
    } else if (e.key == "noise") {
      spec.noise_loc = e.loc();
      const std::string v = e.value.IsScalar() ? e.value.Scalar() : "";
      if (v == "per_run") spec.noise_per_run = true;
      else if (v == "fixed") spec.noise_per_run = false;
      else errors.Add(ErrorKind::kBadValue, e.value_loc(), "noise: is per_run or fixed");
    } else if (e.key == "metrics") {
      spec.metrics = ParseMeasures(e, true, errors);
    } else if (e.key == "save_runs") {
      const std::string v = e.value.IsScalar() ? e.value.Scalar() : "";
      if (v == "true" || v == "false") spec.save_runs = v == "true";
      else errors.Add(ErrorKind::kBadValue, e.value_loc(), "save_runs: is true or false");
    } else if (e.key == "seed") {
      if (std::optional<long long> seed = IntegerOf(e.value, origin, "seed", 0, kMaxSeed, errors))
        spec.seed = static_cast<std::uint32_t>(*seed);
    }
  });
  const SourceLoc top = LocOf(root, origin);
  if (!spec.noise_loc.known()) spec.noise_loc = top;
  if (have_grid == have_mc)
    errors.Add(ErrorKind::kMissingKey, top, "a sweep has either grid: or monte_carlo:");
  if (have_mc && spec.runs == 0) errors.Add(ErrorKind::kMissingKey, top, "monte_carlo needs runs:");
  if (have_grid) {
    // The product of the axes, refused before it overflows.
    spec.runs = 1;
    std::string sizes;
    bool too_many = false;
    for (const SweepAxis& a : spec.grid) {
      sizes += (sizes.empty() ? "" : " x ") + std::to_string(a.values.size());
      too_many = too_many || a.values.size() > kMaxSweepRuns / std::max<size_t>(spec.runs, 1);
      if (!too_many) spec.runs *= a.values.size();
    }
    if (too_many)
      errors.Add(ErrorKind::kOutOfRange, top,
                 "the grid has " + sizes + " runs, more than the " + std::to_string(kMaxSweepRuns) +
                     " a sweep may hold");
  }
  if (spec.metrics.empty()) errors.Add(ErrorKind::kMissingKey, top, "missing 'metrics:'");
  errors.ThrowIfAny();
  return spec;
}

std::pair<size_t, size_t> ParseRunRange(const std::string& text, size_t runs) {
  const SourceLoc where{"--runs"};
  const std::string expected = "expected A:B, run indices with 0 <= A < B <= " + std::to_string(runs) +
                               " (A: from A to the end), got '" + text + "'";
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw InputError(ErrorKind::kBadValue, where, expected);
  const long long limit = static_cast<long long>(runs);
  const std::optional<long long> begin = ParseInteger(std::string_view(text).substr(0, colon), 0, limit);
  const std::string_view rest = std::string_view(text).substr(colon + 1);
  const std::optional<long long> end = rest.empty() ? std::optional<long long>(limit) : ParseInteger(rest, 0, limit);
  if (!begin || !end) {
    // Digits that only fall out of range are a range problem, not a typo.
    const bool digits = ParseInteger(std::string_view(text).substr(0, colon), 0, LLONG_MAX) &&
                        (rest.empty() || ParseInteger(rest, 0, LLONG_MAX));
    if (digits)
      throw InputError(ErrorKind::kOutOfRange, where,
                       "the sweep has runs 0 to " + std::to_string(runs - 1) + ", got '" + text + "'");
    throw InputError(ErrorKind::kBadValue, where, expected);
  }
  if (*begin >= *end)
    throw InputError(ErrorKind::kOutOfRange, where, "the range '" + text + "' is empty; " + expected);
  return {static_cast<size_t>(*begin), static_cast<size_t>(*end)};
}

size_t SweepOutcome::failed() const {
  size_t n = 0;
  for (const SweepRun& r : runs) n += !r.outcome.ok;
  return n;
}

namespace {

// The sweep's parameters in the loaded diagram, each cited by its entry.
ParameterRef SweptParameter(const Diagram& d, const std::string& name, const SourceLoc& loc,
                            DiagnosticList& errors) {
  try {
    return FindParameterRef(d, name);
  } catch (const std::invalid_argument& e) {
    errors.Add(ErrorKind::kUnknownParameter, loc, "cannot sweep '" + name + "': " + e.what());
    return ParameterRef{};
  }
}

// Every value a run of the sweep gets, checked against the parameters'
// rules before the first run: the grid's values, each run's draws (the
// first refusal of each column, with how many runs it hits) and each run's
// noise seeds.
class SweepValueCheck {
 public:
  explicit SweepValueCheck(DiagnosticList& errors) : errors_(errors) {}

  void Grid(const Diagram& d, const SweepAxis& axis, const ParameterRef& ref) {
    for (double v : axis.values)
      if (std::string problem = RuleOf(d, ref).Check(v); !problem.empty()) {
        errors_.Add(ErrorKind::kOutOfRange, axis.loc, "grid " + axis.name + ": " + problem);
        return;
      }
  }

  // One column of values (a draw, or a block's noise seed) over the runs.
  void Column(const ValueRule& rule, const std::string& column, const std::string& what,
              const SourceLoc& loc, const std::vector<SweepRun>& runs, const std::function<double(const SweepRun&)>& value) {
    size_t refused = 0;
    const SweepRun* first = nullptr;
    std::string problem;
    for (const SweepRun& r : runs) {
      std::string p = rule.Check(value(r));
      if (p.empty()) continue;
      if (refused++ == 0) {
        first = &r;
        problem = p;
      }
    }
    if (refused == 0) return;
    errors_.Add(ErrorKind::kOutOfRange, loc,
                "run " + std::to_string(first->index) + ": " + what + " " + column + " " + problem +
                    (refused > 1 ? " (and " + std::to_string(refused - 1) + " more of the " +
                                       std::to_string(runs.size()) + " runs)"
                                 : ""));
  }

 private:
  DiagnosticList& errors_;
};

}  // namespace

SweepOutcome RunSweep(const SweepSpec& spec, const BlockRegistry& registry, int threads, size_t begin,
                      size_t end, bool progress, const std::string& runs_dir) {
  const auto start = std::chrono::steady_clock::now();
  end = std::min(end, spec.runs);
  if (begin > end) throw InputError(ErrorKind::kOutOfRange, SourceLoc{"--runs"}, "the range is empty");
  if (end - begin > kMaxRunsPerInvocation)
    throw InputError(ErrorKind::kOutOfRange, SourceLoc{spec.base.file},
                     "runs " + std::to_string(begin) + " to " + std::to_string(end - 1) + " are " +
                         std::to_string(end - begin) + " runs; one invocation runs at most " +
                         std::to_string(kMaxRunsPerInvocation) + " (split the sweep with --runs A:B)");
  LoadedDiagram loaded = LoadDiagram(spec.base.diagram, registry, spec.base.load);
  const Diagram& d = *loaded.diagram;
  DiagnosticList errors;
  std::vector<ParameterRef> axes, draws;
  for (const SweepAxis& a : spec.grid) axes.push_back(SweptParameter(d, a.name, a.loc, errors));
  for (const SweepDraw& dr : spec.draws) draws.push_back(SweptParameter(d, dr.name, dr.loc, errors));
  errors.ThrowIfAny();
  for (size_t k = 0; k < draws.size(); ++k)
    if (RuleOf(d, draws[k]).integer)
      errors.Add(ErrorKind::kBadValue, spec.draws[k].loc,
                 "cannot draw '" + spec.draws[k].name + "' from a distribution: it is a whole number "
                 "(sweep it on a grid instead)");
  errors.ThrowIfAny();
  MeasureSet measures(d, spec.metrics);
  std::vector<PortRef> log = measures.log();
  if (!runs_dir.empty())
    for (const PortRef& p : loaded.log_signals)
      if (std::find(log.begin(), log.end(), p) == log.end()) log.push_back(p);

  SweepOutcome outcome;
  for (const SweepAxis& a : spec.grid) outcome.parameter_columns.push_back(a.name);
  // A whole parameter drawn at random gets one draw per entry.
  struct Column { size_t draw; int index; };
  std::vector<Column> draw_columns;
  for (size_t k = 0; k < spec.draws.size(); ++k) {
    const ParameterRef& r = draws[k];
    const std::vector<double>& nominal = d.block(r.block).parameter(r.param).value;
    if (r.index >= 0) {
      draw_columns.push_back({k, r.index});
      outcome.parameter_columns.push_back(spec.draws[k].name);
    } else {
      for (size_t i = 0; i < nominal.size(); ++i) {
        draw_columns.push_back({k, static_cast<int>(i)});
        outcome.parameter_columns.push_back(spec.draws[k].name + (nominal.size() > 1 ? "[" + std::to_string(i) + "]" : ""));
      }
    }
  }
  for (const Measure& m : spec.metrics) outcome.metric_names.push_back(m.name);
  std::vector<int> seeded;  // blocks with a `seed` parameter: noise sources
  for (int b = 0; b < d.num_blocks(); ++b)
    if (d.block(b).FindParameter("seed") >= 0) seeded.push_back(b);

  // A run's parameter values depend on its index only.
  auto values_of = [&](size_t index, std::uint32_t run_seed) {
    std::vector<double> v;
    size_t rest = index;
    std::vector<double> grid_values(spec.grid.size());
    for (size_t a = spec.grid.size(); a-- > 0;) {
      grid_values[a] = spec.grid[a].values[rest % spec.grid[a].values.size()];
      rest /= spec.grid[a].values.size();
    }
    v = grid_values;
    PortableRandom random(run_seed);
    for (const Column& col : draw_columns) {
      const SweepDraw& dr = spec.draws[col.draw];
      const ParameterRef& r = draws[col.draw];
      const double nominal = d.block(r.block).parameter(r.param).value.at(col.index);
      double x = 0;
      switch (dr.kind) {
        case SweepDraw::Kind::kUniform: x = dr.a + (dr.b - dr.a) * random.Uniform(); break;
        case SweepDraw::Kind::kNormal: x = dr.a + dr.b * random.Normal(); break;
        case SweepDraw::Kind::kScaleUniform: x = nominal * (1 + dr.a + (dr.b - dr.a) * random.Uniform()); break;
        case SweepDraw::Kind::kScaleNormal: x = nominal * (1 + dr.a + dr.b * random.Normal()); break;
      }
      v.push_back(x);
    }
    return v;
  };
  const size_t n = end - begin;
  outcome.planned = n;
  outcome.runs.resize(n);
  for (size_t i = 0; i < n; ++i) {
    SweepRun& run = outcome.runs[i];
    run.index = begin + i;
    run.seed = SeedForRun(spec.seed, run.index);
    run.values = values_of(run.index, run.seed);
  }
  // Every value checked before the first run.
  SweepValueCheck check(errors);
  for (size_t k = 0; k < axes.size(); ++k) check.Grid(d, spec.grid[k], axes[k]);
  for (size_t c = 0; c < draw_columns.size(); ++c) {
    const size_t column = spec.grid.size() + c;
    check.Column(RuleOf(d, draws[draw_columns[c].draw]), outcome.parameter_columns[column], "the draw of",
                 spec.draws[draw_columns[c].draw].loc, outcome.runs,
                 [&](const SweepRun& r) { return r.values[column]; });
  }
  if (spec.noise_per_run)
    for (int b : seeded) {
      const ParameterDecl& seed = d.block(b).parameter(d.block(b).FindParameter("seed"));
      check.Column(seed.rule, d.block(b).name() + ".seed", "the noise seed", spec.noise_loc, outcome.runs,
                   [&](const SweepRun& r) { return static_cast<double>(SeedForRun(r.seed, b)); });
    }
  errors.ThrowIfAny();

  auto setup = [&](size_t index, Context& c) {
    const SweepRun& run = outcome.runs[index - begin];
    size_t k = 0;
    for (; k < axes.size(); ++k) SetParameter(c, axes[k], run.values[k]);
    for (const Column& col : draw_columns) {
      ParameterRef r = draws[col.draw];
      r.index = col.index;
      SetParameter(c, r, run.values[k++]);
    }
    if (spec.noise_per_run)
      for (int b : seeded)
        c.SetParameterElement(b, d.block(b).FindParameter("seed"), 0, SeedForRun(run.seed, b));
  };
  // A run's CSV that cannot be written does not lose its metrics: the
  // failure is kept for the command to report.
  std::mutex save_mutex;
  auto save = [&](size_t index, const MemorySink& sink) {
    const std::string path = (fs::path(runs_dir) / ("run_" + std::to_string(index) + ".csv")).string();
    try {
      CsvSink csv(path);
      csv.Begin(sink.columns());
      std::vector<double> row(sink.columns().size());
      for (size_t r = 0; r < sink.num_rows(); ++r) {
        for (size_t c = 0; c < row.size(); ++c) row[c] = sink.value(r, c);
        csv.Record(sink.times()[r], row.data(), static_cast<int>(row.size()));
      }
      csv.Finish("");
    } catch (const WriteError& e) {
      std::lock_guard<std::mutex> lock(save_mutex);
      if (outcome.save_failures++ == 0) outcome.save_failure = e.what();
    }
  };
  auto measure = [&](size_t index, const MemorySink& sink) {
    std::vector<double> values = measures.Evaluate(sink);
    if (!runs_dir.empty()) save(index, sink);
    return values;
  };
  if (!runs_dir.empty()) {
    std::error_code ec;
    fs::create_directories(runs_dir, ec);
    if (ec) throw WriteError(runs_dir, "cannot create the directory: " + ec.message());
  }
  BatchRunner::Options o;
  o.threads = threads;
  o.simulation = loaded.options;
  o.log = log;
  BatchRunner runner(d, o);
  std::vector<RunOutcome> results =
      runner.Run(begin, end, setup, measure,
                 progress ? StderrProgress("sweep " + fs::path(spec.base.file).stem().string()) : nullptr);
  for (size_t i = 0; i < n; ++i) outcome.runs[i].outcome = std::move(results[i]);
  // Interrupted runs are neither results nor failures: only the finished
  // ones are kept.
  const auto unfinished = std::remove_if(outcome.runs.begin(), outcome.runs.end(),
                                         [](const SweepRun& r) { return r.outcome.interrupted; });
  if (unfinished != outcome.runs.end()) {
    outcome.runs.erase(unfinished, outcome.runs.end());
    outcome.interrupted = InterruptSignal() != 0 ? InterruptSignal() : SIGINT;
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

void WriteSweepSummary(const SweepOutcome& outcome, const std::string& path) {
  std::ostringstream out;
  out << std::setprecision(17) << "run,seed";
  for (const std::string& c : outcome.parameter_columns) out << ',' << c;
  for (const std::string& m : outcome.metric_names) out << ',' << m;
  out << ",status\n";
  for (const SweepRun& r : outcome.runs) {
    out << r.index << ',' << r.seed;
    for (double v : r.values) out << ',' << v;
    for (size_t m = 0; m < outcome.metric_names.size(); ++m)
      out << ',' << (r.outcome.ok ? r.outcome.values[m] : NAN);
    std::string status = r.outcome.ok ? "ok" : "failed: " + r.outcome.failure;
    std::replace(status.begin(), status.end(), '"', '\'');
    std::replace(status.begin(), status.end(), '\n', ' ');
    out << ",\"" << status << "\"\n";
  }
  if (outcome.interrupted)
    out << "# stopped: interrupted by " << SignalName(outcome.interrupted) << " after " << outcome.runs.size()
        << " of " << outcome.planned << " runs\n";
  WriteFileAtomically(path, out.str());
}

void PrintSweepAggregate(const SweepOutcome& outcome, std::ostream& os) {
  os << outcome.runs.size() << " runs, " << outcome.failed() << " failed, " << std::setprecision(3)
     << outcome.seconds << " s\n";
  os << std::left << std::setw(24) << "metric" << std::right << std::setw(14) << "mean" << std::setw(14)
     << "std" << std::setw(14) << "min" << std::setw(14) << "max" << std::setw(12) << "worst run" << "\n";
  std::vector<double> values;
  for (size_t m = 0; m < outcome.metric_names.size(); ++m) {
    double lo = INFINITY, hi = -INFINITY;
    size_t worst = 0;
    values.clear();
    for (const SweepRun& r : outcome.runs) {
      if (!r.outcome.ok) continue;
      const double v = r.outcome.values[m];
      values.push_back(v);
      lo = std::min(lo, v);
      if (v > hi) {
        hi = v;
        worst = r.index;
      }
    }
    const auto [mean, sd] = MeanAndStd(values);
    if (values.empty()) lo = hi = NAN;
    os << std::left << std::setw(24) << outcome.metric_names[m] << std::right << std::setprecision(6)
       << std::setw(14) << mean << std::setw(14) << sd << std::setw(14) << lo << std::setw(14) << hi
       << std::setw(12) << (values.empty() ? "-" : std::to_string(worst)) << "\n";
  }
}

}  // namespace blockflow
