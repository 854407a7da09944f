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

namespace blockflow {

namespace fs = std::filesystem;
using namespace loader_internal;

namespace {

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
                 "unknown key '" + e.key + "' in a measure" + DidYouMean(e.key, keys) +
                     "; a measure starts with one of: " + JoinNames(kMeasureKinds));
    }
  }
  if (!have_kind)
    errors.Add(ErrorKind::kMissingKey, m.loc, "a measure needs one of: " + JoinNames(kMeasureKinds));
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

std::vector<std::string> StudyInputs(const StudyBase& base, const std::vector<LoadOptions>& more) {
  std::vector<std::string> inputs = {base.file, base.diagram};
  inputs.insert(inputs.end(), base.load.overlay_files.begin(), base.load.overlay_files.end());
  for (const LoadOptions& load : more)
    inputs.insert(inputs.end(), load.overlay_files.begin(), load.overlay_files.end());
  return inputs;
}

}  // namespace blockflow
