#include "engine/diagram_test.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/loader_raw.h"
#include "engine/loader_values.h"
#include "engine/log_sink.h"
#include "engine/metrics.h"
#include "engine/study_file.h"
#include "engine/simulator.h"
#include "engine/testing.h"
#include "engine/units.h"

namespace blockflow {

namespace fs = std::filesystem;
using namespace loader_internal;

namespace {

std::string Num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// One expectation as written, with its fields by name.
struct Expectation {
  std::string kind;
  std::string subject;  // the signal, or the golden file
  SourceLoc loc;
  std::map<std::string, RawEntry> fields;
};

struct Spec {
  std::vector<std::string> required, optional;
};

const std::map<std::string, Spec>& Kinds() {
  static const std::map<std::string, Spec> kinds = {
      {"final", {{"value", "tol"}, {}}},
      {"band", {{"around", "within"}, {"after"}}},
      {"overshoot", {{"target", "max_percent"}, {"initial"}}},
      {"settling_time", {{"target", "max"}, {"initial", "band_percent", "step_time"}}},
      {"rise_time", {{"target", "max"}, {"initial", "from_percent", "to_percent"}}},
      {"bound", {{"max_abs"}, {"from", "to"}}},
      {"metric", {{"of"}, {"minus", "from", "to", "min", "max"}}},
      {"golden", {{}, {"tol", "rtol", "columns"}}},
  };
  return kinds;
}

std::vector<std::string> KindNames() {
  std::vector<std::string> names;
  for (const auto& [k, s] : Kinds()) names.push_back(k);
  return names;
}

// A test file, parsed and checked.
struct TestFile {
  std::string path, dir, name, diagram;
  LoadOptions load;
  std::vector<Expectation> expectations;
};

std::string Suggestion(const std::string& name, const std::vector<std::string>& known) {
  std::string close = ClosestName(name, known);
  return close.empty() ? "" : " (did you mean '" + close + "'?)";
}

TestFile ParseTestFile(const std::string& path) {
  DiagnosticList errors;
  YAML::Node root = ReadStudyFile(path, errors);
  const Origin origin{path};
  TestFile t;
  t.path = path;
  t.dir = fs::path(path).parent_path().string();
  std::vector<std::string> keys = StudyKeys();
  keys.push_back("expect");
  StudyHeader header;
  bool has_expect = false;
  for (const RawEntry& e : MapEntries(root, origin, "the test file", errors)) {
    if (ParseStudyKey(e, t.dir, header, errors)) {
      continue;
    } else if (e.key == "expect") {
      has_expect = true;
      if (!e.value.IsSequence() || e.value.size() == 0) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "expect: is a list of expectations");
        continue;
      }
      for (const YAML::Node& item : e.value) {
        if (!item.IsMap() || item.size() == 0) {
          errors.Add(ErrorKind::kBadValue, LocOf(item, origin),
                     "an expectation is a map such as {final: plant.angles[0], value: 1, tol: 0.01}");
          continue;
        }
        std::vector<RawEntry> entries = MapEntries(item, origin, "an expectation", errors);
        if (entries.empty()) continue;
        Expectation x;
        x.kind = entries[0].key;
        x.loc = entries[0].loc();
        auto kind = Kinds().find(x.kind);
        if (kind == Kinds().end()) {
          std::string list;
          for (const std::string& k : KindNames()) list += (list.empty() ? "" : ", ") + k;
          errors.Add(ErrorKind::kUnknownKey, x.loc,
                     "unknown expectation '" + x.kind + "'" + Suggestion(x.kind, KindNames()) +
                         "; an expectation starts with one of: " + list);
          continue;
        }
        if (!entries[0].value.IsScalar()) {
          errors.Add(ErrorKind::kBadValue, entries[0].value_loc(),
                     x.kind + ": names a signal such as plant.angles[0]");
          continue;
        }
        x.subject = entries[0].value.Scalar();
        const Spec& spec = kind->second;
        std::vector<std::string> allowed = spec.required;
        allowed.insert(allowed.end(), spec.optional.begin(), spec.optional.end());
        for (size_t i = 1; i < entries.size(); ++i) {
          const RawEntry& f = entries[i];
          if (std::find(allowed.begin(), allowed.end(), f.key) == allowed.end()) {
            std::string list;
            for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
            errors.Add(ErrorKind::kUnknownKey, f.loc(),
                       "'" + x.kind + "' has no field '" + f.key + "'" + Suggestion(f.key, allowed) +
                           "; its fields are: " + list);
            continue;
          }
          x.fields.emplace(f.key, f);
        }
        for (const std::string& r : spec.required)
          if (!x.fields.count(r))
            errors.Add(ErrorKind::kMissingKey, x.loc, "'" + x.kind + "' needs '" + r + "'");
        if (x.kind == "metric" && !x.fields.count("min") && !x.fields.count("max"))
          errors.Add(ErrorKind::kMissingKey, x.loc, "'metric' needs 'min' or 'max'");
        if (x.kind == "golden") x.subject = ResolveRelative(t.dir, x.subject);
        t.expectations.push_back(std::move(x));
      }
    } else {
      errors.Add(ErrorKind::kUnknownKey, e.loc(),
                 "unknown key '" + e.key + "'" + Suggestion(e.key, keys) +
                     "; a test file has: file_format, name, description, diagram, set, params, "
                     "t_end, expect");
    }
  }
  if (!header.has_format) errors.Add(ErrorKind::kFileFormat, LocOf(root, origin), "missing 'file_format: 1'");
  if (!header.has_diagram) errors.Add(ErrorKind::kMissingKey, LocOf(root, origin), "missing 'diagram:'");
  if (!has_expect) errors.Add(ErrorKind::kMissingKey, LocOf(root, origin), "missing 'expect:'");
  errors.ThrowIfAny();
  t.name = header.name.empty() ? fs::path(path).filename().string() : header.name;
  t.diagram = header.diagram;
  t.load = header.load;
  return t;
}

