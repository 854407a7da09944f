#include "blockflow/engine/study/test_runner.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>

#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/load/raw.h"
#include "blockflow/engine/load/values.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/study/metrics.h"
#include "blockflow/engine/sample_time.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/engine/study/study_file.h"
#include "blockflow/engine/study/diagram_run.h"
#include "blockflow/engine/units.h"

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

// An SI value shown in `unit` as the test file writes it ("57 deg"), or
// as a plain number when the unit is "".
std::string InUnit(double si, const std::string& unit) {
  if (unit.empty()) return Num(si);
  const std::optional<UnitFactor> u = ParseUnit(unit, nullptr);
  return Num(u ? si / u->factor : si) + " " + unit;
}

// A time shown in its field's unit, in s by default.
std::string InTimeUnit(double seconds, const std::string& unit) { return InUnit(seconds, unit.empty() ? "s" : unit); }

// One expectation as written, with its fields by name.
struct Expectation {
  std::string kind;
  std::string subject;  // the signal, or the golden file
  SourceLoc loc;
  SourceLoc subject_loc;  // where the signal or the golden file is written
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
      {"metric",
       {{"of"},
        {"minus", "reference", "from", "to", "min", "max", "period", "target", "initial", "step_time",
         "band_percent", "from_percent", "to_percent", "control", "w1", "w2"}}},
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
          errors.Add(ErrorKind::kUnknownKey, x.loc,
                     "unknown expectation '" + x.kind + "'" + DidYouMean(x.kind, KindNames()) +
                         "; an expectation starts with one of: " + JoinNames(KindNames()));
          continue;
        }
        if (!entries[0].value.IsScalar()) {
          errors.Add(ErrorKind::kBadValue, entries[0].value_loc(),
                     x.kind + ": names a signal such as plant.angles[0]");
          continue;
        }
        x.subject = entries[0].value.Scalar();
        x.subject_loc = entries[0].value_loc();
        const Spec& spec = kind->second;
        std::vector<std::string> allowed = spec.required;
        allowed.insert(allowed.end(), spec.optional.begin(), spec.optional.end());
        for (size_t i = 1; i < entries.size(); ++i) {
          const RawEntry& f = entries[i];
          if (std::find(allowed.begin(), allowed.end(), f.key) == allowed.end()) {
            errors.Add(ErrorKind::kUnknownKey, f.loc(),
                       "'" + x.kind + "' has no field '" + f.key + "'" + DidYouMean(f.key, allowed) +
                           "; its fields are: " + JoinNames(allowed));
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
                 "unknown key '" + e.key + "'" + DidYouMean(e.key, keys) +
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

// A number (with units) written in a test file, in SI; NAN (with a
// diagnostic) when it is not one finite number.
double NumberOf(const RawEntry& entry, const std::string& what, DiagnosticList& errors) {
  ParamValue v;
  if (!NodeToValue(entry.value, entry.origin, "any", Scope{}, what, &v, errors)) return NAN;
  if (v.shape == ParamValue::Shape::kString || v.size() != 1 || !std::isfinite(v.data[0])) {
    errors.Add(ErrorKind::kBadValue, entry.value_loc(), what + ": expected a finite number");
    return NAN;
  }
  return v.data[0];
}

// Reads the fields of an expectation: numbers (with units), read once, so
// that a field that is not a number is reported once.
class Fields {
 public:
  Fields(const Expectation& x, DiagnosticList& errors) : x_(x), errors_(errors) {}

  bool Has(const std::string& name) const { return x_.fields.count(name) > 0; }
  double Number(const std::string& name, double fallback = NAN) {
    auto it = x_.fields.find(name);
    if (it == x_.fields.end()) return fallback;
    auto cached = numbers_.find(name);
    if (cached == numbers_.end())
      cached = numbers_.emplace(name, NumberOf(it->second, x_.kind + " " + name, errors_)).first;
    return cached->second;
  }
  std::string Text(const std::string& name) const {
    auto it = x_.fields.find(name);
    return it != x_.fields.end() && it->second.value.IsScalar() ? it->second.value.Scalar() : "";
  }
  // The unit a field's value is written in ("deg" of "57 deg"); "" for a
  // plain number (SI), an expression or a signal.
  std::string Unit(const std::string& name) const {
    double number;
    std::string unit;
    if (!SplitQuantity(Text(name), &number, &unit) || unit.empty() || !ParseUnit(unit, nullptr)) return "";
    return unit;
  }
  // The unit of the first of `names` written with one, or "".
  std::string FirstUnit(std::initializer_list<const char*> names) const {
    for (const char* name : names)
      if (std::string unit = Unit(name); !unit.empty()) return unit;
    return "";
  }
  const RawEntry* Entry(const std::string& name) const {
    auto it = x_.fields.find(name);
    return it == x_.fields.end() ? nullptr : &it->second;
  }
  // The place of a field's value; the expectation's when it is not given.
  SourceLoc Loc(const std::string& name) const {
    const RawEntry* e = Entry(name);
    return e ? e->value_loc() : x_.loc;
  }
  // Refuses the field's value unless `holds(value)`: "<kind> <name>:
  // expected <expected>, got '<text>'". Nothing when the field is absent
  // or not a number (that is reported already). Refuse() refuses it
  // whatever its value.
  void Require(const std::string& name, const std::function<bool(double)>& holds,
               const std::string& expected) {
    if (!Has(name)) return;
    const double v = Number(name);
    if (!std::isnan(v) && !holds(v)) Refuse(name, expected);
  }
  void Refuse(const std::string& name, const std::string& expected) {
    if (!Has(name)) return;
    errors_.Add(ErrorKind::kOutOfRange, Loc(name),
                x_.kind + " " + name + ": expected " + expected + ", got '" + Text(name) + "'");
  }

 private:
  const Expectation& x_;
  DiagnosticList& errors_;
  std::map<std::string, double> numbers_;
};

// The fields that may name a signal instead of giving a value.
bool MayBeSignal(const std::string& field) {
  return field == "around" || field == "minus" || field == "reference" || field == "control";
}

// True when the text names a signal (block.port[i]) rather than a value.
bool LooksLikeSignal(const std::string& text) {
  double v;
  std::string unit;
  return !text.empty() && text[0] != '=' && !SplitQuantity(text, &v, &unit) &&
         text.find('.') != std::string::npos;
}

// The window [from, to] of bound and metric, in s: the whole run by default.
std::pair<double, double> WindowOf(Fields& f, double t0, double t1) {
  return {f.Number("from", t0), f.Number("to", t1)};
}

// ---------------------------------------------------------------------------
// Checks before the run: a mistake in the test file is bad input (exit code
// 2), not a failed test. One function per rule.

// Every field is a number (around and minus may name a signal instead).
void CheckNumbers(const Expectation& x, Fields& f) {
  for (const auto& [name, entry] : x.fields) {
    if (name == "columns" || name == "of" || name == "control") continue;
    if (MayBeSignal(name) && LooksLikeSignal(f.Text(name))) continue;
    f.Number(name);
  }
}

// A metric's measure and its options (engine/study/metrics.h, the measures
// a sweep's metrics: name too, docs/format.md#measures).
MeasureOptions MetricOptions(Fields& f, double t0, double t1) {
  MeasureOptions o;
  o.from = f.Number("from", t0);
  o.to = f.Number("to", t1);
  if (f.Has("target")) o.target = f.Number("target");
  if (f.Has("initial")) o.initial = f.Number("initial");
  if (f.Has("step_time")) o.step_time = f.Number("step_time");
  o.band_percent = f.Number("band_percent", o.band_percent);
  o.from_percent = f.Number("from_percent", o.from_percent);
  o.to_percent = f.Number("to_percent", o.to_percent);
  o.period = f.Number("period", 0.0);
  return o;
}

// `of:` is one of the measures, and every field is one of its options.
void CheckMetricName(const Expectation& x, Fields& f, DiagnosticList& errors) {
  if (x.kind != "metric" || !f.Entry("of")) return;
  const std::string of = f.Text("of");
  const std::optional<MeasureKind> kind = MeasureKindNamed(of);
  if (!kind) {
    errors.Add(ErrorKind::kBadValue, f.Loc("of"),
               "metric of: is one of " + JoinNames(MeasureKindNames()) + "; got '" + of + "'" +
                   DidYouMean(of, MeasureKindNames()));
    return;
  }
  std::vector<std::string> options = {"minus", "reference", "from", "to", "min", "max", "of"};
  if (*kind == MeasureKind::kItae) options.insert(options.end(), {"control", "w1", "w2"});
  for (const std::string& o : MeasureOptionNames(*kind)) options.push_back(o);
  for (const auto& [name, entry] : x.fields)
    if (std::find(options.begin(), options.end(), name) == options.end())
      errors.Add(ErrorKind::kUnknownKey, f.Loc(name),
                 name + ": is not an option of metric of: " + of + " (its options: " + JoinNames(options) +
                     "; docs/format.md#measures)");
  if (f.Has("minus") && f.Has("reference"))
    errors.Add(ErrorKind::kBadValue, f.Loc("reference"), "reference: and minus: are the same option; give one");
  const MeasureOptions o = MetricOptions(f, 0.0, INFINITY);
  if (std::string problem = CheckMeasureOptions(o); !problem.empty())
    errors.Add(ErrorKind::kOutOfRange, f.Loc("of"), "metric of: " + of + ": " + problem);
}

// Tolerances, bounds and percentages that no measurement could meet, or
// that every measurement meets.
void CheckBounds(const Expectation& x, Fields& f) {
  auto non_negative = [](double v) { return v >= 0; };
  auto percentage = [](double v) { return v >= 0 && v <= 100; };
  for (const char* name : {"tol", "rtol", "within", "max_abs", "period"})
    f.Require(name, non_negative, "a number >= 0");
  if (x.kind == "overshoot") f.Require("max_percent", non_negative, "a percentage >= 0");
  if (x.kind == "settling_time" || x.kind == "rise_time") f.Require("max", non_negative, "a time >= 0");
  if (x.kind == "settling_time")
    f.Require("band_percent", [](double v) { return v > 0 && v < 100; }, "a percentage above 0 and below 100");
  if (x.kind == "rise_time") {
    f.Require("from_percent", percentage, "a percentage from 0 to 100");
    f.Require("to_percent", percentage, "a percentage from 0 to 100");
    const double from = f.Number("from_percent", 10.0), to = f.Number("to_percent", 90.0);
    if (f.Has("to_percent"))
      f.Require("to_percent", [&](double v) { return !(v <= from); },
                "more than from_percent (" + Num(from) + " %)");
    else
      f.Require("from_percent", [&](double v) { return !(v >= to); },
                "less than to_percent (" + Num(to) + " %)");
  }
  if (x.kind == "metric" && f.Has("min"))
    f.Require("max", [&](double v) { return !(v < f.Number("min")); }, "at least min (" + Num(f.Number("min")) + ")");
  if (f.Has("initial") && f.Has("target"))
    f.Require("initial", [&](double v) { return v != f.Number("target"); },
              "a value other than target (" + Num(f.Number("target")) + "): there is no step to measure");
}

// Windows that end before they start, or lie outside [0, t_end].
void CheckWindow(const Expectation& x, Fields& f, double t_end) {
  const std::string run = "the run ends at t_end = " + Num(t_end) + " s";
  auto before_end = [&](double v) { return v <= t_end || SameHit(v, t_end); };
  if (x.kind == "band") f.Require("after", before_end, "a time before the end of the run (" + run + ")");
  if (x.kind == "settling_time")
    f.Require("step_time", [&](double v) { return v >= 0 && before_end(v); },
              "a time from 0 to t_end = " + Num(t_end) + " s");
  if (x.kind != "bound" && x.kind != "metric") return;
  f.Require("from", before_end, "a time before the end of the run (" + run + ")");
  f.Require("to", [](double v) { return v >= 0; }, "a time >= 0 (the run starts at t = 0)");
  const auto [from, to] = WindowOf(f, 0.0, t_end);
  if (std::isnan(from) || std::isnan(to) || !before_end(from) || to < 0) return;  // reported above
  // Both ends lie in the run, so a window that ends before it starts has
  // its `to` given.
  if (from > to && !SameHit(from, to))
    f.Refuse("to", "a time after from (" + Num(from) + " s)");
  else if (x.kind == "metric" && SameHit(from, to))
    f.Refuse(f.Has("to") ? "to" : "from",
             "a window of positive width (from = to = " + Num(from) + " s): a metric is measured over time");
}

// golden columns: a map from a column to its tolerance, a number >= 0.
void CheckGoldenColumns(const Fields& f, const std::vector<std::string>* golden_columns, DiagnosticList& errors) {
  const RawEntry* cols = f.Entry("columns");
  if (!cols) return;
  if (!cols->value.IsMap()) {
    errors.Add(ErrorKind::kBadValue, cols->value_loc(),
               "golden columns: expected a map from a column to its tol, such as {plant.angles[0]: 1e-5}");
    return;
  }
  for (const RawEntry& c : MapEntries(cols->value, cols->origin, "golden columns", errors)) {
    std::string why;
    if (!ParseSignalRef(c.key, &why)) {
      errors.Add(ErrorKind::kBadValue, c.loc(), "golden columns: expected a column such as plant.angles[0]; " + why);
      continue;
    }
    if (golden_columns &&
        std::find(golden_columns->begin(), golden_columns->end(), c.key) == golden_columns->end())
      errors.Add(ErrorKind::kUnknownPort, c.loc(),
                 "golden columns: the golden file has no column '" + c.key + "'" +
                     DidYouMean(c.key, *golden_columns));
    const double tol = NumberOf(c, "golden columns " + c.key, errors);
    if (tol < 0)
      errors.Add(ErrorKind::kOutOfRange, c.value_loc(),
                 "golden columns " + c.key + ": expected a number >= 0, got '" + c.value.Scalar() + "'");
  }
}

// --update-golden writes under the test file's directory (or golden_dir),
// and never over one of the test's inputs.
void CheckGoldenWrite(const Expectation& x, const std::string& test_dir, const std::vector<std::string>& inputs,
                      const DiagramTestOptions& options, DiagnosticList& errors) {
  const std::string dir = test_dir.empty() ? "." : test_dir;
  const bool allowed = PathIsInside(x.subject, dir) ||
                       (!options.golden_dir.empty() && PathIsInside(x.subject, options.golden_dir));
  if (!allowed) {
    errors.Add(ErrorKind::kOutOfRange, x.subject_loc,
               "golden: --update-golden writes only under the test file's directory " +
                   AbsolutePath(dir) + (options.golden_dir.empty() ? "" : " or under --golden-dir " + AbsolutePath(options.golden_dir)) +
                   ", and '" + x.subject + "' (" + AbsolutePath(x.subject) +
                   ") is not; pass --golden-dir DIR to allow writing golden files under DIR");
    return;
  }
  try {
    RefuseToOverwriteInput(x.subject, inputs);
  } catch (const WriteError& e) {
    errors.Add(ErrorKind::kBadValue, x.subject_loc, std::string("golden: ") + e.what());
  }
}

// The signals an expectation reads, each a ParseSignalRef name, with the
// place that names it.
std::vector<std::pair<std::string, SourceLoc>> SignalsOf(const Expectation& x, const Fields& f,
                                                         const std::vector<std::string>& golden_columns) {
  std::vector<std::pair<std::string, SourceLoc>> signals;
  if (x.kind != "golden") signals.emplace_back(x.subject, x.subject_loc);
  for (size_t c = 1; c < golden_columns.size(); ++c) signals.emplace_back(golden_columns[c], x.subject_loc);
  for (const char* field : {"around", "minus", "reference", "control"})
    if (LooksLikeSignal(f.Text(field)) || (std::string(field) == "control" && f.Has(field)))
      signals.emplace_back(f.Text(field), f.Loc(field));
  return signals;
}

// Every signal is well formed (kBadValue) and names a logged or loggable
// output port (kUnknownPort); each is logged for the test.
void LogSignals(const Expectation& x, const std::vector<std::pair<std::string, SourceLoc>>& signals,
                DiagramRun& run, DiagnosticList& errors) {
  for (const auto& [signal, loc] : signals) {
    std::string why;
    if (!ParseSignalRef(signal, &why)) {
      errors.Add(ErrorKind::kBadValue, loc,
                 x.kind + ": expected a signal such as plant.angles[0]; " + why);
      continue;
    }
    try {
      run.Log(signal);
    } catch (const std::invalid_argument& e) {
      errors.Add(ErrorKind::kUnknownPort, loc, "cannot check '" + signal + "': " + e.what());
    }
  }
}

// The test file's inputs: itself, its diagram, its overlays; and the golden
// files it reads (unless they are being rewritten).
std::vector<std::string> InputsOf(const TestFile& file, bool with_goldens) {
  std::vector<std::string> inputs = {file.path, file.diagram};
  inputs.insert(inputs.end(), file.load.overlay_files.begin(), file.load.overlay_files.end());
  if (with_goldens)
    for (const Expectation& x : file.expectations)
      if (x.kind == "golden") inputs.push_back(x.subject);
  return inputs;
}

void CheckExpectations(const TestFile& file, DiagramRun& run, const DiagramTestOptions& options) {
  DiagnosticList errors;
  const double t_end = run.options().t_end;
  const std::vector<std::string> inputs = InputsOf(file, /* with_goldens = */ false);
  for (const Expectation& x : file.expectations) {
    Fields f(x, errors);
    CheckNumbers(x, f);
    CheckMetricName(x, f, errors);
    CheckBounds(x, f);
    CheckWindow(x, f, t_end);
    std::vector<std::string> golden_columns;
    bool golden_read = false;
    if (x.kind == "golden" && options.update_golden) CheckGoldenWrite(x, file.dir, inputs, options, errors);
    if (x.kind == "golden" && !options.update_golden && fs::exists(x.subject)) {
      // Log every column the golden file holds.
      try {
        golden_columns = ReadCsv(x.subject).columns;
        golden_read = true;
      } catch (const std::runtime_error& e) {
        errors.Add(ErrorKind::kBadValue, x.subject_loc, std::string("golden file: ") + e.what());
      }
    }
    if (x.kind == "golden") CheckGoldenColumns(f, golden_read ? &golden_columns : nullptr, errors);
    LogSignals(x, SignalsOf(x, f, golden_columns), run, errors);
  }
  errors.ThrowIfAny();
}

// ---------------------------------------------------------------------------
// Evaluation after the run.

struct Evaluation {
  enum class Outcome { kFailed, kPassed, kBadInput };
  Outcome outcome = Outcome::kFailed;
  std::string measured, bound;
  SourceLoc where;  // for bad input: the field at fault
};

// Bad input: `why`, citing `where`.
Evaluation BadInput(std::string why, SourceLoc where) {
  Evaluation e;
  e.outcome = Evaluation::Outcome::kBadInput;
  e.measured = std::move(why);
  e.where = std::move(where);
  return e;
}

// "no logged sample in [0.2, 0.3] s (the rows nearest are at t = 0 and 1 s)".
std::string NoSampleIn(const std::vector<double>& t, double from, double to) {
  std::string text = "no logged sample in [" + Num(from) + ", " + Num(to) + "] s";
  auto after = std::upper_bound(t.begin(), t.end(), to);
  if (after != t.begin() && after != t.end())
    text += " (the rows nearest are at t = " + Num(*(after - 1)) + " and " + Num(*after) + " s)";
  return text + "; widen the window or log more often (log_dt)";
}

// A golden file's text, as CsvSink writes a log: the header "t,<columns>",
// then one row per line, numbers with 17 significant digits.
std::string GoldenCsv(const MemorySink& m) {
  std::string out = "t";
  for (const std::string& c : m.columns()) out += "," + c;
  out += '\n';
  char number[32];
  auto put = [&](double v) {
    const auto r = std::to_chars(number, number + sizeof number, v, std::chars_format::general, 17);
    out.append(number, r.ptr);
  };
  for (size_t r = 0; r < m.num_rows(); ++r) {
    put(m.times()[r]);
    for (size_t c = 0; c < m.columns().size(); ++c) {
      out += ',';
      put(m.value(r, c));
    }
    out += '\n';
  }
  return out;
}

Evaluation UpdateGolden(const Expectation& x, const DiagramRun& run) {
  Evaluation e;
  const MemorySink& m = run.sink();
  try {
    WriteFileAtomically(x.subject, GoldenCsv(m));
  } catch (const WriteError& ex) {
    e.measured = ex.what();
    return e;
  }
  e.outcome = Evaluation::Outcome::kPassed;
  e.measured = "wrote " + AbsolutePath(x.subject) + " (" + std::to_string(m.num_rows()) + " rows)";
  return e;
}

Evaluation CompareGolden(const Expectation& x, const DiagramRun& run, Fields& f) {
  Evaluation e;
  const std::vector<double>& t = run.times();
  const double tol = f.Number("tol", 1e-6), rtol = f.Number("rtol", 0.0);
  std::map<std::string, double> per_column;
  DiagnosticList checked_before;
  if (const RawEntry* cols = f.Entry("columns"))
    for (const RawEntry& c : MapEntries(cols->value, cols->origin, "golden columns", checked_before))
      per_column[c.key] = NumberOf(c, c.key, checked_before);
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
  e.outcome = worst_ratio <= 1.0 ? Evaluation::Outcome::kPassed : Evaluation::Outcome::kFailed;
  e.measured = "max |diff| " + Num(worst_diff) + (worst_column.empty() ? "" : " (" + worst_column + ")");
  return e;
}

Evaluation Evaluate(const Expectation& x, const DiagramRun& run, Fields& f,
                    const DiagramTestOptions& options) {
  if (x.kind == "golden") return options.update_golden ? UpdateGolden(x, run) : CompareGolden(x, run, f);
  Evaluation e;
  auto verdict = [](bool ok) { return ok ? Evaluation::Outcome::kPassed : Evaluation::Outcome::kFailed; };
  const std::vector<double>& t = run.times();
  std::vector<double> y = run.Signal(x.subject);
  if (y.empty()) return BadInput("no logged sample", x.subject_loc);
  auto value_or_signal = [&](const std::string& field) -> std::vector<double> {
    const std::string text = f.Text(field);
    if (LooksLikeSignal(text)) return run.Signal(text);
    return std::vector<double>(y.size(), f.Number(field, 0.0));
  };
  // Where a window is written: its from, else its to, else the expectation.
  const SourceLoc window_loc = f.Has("from") ? f.Loc("from") : f.Has("to") ? f.Loc("to") : x.loc;

  if (x.kind == "final") {
    const double value = f.Number("value"), tol = f.Number("tol");
    const double last = MeasureError(MeasureKind::kFinal, t, y).value;
    e.outcome = verdict(std::fabs(last - value) <= tol);
    e.measured = InUnit(last, f.Unit("value"));
    e.bound = InUnit(value, f.Unit("value")) + " ± " + InUnit(tol, f.Unit("tol"));
  } else if (x.kind == "band") {
    std::vector<double> around = value_or_signal("around");
    const double within = f.Number("within"), after = f.Number("after", t.front());
    double worst = 0;
    size_t samples = 0;
    for (size_t i = 0; i < y.size(); ++i)
      if (t[i] >= after || SameHit(t[i], after)) {
        worst = std::max(worst, std::fabs(y[i] - around[i]));
        ++samples;
      }
    if (samples == 0) return BadInput(NoSampleIn(t, after, t.back()), f.Loc("after"));
    e.outcome = verdict(worst <= within);
    e.measured = "max |y - " + f.Text("around") + "| = " + InUnit(worst, f.FirstUnit({"within", "around"}));
    e.bound = "<= " + InUnit(within, f.Unit("within")) + " for t >= " + InTimeUnit(after, f.Unit("after"));
  } else if (x.kind == "overshoot" || x.kind == "settling_time" || x.kind == "rise_time") {
    const double target = f.Number("target");
    const double initial = f.Number("initial", y.front());
    if (target == initial)
      return BadInput("no step to measure: the first sample, " + Num(initial) + ", is already the target",
                      f.Loc("target"));
    // The step figures of the measures (MeasureError), over the whole run.
    MeasureOptions so = MetricOptions(f, -INFINITY, INFINITY);
    so.initial = initial;
    const MeasureKind kind = x.kind == "overshoot"       ? MeasureKind::kOvershoot
                             : x.kind == "settling_time" ? MeasureKind::kSettling
                                                         : MeasureKind::kRise;
    const MeasuredValue info = MeasureError(kind, t, y, so);
    if (x.kind == "overshoot") {
      const double max_percent = f.Number("max_percent");
      e.outcome = verdict(info.value <= max_percent);
      e.measured = Num(info.value) + " %";
      e.bound = "<= " + Num(max_percent) + " %";
    } else if (x.kind == "settling_time") {
      const double max = f.Number("max");
      e.bound = "<= " + InTimeUnit(max, f.Unit("max")) + " (band " + Num(so.band_percent) + " %)";
      e.outcome = verdict(info.value <= max);
      e.measured = info.ok() ? InTimeUnit(info.value, f.Unit("max")) : info.why;
    } else {
      const double max = f.Number("max");
      e.bound = "<= " + InTimeUnit(max, f.Unit("max")) + " (" + Num(so.from_percent) + " % to " +
                Num(so.to_percent) + " %)";
      e.outcome = verdict(info.value <= max);
      e.measured = info.ok() ? InTimeUnit(info.value, f.Unit("max")) : info.why;
    }
  } else if (x.kind == "bound") {
    const double max_abs = f.Number("max_abs");
    const auto [from, to] = WindowOf(f, t.front(), t.back());
    MeasureOptions o;
    o.from = from;
    o.to = to;
    const MeasuredValue hi = MeasureError(MeasureKind::kMax, t, y, o), lo = MeasureError(MeasureKind::kMin, t, y, o);
    if (!hi.ok()) return BadInput(NoSampleIn(t, from, to), window_loc);
    const double worst = std::max(std::fabs(hi.value), std::fabs(lo.value));
    e.outcome = verdict(worst <= max_abs);
    e.measured = "max |y| = " + InUnit(worst, f.Unit("max_abs"));
    e.bound = "<= " + InUnit(max_abs, f.Unit("max_abs"));
  } else if (x.kind == "metric") {
    const std::string of = f.Text("of");
    const MeasureKind kind = *MeasureKindNamed(of);
    std::vector<double> minus = value_or_signal(f.Has("reference") ? "reference" : "minus");
    for (size_t i = 0; i < y.size(); ++i) y[i] -= minus[i];
    const MeasureOptions o = MetricOptions(f, t.front(), t.back());
    const MeasuredValue measured = MeasureError(kind, t, y, o);
    double value = measured.value;
    if (measured.no_data)
      return BadInput(measured.why == "no logged sample in the window" ? NoSampleIn(t, o.from, o.to) : measured.why,
                      IsStepMeasure(kind) && f.Has("target") ? f.Loc("target") : window_loc);
    if (kind == MeasureKind::kItae && measured.ok()) {
      value *= f.Number("w1", 1.0);
      if (f.Has("control")) value += f.Number("w2", 0.0) * HeldSquareIntegral(t, run.Signal(f.Text("control")), o.from, o.to);
    }
    const double lo = f.Number("min", -INFINITY), hi = f.Number("max", INFINITY);
    e.outcome = verdict(value >= lo && value <= hi);
    // Shown in the unit of its bounds: %, a time (s by default), or the signal's.
    const bool time = kind == MeasureKind::kRise || kind == MeasureKind::kSettling;
    auto shown = [&](double v, const std::string& unit) -> std::string {
      if (kind == MeasureKind::kOvershoot) return Num(v) + " %";
      return time ? InTimeUnit(v, unit) : InUnit(v, unit);
    };
    const std::string unit = time ? f.FirstUnit({"max", "min"}) : f.FirstUnit({"max", "min", "minus", "reference"});
    e.measured = of + " = " + (measured.ok() ? shown(value, unit) : measured.why);
    e.bound = f.Has("min") && f.Has("max") ? "in [" + shown(lo, f.Unit("min")) + ", " + shown(hi, f.Unit("max")) + "]"
              : f.Has("min")               ? ">= " + shown(lo, f.Unit("min"))
                                           : "<= " + shown(hi, f.Unit("max"));
  }
  return e;
}

// "measured X, expected Y", or what happened when there is no bound (a
// golden file written, or not).
std::string MeasuredText(const ExpectationResult& e) {
  return e.bound.empty() ? e.measured : "measured " + e.measured + ", expected " + e.bound;
}

int CountIf(const DiagramTestResult& r, bool (*what)(const ExpectationResult&)) {
  return static_cast<int>(std::count_if(r.expectations.begin(), r.expectations.end(), what));
}
bool Failed(const ExpectationResult& e) { return !e.passed && !e.bad_input; }
bool BadInputOf(const ExpectationResult& e) { return e.bad_input; }

}  // namespace

bool DiagramTestResult::passed() const {
  if (!failure.empty() || !input_error.empty()) return false;
  return std::all_of(expectations.begin(), expectations.end(),
                     [](const ExpectationResult& r) { return r.passed; });
}

bool DiagramTestResult::bad_input() const {
  return !input_error.empty() || CountIf(*this, BadInputOf) > 0;
}

namespace {
// A test file's load options: its own, with the run's consent and mode.
LoadOptions TestLoadOptions(const TestFile& file, const DiagramTestOptions& options) {
  LoadOptions load = file.load;
  load.allow_plugins = options.load.allow_plugins;
  load.compiled = options.load.compiled;
  load.before_plugin = options.load.before_plugin;
  return load;
}
}  // namespace

LoadedDiagram LoadTestDiagram(const std::string& path, const BlockRegistry& registry,
                              const DiagramTestOptions& options) {
  const TestFile file = ParseTestFile(path);
  return LoadDiagram(file.diagram, registry, TestLoadOptions(file, options));
}

DiagramTestResult RunDiagramTest(const std::string& path, const BlockRegistry& registry,
                                 const DiagramTestOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  TestFile file = ParseTestFile(path);
  file.load = TestLoadOptions(file, options);
  DiagramRun run(file.diagram, registry, file.load);
  CheckExpectations(file, run, options);

  DiagramTestResult result;
  result.file = path;
  result.name = file.name;
  try {
    run.Run();
  } catch (const SimulationError& e) {
    result.failure = e.what();
  } catch (const Interrupted& e) {
    result.failure = e.what();
    result.interrupted = e.signal();
  }
  for (const Expectation& x : file.expectations) {
    ExpectationResult r;
    r.kind = x.kind;
    r.signal = x.subject;
    r.loc = x.loc;
    if (result.interrupted) {
      r.measured = "not checked";
      r.bound = "the run was interrupted";
    } else if (!result.failure.empty()) {
      r.measured = "not run";
      r.bound = "the simulation failed";
    } else {
      DiagnosticList unused;
      Fields f(x, unused);
      try {
        Evaluation e = Evaluate(x, run, f, options);
        r.passed = e.outcome == Evaluation::Outcome::kPassed;
        r.bad_input = e.outcome == Evaluation::Outcome::kBadInput;
        if (r.bad_input) r.loc = e.where;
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

std::vector<std::string> DiagramTestInputs(const std::string& path) {
  try {
    return InputsOf(ParseTestFile(path), /* with_goldens = */ true);
  } catch (const InputError&) {
    return {path};
  }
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
  if (result.interrupted) {
    os << "  STOP  " << result.failure << "; " << result.expectations.size()
       << " expectations not checked\n";
    return;
  }
  if (!result.failure.empty()) os << "  FAIL  the simulation stopped: " << result.failure << "\n";
  // "final plant.angles[0]", "golden fig3.csv", padded to one width.
  auto name_of = [](const ExpectationResult& r) {
    return r.kind + " " + (r.kind == "golden" ? fs::path(r.signal).filename().string() : r.signal);
  };
  size_t width = 0;
  for (const ExpectationResult& r : result.expectations) width = std::max(width, name_of(r).size());
  for (const ExpectationResult& r : result.expectations) {
    std::string what = name_of(r);
    what.resize(width, ' ');
    if (r.bad_input) {
      os << "  BAD   " << what << "  " << r.loc.ToString() << ": " << r.measured << "\n";
      continue;
    }
    os << (r.passed ? "  PASS  " : "  FAIL  ") << what << "  " << MeasuredText(r) << "\n";
  }
  const int bad = CountIf(result, BadInputOf);
  os << "  " << result.expectations.size() << " expectations, " << CountIf(result, Failed) << " failed"
     << (bad ? ", " + std::to_string(bad) + " bad input" : "") << " (" << Num(result.seconds) << " s)\n";
}

int DiagramTestReport::ExitCode() const {
  if (interrupted) return InterruptExitCode(interrupted);
  if (std::any_of(results.begin(), results.end(), [](const DiagramTestResult& r) { return r.bad_input(); }))
    return 2;
  return std::all_of(results.begin(), results.end(), [](const DiagramTestResult& r) { return r.passed(); }) ? 0 : 1;
}

std::string DiagramTestReport::InterruptMessage() const {
  if (!interrupted) return "";
  std::string where;
  size_t ran = results.size();
  if (!results.empty() && results.back().interrupted) {
    const std::string& why = results.back().failure;
    const size_t at = why.find(" at t = ");
    where = (at == std::string::npos ? "" : why.substr(at)) + " of " + results.back().file;
    --ran;
  }
  return "interrupted by " + SignalName(interrupted) + where + "; " + std::to_string(ran) + " of " +
         std::to_string(files) + " test files ran";
}

DiagramTestReport RunDiagramTests(const std::vector<std::string>& files, const BlockRegistry& registry,
                                  const DiagramTestOptions& options, std::ostream& os, std::ostream& err) {
  // Ctrl-C ends the file being run; the files before it are reported.
  const InterruptibleScope interruptible;
  DiagramTestReport report;
  report.files = files.size();
  for (const std::string& file : files) {
    if (const int signal = InterruptSignal()) {
      report.interrupted = signal;
      break;
    }
    DiagramTestResult r;
    try {
      r = RunDiagramTest(file, registry, options);
      PrintDiagramTestResult(r, os);
    } catch (const InputError& e) {
      err << e.what() << "\n";
      r.file = file;
      r.name = file;
      r.input_error = e.what();
    }
    report.interrupted = r.interrupted;
    report.results.push_back(std::move(r));
    if (report.interrupted) break;
  }
  int expectations = 0, failed = 0, bad = 0, bad_files = 0;
  size_t ran = 0;
  for (const DiagramTestResult& r : report.results) {
    if (r.interrupted) continue;
    ++ran;
    expectations += static_cast<int>(r.expectations.size());
    failed += CountIf(r, Failed);
    bad += CountIf(r, BadInputOf);
    bad_files += !r.input_error.empty();
  }
  os << (report.interrupted ? std::to_string(ran) + " of " + std::to_string(files.size())
                            : std::to_string(files.size()))
     << " test files, " << expectations << " expectations, " << failed << " failed"
     << (bad ? ", " + std::to_string(bad) + " bad input" : "")
     << (bad_files ? ", " + std::to_string(bad_files) + (bad_files == 1 ? " file is" : " files are") + " bad input" : "")
     << (report.interrupted ? "; interrupted" : "") << "\n";
  return report;
}

namespace {

// The code point of the UTF-8 sequence at text[i], and its length; a byte
// that does not start a valid, shortest sequence gives -1 and 1.
std::pair<long, size_t> DecodeUtf8(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  if (b < 0x80) return {b, 1};
  const size_t n = b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
  if (n == 0 || i + n > text.size()) return {-1, 1};
  long cp = b & (n == 2 ? 0x1F : n == 3 ? 0x0F : 0x07);
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {-1, 1};
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  const long shortest = n == 2 ? 0x80 : n == 3 ? 0x800 : 0x10000;
  if (cp < shortest || cp > 0x10FFFF) return {-1, 1};
  return {cp, n};
}

}  // namespace

std::string EscapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const auto [cp, n] = DecodeUtf8(text, i);
    switch (cp) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: {
        const bool allowed = cp >= 0x20 && !(cp >= 0xD800 && cp <= 0xDFFF) && cp != 0xFFFE && cp != 0xFFFF;
        if (allowed) out.append(text.substr(i, n));
        else out += "\xEF\xBF\xBD";  // U+FFFD, the replacement character
      }
    }
    i += n;
  }
  return out;
}

std::string JUnitXml(const std::vector<DiagramTestResult>& results) {
  // What one expectation (or a malformed file) adds to the counts.
  struct Counts {
    size_t tests = 0, failures = 0, errors = 0, skipped = 0;
    void Add(const Counts& c) {
      tests += c.tests, failures += c.failures, errors += c.errors, skipped += c.skipped;
    }
    // The attributes, each only when it is not 0 (tests always).
    std::string Attributes() const {
      std::string a = "tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\"";
      if (errors) a += " errors=\"" + std::to_string(errors) + "\"";
      if (skipped) a += " skipped=\"" + std::to_string(skipped) + "\"";
      return a;
    }
  };
  auto counts_of = [](const DiagramTestResult& r) {
    Counts c;
    if (!r.input_error.empty()) return Counts{1, 0, 1, 0};
    for (const ExpectationResult& e : r.expectations) {
      ++c.tests;
      if (r.interrupted) ++c.skipped;
      else if (e.bad_input) ++c.errors;
      else c.failures += !e.passed;
    }
    return c;
  };
  Counts total;
  for (const DiagramTestResult& r : results) total.Add(counts_of(r));
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"blockflow\" " << total.Attributes() << ">\n";
  for (const DiagramTestResult& r : results) {
    const std::string classname = EscapeXml(fs::path(r.file).stem().string());
    out << "  <testsuite name=\"" << EscapeXml(r.name) << "\" file=\"" << EscapeXml(r.file) << "\" "
        << counts_of(r).Attributes() << " time=\"" << r.seconds << "\">\n";
    if (!r.input_error.empty()) {
      const std::string first_line = r.input_error.substr(0, r.input_error.find('\n'));
      out << "    <testcase classname=\"" << classname << "\" name=\"the test file\">\n"
          << "      <error type=\"bad-input\" message=\"" << EscapeXml(first_line) << "\">"
          << EscapeXml(r.input_error) << "</error>\n    </testcase>\n";
    }
    for (const ExpectationResult& e : r.expectations) {
      out << "    <testcase classname=\"" << classname << "\" name=\"" << EscapeXml(e.kind + " " + e.signal) << "\"";
      if (e.passed) {
        out << "/>\n";
        continue;
      }
      if (r.interrupted) {
        out << ">\n      <skipped message=\"" << EscapeXml("not checked: " + r.failure) << "\"/>\n    </testcase>\n";
        continue;
      }
      if (e.bad_input) {
        const std::string msg = e.loc.ToString() + ": " + e.measured;
        out << ">\n      <error type=\"bad-input\" message=\"" << EscapeXml(msg) << "\">" << EscapeXml(msg)
            << "</error>\n    </testcase>\n";
        continue;
      }
      const std::string msg = MeasuredText(e) + (r.failure.empty() ? "" : "; " + r.failure);
      out << ">\n      <failure message=\"" << EscapeXml(msg) << "\">" << EscapeXml(e.loc.ToString() + ": " + msg)
          << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
  return out.str();
}

void WriteJUnit(const std::vector<DiagramTestResult>& results, const std::string& path) {
  WriteFileAtomically(path, JUnitXml(results));
}

}  // namespace blockflow
