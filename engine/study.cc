#include "engine/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>

#include "engine/loader_values.h"
#include "engine/random.h"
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
  std::string path = signal;
  int index = -1;
  if (size_t open = signal.rfind('['); open != std::string::npos && signal.back() == ']') {
    path = signal.substr(0, open);
    index = std::atoi(signal.substr(open + 1).c_str());
  }
  const size_t dot = path.rfind('.');
  const int b = dot == std::string::npos ? -1 : d.FindBlock(path.substr(0, dot));
  const int p = b < 0 ? -1 : d.block(b).FindOutput(path.substr(dot + 1));
  if (p < 0) {
    errors.Add(ErrorKind::kUnknownPort, loc, "'" + signal + "' is not an output of the diagram");
    return {};
  }
  const int width = d.block(b).output(p).width;
  if (index >= width) {
    errors.Add(ErrorKind::kUnknownPort, loc, "'" + signal + "': the port has " + std::to_string(width) + " channels");
    return {};
  }
  const int first = layout.Add(d, {b, p});
  std::vector<int> cols;
  for (int i = 0; i < width; ++i)
    if (index < 0 || i == index) cols.push_back(first + i);
  return cols;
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
      for (size_t ch = 0; ch < c.signal.size(); ++ch) {
        double sum = 0, sq = 0;
        size_t n = 0;
        for (size_t r = 0; r < t.size(); ++r) {
          if (!inside(r)) continue;
          const double e = error(r, ch);
          sum += e;
          sq += e * e;
          ++n;
        }
        if (n == 0) throw std::invalid_argument(m.name + ": no sample in the window");
        const double mean = sum / n;
        if (m.kind == Measure::Kind::kAme) value += std::fabs(mean);
        else if (m.kind == Measure::Kind::kRms) value += std::sqrt(sq / n);
        else value += std::sqrt(std::max(0.0, sq / n - mean * mean));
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
      for (const RawEntry& k : MapEntries(e.value, origin, "abc", errors)) {
        const double v = NumberOf(k.value, origin, "abc " + k.key, errors);
        if (!std::isfinite(v)) continue;
        if (v < 0 || v != std::floor(v)) {
          errors.Add(ErrorKind::kOutOfRange, k.value_loc(), "abc " + k.key + ": expected an integer >= 0");
          continue;
        }
        if (k.key == "colony_size") spec.abc.colony_size = static_cast<int>(v);
        else if (k.key == "limit") spec.abc.limit = static_cast<int>(v);
        else if (k.key == "max_cycles") spec.abc.max_cycles = static_cast<int>(v);
        else if (k.key == "max_evaluations") spec.abc.max_evaluations = static_cast<long>(v);
        else if (k.key == "seed") spec.abc.seed = static_cast<std::uint32_t>(v);
        else {
          const std::vector<std::string> keys = {"colony_size", "limit", "max_cycles", "max_evaluations", "seed"};
          errors.Add(ErrorKind::kUnknownKey, k.loc(),
                     "unknown ABC setting '" + k.key + "'" + Suggestion(k.key, keys) + "; settings: " + List(keys));
        }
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

std::vector<Evaluator> Prepare(const TuneSpec& spec, const BlockRegistry& registry, int threads) {
  std::vector<Evaluator> out;
  for (const TuneScenario& sc : spec.scenarios) {
    Evaluator ev;
    ev.loaded = LoadDiagram(spec.base.diagram, registry, Merge(spec.base.load, sc.load));
    DiagnosticList errors;
    for (const TuneParameter& p : spec.parameters) {
      try {
        ev.refs.push_back(FindParameterRef(*ev.loaded.diagram, p.name));
      } catch (const std::invalid_argument& e) {
        errors.Add(ErrorKind::kUnknownParameter, SourceLoc{spec.base.file},
                   "cannot tune '" + p.name + "': " + e.what());
      }
    }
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

}  // namespace

TuneOutcome RunTune(const TuneSpec& spec, const BlockRegistry& registry, int threads, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Evaluator> scenarios = Prepare(spec, registry, threads);
  TuneOutcome outcome;
  outcome.threads = scenarios[0].runner->threads();
  for (const ParameterRef& r : scenarios[0].refs)
    outcome.initial.push_back(scenarios[0].loaded.diagram->block(r.block).parameter(r.param).value.at(
        std::max(0, r.index)));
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
  auto cost = [&](const std::vector<std::vector<double>>& candidates, bool own_values) {
    std::vector<double> total(candidates.size(), 0.0);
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
        total[i] += runs[i].ok ? runs[i].values[0] : INFINITY;
        if (!own_values) outcome.failed_runs += !runs[i].ok;
      }
    }
    for (double v : total) best_so_far = std::min(best_so_far, v);
    return total;
  };
  outcome.before = cost({outcome.initial}, /* own_values = */ true)[0];
  AbcOptions abc = spec.abc;
  abc.initial = outcome.initial;
  outcome.abc = MinimizeAbc(
      lower, upper, [&](const std::vector<std::vector<double>>& c) { return cost(c, false); }, abc);
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (overall) overall({static_cast<size_t>(planned), static_cast<size_t>(planned), outcome.seconds});
  return outcome;
}

std::vector<std::string> WriteTuneOutputs(const TuneSpec& spec, const TuneOutcome& outcome,
                                          const BlockRegistry& registry, const std::string& dir) {
  fs::create_directories(dir);
  std::string stem = fs::path(spec.base.file).filename().string();
  for (const char* suffix : {".yaml", ".tune"})
    if (stem.size() > std::strlen(suffix) && stem.compare(stem.size() - std::strlen(suffix), std::strlen(suffix), suffix) == 0)
      stem.resize(stem.size() - std::strlen(suffix));
  const std::string base = (fs::path(dir) / stem).string();
  std::vector<std::string> written;

  // The overlay: every tuned parameter's whole value, by block.
  LoadedDiagram loaded = LoadDiagram(spec.base.diagram, registry,
                                     Merge(spec.base.load, spec.scenarios[0].load));
  std::map<std::string, std::map<std::string, std::vector<double>>> blocks;
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
    ParameterRef r = FindParameterRef(*loaded.diagram, spec.parameters[j].name);
    const Block& b = loaded.diagram->block(r.block);
    auto& value = blocks[b.name()][b.parameter(r.param).name];
    if (value.empty()) value = b.parameter(r.param).value;
    if (r.index >= 0) value[r.index] = outcome.abc.best[j];
    else std::fill(value.begin(), value.end(), outcome.abc.best[j]);
  }
  {
    std::ofstream out(base + ".params.yaml");
    out << std::setprecision(17);
    out << "# Tuned by `blockflow tune " << spec.base.file << "` (ABC: colony " << spec.abc.colony_size
        << ", " << outcome.abc.history.size() - 1 << " cycles, seed " << spec.abc.seed << ").\n"
        << "# Objective " << outcome.before << " before, " << outcome.abc.best_cost << " after, "
        << outcome.abc.evaluations << " evaluations.\n"
        << "# Use: blockflow run " << spec.base.diagram << " --params " << base << ".params.yaml\n"
        << "blocks:\n";
    for (const auto& [block, params] : blocks) {
      out << "  " << block << ":\n";
      for (const auto& [name, value] : params) {
        out << "    " << name << ": [";
        for (size_t i = 0; i < value.size(); ++i) out << (i ? ", " : "") << value[i];
        out << "]\n";
      }
    }
    out << "# History of the search (also in " << stem << ".history.csv):\n"
        << "#   cycle, best, mean, evaluations\n";
    for (const AbcCycle& c : outcome.abc.history)
      out << "#   " << c.cycle << ", " << c.best << ", " << c.mean << ", " << c.evaluations << "\n";
    written.push_back(base + ".params.yaml");
  }
  {
    std::ofstream out(base + ".history.csv");
    out << std::setprecision(17) << "cycle,best,mean,evaluations\n";
    for (const AbcCycle& c : outcome.abc.history)
      out << c.cycle << ',' << c.best << ',' << c.mean << ',' << c.evaluations << '\n';
    written.push_back(base + ".history.csv");
  }
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    const std::string png = base + ".history.png";
    std::string title = spec.base.name;
    title.erase(std::remove_if(title.begin(), title.end(), [](char c) { return c == '"' || c == '\\'; }),
                title.end());
    std::ofstream script(base + ".history.gp");
    script << "set terminal png size 800,480\nset output '" << png << "'\n"
           << "set datafile separator ','\nset key autotitle columnhead\n"
           << "set title \"ABC convergence: " << title << "\"\n"
           << "set xlabel 'cycle'\nset ylabel 'objective'\nset logscale y\nset grid\n"
           << "plot '" << base << ".history.csv' using 1:2 with lines lw 2 title 'best', "
           << "'' using 1:3 with lines title 'mean of the colony'\n";
    script.close();
    if (std::system(("gnuplot '" + base + ".history.gp' 2>/dev/null").c_str()) == 0 &&
        fs::exists(png) && fs::file_size(png) > 0)
      written.push_back(png);
    else
      written.push_back("(no plot: gnuplot failed)");
    fs::remove(base + ".history.gp");
  } else {
    written.push_back("(no plot: gnuplot is not installed)");
  }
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
        if (a.value.IsSequence()) {
          for (const YAML::Node& v : a.value) axis.values.push_back(NumberOf(v, origin, a.key, errors));
        } else if (a.value.IsMap() && a.value["from"] && a.value["to"] && a.value["count"]) {
          const double from = NumberOf(a.value["from"], origin, a.key + " from", errors);
          const double to = NumberOf(a.value["to"], origin, a.key + " to", errors);
          const double count = NumberOf(a.value["count"], origin, a.key + " count", errors);
          if (!(count >= 1) || count != std::floor(count) || count > 1e6) {
            errors.Add(ErrorKind::kOutOfRange, a.value_loc(), a.key + ": count must be an integer >= 1");
            continue;
          }
          for (int i = 0; i < count; ++i)
            axis.values.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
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
          const double runs = NumberOf(k.value, origin, "runs", errors);
          if (!(runs >= 1) || runs != std::floor(runs) || runs > 1e9)
            errors.Add(ErrorKind::kOutOfRange, k.value_loc(), "runs must be an integer >= 1");
          else spec.runs = static_cast<size_t>(runs);
        } else if (k.key == "seed") {
          const double seed = NumberOf(k.value, origin, "seed", errors);
          if (seed >= 0 && seed < 4294967296.0) spec.seed = static_cast<std::uint32_t>(seed);
          else errors.Add(ErrorKind::kOutOfRange, k.value_loc(), "seed must be in [0, 2^32)");
        } else if (k.key == "parameters") {
          if (!k.value.IsMap()) {
            errors.Add(ErrorKind::kBadValue, k.value_loc(), "parameters: is a map of block.param: distribution");
            continue;
          }
          for (const RawEntry& p : MapEntries(k.value, origin, "parameters", errors)) {
            SweepDraw d;
            d.name = p.key;
            YAML::Node dist = p.value;
            bool scale = false;
            if (dist.IsMap() && dist.size() == 1 && dist["scale"]) {
              scale = true;
              dist = dist["scale"];
            }
            if (dist.IsMap() && dist.size() == 1 && dist["uniform"]) {
              d.kind = scale ? SweepDraw::Kind::kScaleUniform : SweepDraw::Kind::kUniform;
              if (!PairOf(dist["uniform"], origin, p.key + " uniform", &d.a, &d.b, errors)) continue;
            } else if (dist.IsMap() && dist.size() == 1 && dist["normal"]) {
              d.kind = scale ? SweepDraw::Kind::kScaleNormal : SweepDraw::Kind::kNormal;
              if (!PairOf(dist["normal"], origin, p.key + " normal", &d.a, &d.b, errors)) continue;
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
      const std::string v = e.value.IsScalar() ? e.value.Scalar() : "";
      if (v == "per_run") spec.noise_per_run = true;
      else if (v == "fixed") spec.noise_per_run = false;
      else errors.Add(ErrorKind::kBadValue, e.value_loc(), "noise: is per_run or fixed");
    } else if (e.key == "metrics") {
      spec.metrics = ParseMeasures(e, true, errors);
    } else if (e.key == "save_runs") {
      spec.save_runs = e.value.IsScalar() && e.value.Scalar() == "true";
    } else if (e.key == "seed") {
      const double seed = NumberOf(e.value, origin, "seed", errors);
      if (seed >= 0 && seed < 4294967296.0) spec.seed = static_cast<std::uint32_t>(seed);
    }
  });
  const SourceLoc top = LocOf(root, origin);
  if (have_grid == have_mc)
    errors.Add(ErrorKind::kMissingKey, top, "a sweep has either grid: or monte_carlo:");
  if (have_mc && spec.runs == 0) errors.Add(ErrorKind::kMissingKey, top, "monte_carlo needs runs:");
  if (have_grid) {
    spec.runs = 1;
    for (const SweepAxis& a : spec.grid) spec.runs *= a.values.size();
  }
  if (spec.metrics.empty()) errors.Add(ErrorKind::kMissingKey, top, "missing 'metrics:'");
  errors.ThrowIfAny();
  return spec;
}