// Reads a numeric field (with units) of an expectation.
class Fields {
 public:
  Fields(const Expectation& x, DiagnosticList& errors) : x_(x), errors_(errors) {}

  bool Has(const std::string& name) const { return x_.fields.count(name) > 0; }
  double Number(const std::string& name, double fallback = NAN) const {
    auto it = x_.fields.find(name);
    if (it == x_.fields.end()) return fallback;
    ParamValue v;
    if (!NodeToValue(it->second.value, it->second.origin, "any", Scope{}, x_.kind + " " + name, &v,
                     errors_))
      return NAN;
    if (v.shape == ParamValue::Shape::kString || v.size() != 1 || !std::isfinite(v.data[0])) {
      errors_.Add(ErrorKind::kBadValue, it->second.value_loc(),
                  x_.kind + " " + name + ": expected a finite number");
      return NAN;
    }
    return v.data[0];
  }
  std::string Text(const std::string& name) const {
    auto it = x_.fields.find(name);
    return it != x_.fields.end() && it->second.value.IsScalar() ? it->second.value.Scalar() : "";
  }
  const RawEntry* Entry(const std::string& name) const {
    auto it = x_.fields.find(name);
    return it == x_.fields.end() ? nullptr : &it->second;
  }

 private:
  const Expectation& x_;
  DiagnosticList& errors_;
};

// True when the text names a signal (block.port[i]) rather than a value.
bool LooksLikeSignal(const std::string& text) {
  double v;
  std::string unit;
  return !text.empty() && text[0] != '=' && !SplitQuantity(text, &v, &unit) &&
         text.find('.') != std::string::npos;
}

struct Evaluation {
  bool ok = false;
  std::string measured, bound;
};

