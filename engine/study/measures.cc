#include "blockflow/engine/study/study.h"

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

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/integers.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/load/values.h"
#include "blockflow/engine/random.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/study/study_file.h"
#include "blockflow/engine/units.h"

namespace blockflow {

namespace fs = std::filesystem;
using namespace loader_internal;

namespace {

// The keys every measure takes besides its kind, and those of `kind`.
std::vector<std::string> KeysOf(MeasureKind kind, bool named) {
  std::vector<std::string> keys = {"reference", "minus", "from", "to", "weight"};
  if (named) keys.push_back("name");
  if (kind == MeasureKind::kItae) keys.insert(keys.end(), {"control", "w1", "w2"});
  for (const std::string& k : MeasureOptionNames(kind)) keys.push_back(k);
  return keys;
}

// True when the text names a signal (block.port[i]) rather than a value.
bool NamesSignal(const std::string& text) {
  double v;
  std::string unit;
  return !text.empty() && text[0] != '=' && !SplitQuantity(text, &v, &unit) && text.find('.') != std::string::npos;
}

Measure ParseMeasure(const YAML::Node& node, const Origin& origin, bool named,
                     DiagnosticList& errors) {
  Measure m;
  m.loc = LocOf(node, origin);
  const std::vector<std::string>& kinds = MeasureKindNames();
  if (!node.IsMap() || node.size() == 0) {
    errors.Add(ErrorKind::kBadValue, m.loc,
               "a measure is a map such as {itae: plant.angles, reference: ref.y}");
    return m;
  }
  std::vector<RawEntry> entries = MapEntries(node, origin, "a measure", errors);
  // The kind is the key that names the signal; `name` may come first.
  bool have_kind = false;
  for (const RawEntry& e : entries) {
    if (std::optional<MeasureKind> kind = MeasureKindNamed(e.key)) {
      if (have_kind) errors.Add(ErrorKind::kBadValue, e.loc(), "a measure has one kind");
      have_kind = true;
      m.kind = *kind;
      m.signal = e.value.IsScalar() ? e.value.Scalar() : "";
      if (m.name.empty()) m.name = e.key + " " + m.signal;
    }
  }
  if (!have_kind) {
    errors.Add(ErrorKind::kMissingKey, m.loc, "a measure needs one of: " + JoinNames(kinds));
    return m;
  }
  const std::vector<std::string> keys = KeysOf(m.kind, named);
  const size_t problems = errors.size();
  MeasureOptions& o = m.options;
  for (const RawEntry& e : entries) {
    if (MeasureKindNamed(e.key)) continue;
    const std::string text = e.value.IsScalar() ? e.value.Scalar() : "";
    if (std::find(keys.begin(), keys.end(), e.key) == keys.end()) {
      errors.Add(ErrorKind::kUnknownKey, e.loc(),
                 "unknown key '" + e.key + "' in a measure" + DidYouMean(e.key, keys) + "; " + NameOf(m.kind) +
                     " takes: " + JoinNames(keys) + " (docs/format.md#measures)");
    } else if (e.key == "name") {
      m.name = text;
    } else if (e.key == "reference" || e.key == "minus") {
      if (NamesSignal(text)) m.reference = text;
      else m.reference_value = NumberOf(e.value, origin, e.key, errors);
    } else if (e.key == "control") {
      m.control = text;
    } else {
      const double v = NumberOf(e.value, origin, e.key, errors);
      if (e.key == "w1") m.w1 = v;
      else if (e.key == "w2") m.w2 = v;
      else if (e.key == "weight") m.weight = v;
      else if (e.key == "from") m.from = o.from = v;
      else if (e.key == "to") m.to = o.to = v;
      else if (e.key == "target") o.target = v;
      else if (e.key == "initial") o.initial = v;
      else if (e.key == "step_time") o.step_time = v;
      else if (e.key == "band_percent") o.band_percent = v;
      else if (e.key == "from_percent") o.from_percent = v;
      else if (e.key == "to_percent") o.to_percent = v;
      else if (e.key == "period") o.period = v;
    }
  }
  if (errors.size() == problems)
    if (std::string problem = CheckMeasureOptions(o); !problem.empty())
      errors.Add(ErrorKind::kOutOfRange, m.loc, NameOf(m.kind) + " " + m.signal + ": " + problem);
  return m;
}

}  // namespace

namespace loader_internal {
std::vector<Measure> ParseMeasures(const RawEntry& e, bool named, DiagnosticList& errors) {
  std::vector<Measure> out;
  if (!e.value.IsSequence() || e.value.size() == 0) {
    errors.Add(ErrorKind::kBadValue, e.value_loc(), e.key + ": is a list of measures");
    return out;
  }
  for (const YAML::Node& n : e.value) out.push_back(ParseMeasure(n, e.origin, named, errors));
  return out;
}
}  // namespace loader_internal

namespace {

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
  if (t.empty()) throw std::invalid_argument("the run logged nothing");
  std::vector<double> out, e(t.size()), u(t.size());
  for (size_t k = 0; k < measures_.size(); ++k) {
    const Measure& m = measures_[k];
    const Columns& c = columns_[k];
    MeasureOptions o = m.options;
    o.from = m.from.value_or(-INFINITY);
    o.to = m.to.value_or(INFINITY);
    double value = 0.0;
    for (size_t ch = 0; ch < c.signal.size(); ++ch) {
      for (size_t r = 0; r < t.size(); ++r)
        e[r] = sink.value(r, c.signal[ch]) -
               (c.reference.empty() ? m.reference_value : sink.value(r, c.reference[ch]));
      const MeasuredValue v = MeasureError(m.kind, t, e, o);
      if (!v.ok()) throw std::invalid_argument(m.name + ": " + v.why);
      value += (m.kind == MeasureKind::kItae ? m.w1 : 1.0) * v.value;
    }
    for (int col : c.control) {
      for (size_t r = 0; r < t.size(); ++r) u[r] = sink.value(r, col);
      value += m.w2 * HeldSquareIntegral(t, u, o.from, o.to);
    }
    out.push_back(m.weight * value);
  }
  return out;
}

std::vector<std::string> StudyFilesRead(const StudyBase& base, const BlockRegistry& registry,
                                        const std::vector<LoadOptions>& more) {
  std::vector<std::string> files = StudyInputs(base, more);
  for (const SubsystemInstance& s : LoadDiagram(base.diagram, registry, base.load).subsystems)
    if (std::find(files.begin(), files.end(), s.file) == files.end()) files.push_back(s.file);
  return files;
}

std::vector<std::string> StudyInputs(const StudyBase& base, const std::vector<LoadOptions>& more) {
  std::vector<std::string> inputs = {base.file, base.diagram};
  inputs.insert(inputs.end(), base.load.overlay_files.begin(), base.load.overlay_files.end());
  for (const LoadOptions& load : more)
    inputs.insert(inputs.end(), load.overlay_files.begin(), load.overlay_files.end());
  return inputs;
}

}  // namespace blockflow