SweepOutcome RunSweep(const SweepSpec& spec, const BlockRegistry& registry, int threads, size_t begin,
                      size_t end, bool progress, const std::string& runs_dir) {
  const auto start = std::chrono::steady_clock::now();
  end = std::min(end, spec.runs);
  if (begin > end) throw InputError(ErrorKind::kOutOfRange, SourceLoc{"--runs"}, "the range is empty");
  LoadedDiagram loaded = LoadDiagram(spec.base.diagram, registry, spec.base.load);
  const Diagram& d = *loaded.diagram;
  DiagnosticList errors;
  auto ref_of = [&](const std::string& name) {
    try {
      return FindParameterRef(d, name);
    } catch (const std::invalid_argument& e) {
      errors.Add(ErrorKind::kUnknownParameter, SourceLoc{spec.base.file}, "cannot sweep '" + name + "': " + e.what());
      return ParameterRef{};
    }
  };
  std::vector<ParameterRef> axes, draws;
  for (const SweepAxis& a : spec.grid) axes.push_back(ref_of(a.name));
  for (const SweepDraw& dr : spec.draws) draws.push_back(ref_of(dr.name));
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
  outcome.runs.resize(n);
  for (size_t i = 0; i < n; ++i) {
    SweepRun& run = outcome.runs[i];
    run.index = begin + i;
    run.seed = SeedForRun(spec.seed, run.index);
    run.values = values_of(run.index, run.seed);
  }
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
  auto measure = [&](size_t index, const MemorySink& sink) {
    if (!runs_dir.empty()) {
      CsvSink csv((fs::path(runs_dir) / ("run_" + std::to_string(index) + ".csv")).string());
      csv.Begin(sink.columns());
      std::vector<double> row(sink.columns().size());
      for (size_t r = 0; r < sink.num_rows(); ++r) {
        for (size_t c = 0; c < row.size(); ++c) row[c] = sink.value(r, c);
        csv.Record(sink.times()[r], row.data(), static_cast<int>(row.size()));
      }
      csv.Finish("");
    }
    return measures.Evaluate(sink);
  };
  if (!runs_dir.empty()) fs::create_directories(runs_dir);
  BatchRunner::Options o;
  o.threads = threads;
  o.simulation = loaded.options;
  o.log = log;
  BatchRunner runner(d, o);
  std::vector<RunOutcome> results =
      runner.Run(begin, end, setup, measure,
                 progress ? StderrProgress("sweep " + fs::path(spec.base.file).stem().string()) : nullptr);
  for (size_t i = 0; i < n; ++i) outcome.runs[i].outcome = std::move(results[i]);
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

void WriteSweepSummary(const SweepOutcome& outcome, const std::string& path) {
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path);
  if (!out) throw InputError(ErrorKind::kBadValue, SourceLoc{path}, "cannot write the summary");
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
}