Evaluation Evaluate(const Expectation& x, const DiagramRun& run, Fields& f,
                    const DiagramTestOptions& options) {
  Evaluation e;
  const std::vector<double>& t = run.times();
  if (x.kind == "golden") {
    const double tol = f.Number("tol", 1e-6), rtol = f.Number("rtol", 0.0);
    std::map<std::string, double> per_column;
    if (const RawEntry* cols = f.Entry("columns"); cols && cols->value.IsMap())
      for (auto it = cols->value.begin(); it != cols->value.end(); ++it)
        per_column[it->first.Scalar()] = it->second.as<double>(tol);
    if (options.update_golden) {
      fs::create_directories(fs::path(x.subject).parent_path());
      CsvSink sink(x.subject);
      const MemorySink& m = run.sink();
      sink.Begin(m.columns());
      std::vector<double> row(m.columns().size());
      for (size_t r = 0; r < m.num_rows(); ++r) {
        for (size_t c = 0; c < row.size(); ++c) row[c] = m.value(r, c);
        sink.Record(m.times()[r], row.data(), static_cast<int>(row.size()));
      }
      sink.Finish("");
      e.ok = true;
      e.measured = "updated";
      e.bound = std::to_string(m.num_rows()) + " rows";
      return e;
    }
    CsvTable golden;
    try {
      golden = ReadCsv(x.subject);
    } catch (const std::exception& ex) {
      e.measured = "no golden file";
      e.bound = "run with --update-golden to write it";
      return e;
    }
    e.bound = "|diff| <= " + Num(tol) + (rtol > 0 ? " + " + Num(rtol) + " |golden|" : "");
    if (golden.data.empty() || golden.data[0].size() != t.size()) {
      e.measured = std::to_string(golden.data.empty() ? 0 : golden.data[0].size()) +
                   " golden rows, " + std::to_string(t.size()) + " run rows";
      return e;
    }
    double worst_ratio = 0, worst_diff = 0;
    std::string worst_column;
    for (size_t c = 0; c < golden.columns.size(); ++c) {
      const std::string& name = golden.columns[c];
      std::vector<double> y;
      if (name == "t") y = t;
      else if (run.HasSignal(name)) y = run.Signal(name);
      else {
        e.measured = "column '" + name + "' is not logged";
        return e;
      }
      const double col_tol = per_column.count(name) ? per_column[name] : tol;
      for (size_t r = 0; r < y.size(); ++r) {
        const double g = golden.data[c][r];
        const double diff = std::fabs(y[r] - g);
        const double allowed = (name == "t" ? 1e-9 : col_tol) + rtol * std::fabs(g);
        const double ratio = allowed > 0 ? diff / allowed : (diff > 0 ? INFINITY : 0);
        if (ratio > worst_ratio || std::isnan(diff)) {
          worst_ratio = std::isnan(diff) ? INFINITY : ratio;
          worst_diff = diff;
          worst_column = name + " at t = " + Num(t[r]);
        }
      }
    }
    e.ok = worst_ratio <= 1.0;
    e.measured = "max |diff| " + Num(worst_diff) + (worst_column.empty() ? "" : " (" + worst_column + ")");
    return e;
  }

  std::vector<double> y = run.Signal(x.subject);
  if (y.empty()) {
    e.measured = "no samples";
    return e;
  }
  auto value_or_signal = [&](const std::string& field) -> std::vector<double> {
    const std::string text = f.Text(field);
    if (LooksLikeSignal(text)) return run.Signal(text);
    return std::vector<double>(y.size(), f.Number(field, 0.0));
  };
  auto window = [&](double from, double to) {
    std::vector<double> wt, wy;
    for (size_t i = 0; i < t.size(); ++i)
      if ((t[i] >= from || SameHit(t[i], from)) && (t[i] <= to || SameHit(t[i], to))) {
        wt.push_back(t[i]);
        wy.push_back(y[i]);
      }
    return std::make_pair(wt, wy);
  };

  if (x.kind == "final") {
    const double value = f.Number("value"), tol = f.Number("tol");
    e.ok = std::fabs(y.back() - value) <= tol;
    e.measured = Num(y.back());
    e.bound = Num(value) + " +- " + Num(tol);
  } else if (x.kind == "band") {
    std::vector<double> around = value_or_signal("around");
    const double within = f.Number("within"), after = f.Number("after", t.front());
    double worst = 0;
    for (size_t i = 0; i < y.size(); ++i)
      if (t[i] >= after || SameHit(t[i], after)) worst = std::max(worst, std::fabs(y[i] - around[i]));
    e.ok = worst <= within;
    e.measured = "max |y - " + f.Text("around") + "| = " + Num(worst);
    e.bound = "<= " + Num(within) + " for t >= " + Num(after);
  } else if (x.kind == "overshoot" || x.kind == "settling_time" || x.kind == "rise_time") {
    const double target = f.Number("target");
    const double initial = f.Number("initial", y.front());
    if (target == initial) {
      e.measured = "no step (initial = target)";
      return e;
    }
    StepOptions so;
    so.band_percent = f.Number("band_percent", 2.0);
    so.rise_from_percent = f.Number("from_percent", 10.0);
    so.rise_to_percent = f.Number("to_percent", 90.0);
    const StepInfo info = MeasureStep(t, y, initial, target, f.Number("step_time", t.front()), so);
    if (x.kind == "overshoot") {
      const double max_percent = f.Number("max_percent");
      e.ok = info.overshoot_percent <= max_percent;
      e.measured = Num(info.overshoot_percent) + " %";
      e.bound = "<= " + Num(max_percent) + " %";
    } else if (x.kind == "settling_time") {
      const double max = f.Number("max");
      e.bound = "<= " + Num(max) + " s (band " + Num(so.band_percent) + " %)";
      e.ok = info.settling_time <= max;
      e.measured = std::isnan(info.settling_time) ? "never settles (outside the band at the end)"
                                                  : Num(info.settling_time) + " s";
    } else {
      const double max = f.Number("max");
      e.bound = "<= " + Num(max) + " s (" + Num(so.rise_from_percent) + " % to " +
                Num(so.rise_to_percent) + " %)";
      e.ok = info.rise_time <= max;
      e.measured = std::isnan(info.rise_time) ? "never rises to " + Num(so.rise_to_percent) + " %"
                                              : Num(info.rise_time) + " s";
    }
  } else if (x.kind == "bound") {
    const double max_abs = f.Number("max_abs");
    auto [wt, wy] = window(f.Number("from", t.front()), f.Number("to", t.back()));
    double worst = 0;
    for (double v : wy) worst = std::max(worst, std::fabs(v));
    e.ok = !wy.empty() && worst <= max_abs;
    e.measured = wy.empty() ? "no samples in the window" : "max |y| = " + Num(worst);
    e.bound = "<= " + Num(max_abs);
  } else if (x.kind == "metric") {
    const std::string of = f.Text("of");
    std::vector<double> minus = value_or_signal("minus");
    for (size_t i = 0; i < y.size(); ++i) y[i] -= minus[i];
    auto [wt, wy] = window(f.Number("from", t.front()), f.Number("to", t.back()));
    if (wy.empty()) {
      e.measured = "no samples in the window";
      return e;
    }
    double value = 0;
    if (of == "itae") {
      for (size_t i = 1; i < wt.size(); ++i)
        value += 0.5 * (wt[i] - wt[i - 1]) * (wt[i] * std::fabs(wy[i]) + wt[i - 1] * std::fabs(wy[i - 1]));
    } else {
      ErrorStats s = WindowStats(wt, wy, wt.front(), wt.back());
      value = of == "ame" ? s.ame : of == "std" ? s.std : s.rms;
    }
    const double lo = f.Number("min", -INFINITY), hi = f.Number("max", INFINITY);
    e.ok = value >= lo && value <= hi;
    e.measured = of + " = " + Num(value);
    e.bound = f.Has("min") && f.Has("max") ? "in [" + Num(lo) + ", " + Num(hi) + "]"
              : f.Has("min")               ? ">= " + Num(lo)
                                           : "<= " + Num(hi);
  }
  return e;
}

}  // namespace