void PrintSweepAggregate(const SweepOutcome& outcome, std::ostream& os) {
  size_t failed = 0;
  for (const SweepRun& r : outcome.runs) failed += !r.outcome.ok;
  os << outcome.runs.size() << " runs, " << failed << " failed, " << std::setprecision(3)
     << outcome.seconds << " s\n";
  os << std::left << std::setw(24) << "metric" << std::right << std::setw(14) << "mean" << std::setw(14)
     << "std" << std::setw(14) << "min" << std::setw(14) << "max" << std::setw(12) << "worst run" << "\n";
  for (size_t m = 0; m < outcome.metric_names.size(); ++m) {
    double sum = 0, sq = 0, lo = INFINITY, hi = -INFINITY;
    size_t n = 0, worst = 0;
    for (const SweepRun& r : outcome.runs) {
      if (!r.outcome.ok) continue;
      const double v = r.outcome.values[m];
      sum += v;
      sq += v * v;
      lo = std::min(lo, v);
      if (v > hi) {
        hi = v;
        worst = r.index;
      }
      ++n;
    }
    const double mean = n ? sum / n : NAN;
    const double sd = n ? std::sqrt(std::max(0.0, sq / n - mean * mean)) : NAN;
    os << std::left << std::setw(24) << outcome.metric_names[m] << std::right << std::setprecision(6)
       << std::setw(14) << mean << std::setw(14) << sd << std::setw(14) << lo << std::setw(14) << hi
       << std::setw(12) << (n ? std::to_string(worst) : "-") << "\n";
  }
}

}  // namespace blockflow