bool DiagramTestResult::passed() const {
  if (!failure.empty()) return false;
  return std::all_of(expectations.begin(), expectations.end(),
                     [](const ExpectationResult& r) { return r.passed; });
}

DiagramTestResult RunDiagramTest(const std::string& path, const BlockRegistry& registry,
                                 const DiagramTestOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  TestFile file = ParseTestFile(path);
  DiagramRun run(file.diagram, file.load, &registry);

  // Check the fields and the signals before running, so that a mistake in
  // the test file is bad input (exit code 2), not a failed test.
  DiagnosticList errors;
  for (const Expectation& x : file.expectations) {
    Fields f(x, errors);
    if (x.kind == "metric") {
      const std::string of = f.Text("of");
      if (of != "itae" && of != "ame" && of != "std" && of != "rms")
        errors.Add(ErrorKind::kBadValue, f.Entry("of")->value_loc(),
                   "metric of: is one of itae, ame, std, rms; got '" + of + "'" +
                       Suggestion(of, {"itae", "ame", "std", "rms"}));
    }
    for (const auto& [name, entry] : x.fields)
      if (name != "columns" && name != "of" && !(LooksLikeSignal(f.Text(name)))) f.Number(name);
    std::vector<std::string> signals;
    if (x.kind != "golden") signals.push_back(x.subject);
    if (x.kind == "golden" && !options.update_golden && fs::exists(x.subject)) {
      // Log every column the golden file holds.
      try {
        CsvTable golden = ReadCsv(x.subject);
        for (size_t c = 1; c < golden.columns.size(); ++c) signals.push_back(golden.columns[c]);
      } catch (const std::runtime_error& e) {
        errors.Add(ErrorKind::kBadValue, x.loc, std::string("golden file: ") + e.what());
      }
    }
    for (const char* field : {"around", "minus"})
      if (LooksLikeSignal(f.Text(field))) signals.push_back(f.Text(field));
    for (const std::string& s : signals) {
      try {
        run.Log(s);
      } catch (const std::invalid_argument& e) {
        errors.Add(ErrorKind::kUnknownPort, x.loc, "cannot check '" + s + "': " + e.what());
      }
    }
  }
  errors.ThrowIfAny();

  DiagramTestResult result;
  result.file = path;
  result.name = file.name;
  try {
    run.Run();
  } catch (const SimulationError& e) {
    result.failure = e.what();
  }
  for (const Expectation& x : file.expectations) {
    ExpectationResult r;
    r.kind = x.kind;
    r.signal = x.subject;
    r.loc = x.loc;
    if (!result.failure.empty()) {
      r.measured = "not run";
      r.bound = "the simulation failed";
    } else {
      DiagnosticList unused;
      Fields f(x, unused);
      try {
        Evaluation e = Evaluate(x, run, f, options);
        r.passed = e.ok;
        r.measured = e.measured;
        r.bound = e.bound;
      } catch (const std::invalid_argument& ex) {
        r.measured = ex.what();
      }
    }
    result.expectations.push_back(std::move(r));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<std::string> FindDiagramTests(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::recursive_directory_iterator(p)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name.size() > 10 &&
            name.compare(name.size() - 10, 10, ".test.yaml") == 0)
          found.push_back(entry.path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      throw InputError(ErrorKind::kIncludeMissing, SourceLoc{p}, "no such file or directory");
    }
  }
  return files;
}

void PrintDiagramTestResult(const DiagramTestResult& result, std::ostream& os) {
  os << result.file << ": " << result.name << "\n";
  if (!result.failure.empty()) os << "  FAIL  the simulation stopped: " << result.failure << "\n";
  size_t width = 0;
  for (const ExpectationResult& r : result.expectations)
    width = std::max(width, r.kind.size() + 1 + r.signal.size());
  int failed = 0;
  for (const ExpectationResult& r : result.expectations) {
    std::string what = r.kind + " " + (r.kind == "golden" ? fs::path(r.signal).filename().string() : r.signal);
    what.resize(std::max(what.size(), width), ' ');
    os << (r.passed ? "  PASS  " : "  FAIL  ") << what << "  measured " << r.measured
       << ", expected " << r.bound << "\n";
    failed += !r.passed;
  }
  os << "  " << result.expectations.size() << " expectations, " << failed << " failed ("
     << Num(result.seconds) << " s)\n";
}

namespace {
std::string Xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
}  // namespace

void WriteJUnit(const std::vector<DiagramTestResult>& results, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(ErrorKind::kBadValue, SourceLoc{path}, "cannot write the JUnit file");
  size_t tests = 0, failures = 0;
  for (const DiagramTestResult& r : results) {
    tests += r.expectations.size();
    for (const ExpectationResult& e : r.expectations) failures += !e.passed;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"blockflow\" tests=\"" << tests << "\" failures=\"" << failures << "\">\n";
  for (const DiagramTestResult& r : results) {
    size_t f = 0;
    for (const ExpectationResult& e : r.expectations) f += !e.passed;
    out << "  <testsuite name=\"" << Xml(r.name) << "\" file=\"" << Xml(r.file) << "\" tests=\""
        << r.expectations.size() << "\" failures=\"" << f << "\" time=\"" << r.seconds << "\">\n";
    for (const ExpectationResult& e : r.expectations) {
      out << "    <testcase classname=\"" << Xml(fs::path(r.file).stem().string()) << "\" name=\""
          << Xml(e.kind + " " + e.signal) << "\"";
      if (e.passed) {
        out << "/>\n";
        continue;
      }
      const std::string msg = "measured " + e.measured + ", expected " + e.bound +
                              (r.failure.empty() ? "" : "; " + r.failure);
      out << ">\n      <failure message=\"" << Xml(msg) << "\">" << Xml(e.loc.ToString() + ": " + msg)
          << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

}  // namespace blockflow
