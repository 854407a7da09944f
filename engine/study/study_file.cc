#include "blockflow/engine/study/study_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numeric>
#include <sstream>

#include "blockflow/engine/integers.h"

#include "blockflow/engine/load/values.h"

namespace blockflow::loader_internal {

namespace fs = std::filesystem;

std::string ResolveRelative(const std::string& dir, const std::string& file) {
  fs::path p(file);
  return (p.is_relative() ? fs::path(dir) / p : p).lexically_normal().string();
}

const std::vector<std::string>& StudyKeys() {
  static const std::vector<std::string> keys = {"file_format", "name", "description", "diagram",
                                                "set",         "params", "t_end"};
  return keys;
}

YAML::Node ReadStudyFile(const std::string& path, DiagnosticList& errors) {
  YAML::Node root;
  if (!ReadYaml(path, 1u << 20, SourceLoc{}, ErrorKind::kIncludeMissing, &root, errors))
    errors.ThrowIfAny();
  if (!root.IsMap()) {
    errors.Add(ErrorKind::kBadValue, LocOf(root, Origin{path}),
               "the file must be a map that names a diagram:");
    errors.ThrowIfAny();
  }
  return root;
}

YAML::Node ReadStudyText(const std::string& text, const std::string& label, DiagnosticList& errors) {
  YAML::Node root;
  if (text.size() > (1u << 20)) {
    errors.Add(ErrorKind::kFileTooLarge, SourceLoc{label}, "a study's text is at most 1 MiB, this one is " +
                                                               std::to_string(text.size()) + " bytes");
    errors.ThrowIfAny();
  }
  if (!ParseYamlText(text, label, &root, errors)) errors.ThrowIfAny();
  if (!root.IsMap()) {
    errors.Add(ErrorKind::kBadValue, LocOf(root, Origin{label}), "the study must be a map that names a diagram:");
    errors.ThrowIfAny();
  }
  return root;
}

bool ParseStudyKey(const RawEntry& e, const std::string& dir, StudyHeader& header,
                   DiagnosticList& errors) {
  auto texts = [&](const char* what) {
    std::vector<std::string> out;
    if (e.value.IsScalar()) {
      out.push_back(e.value.Scalar());
    } else if (e.value.IsSequence()) {
      for (const YAML::Node& n : e.value) {
        if (n.IsScalar()) out.push_back(n.Scalar());
        else errors.Add(ErrorKind::kBadValue, LocOf(n, e.origin), std::string(what) + " items are text");
      }
    } else {
      errors.Add(ErrorKind::kBadValue, e.value_loc(), std::string(what) + " is a list");
    }
    return out;
  };
  if (e.key == "file_format") {
    header.has_format = true;
    if (!e.value.IsScalar() || e.value.Scalar() != "1")
      errors.Add(ErrorKind::kFileFormat, e.value_loc(), "file_format must be 1");
  } else if (e.key == "name") {
    if (e.value.IsScalar()) header.name = e.value.Scalar();
  } else if (e.key == "description") {
  } else if (e.key == "diagram") {
    header.has_diagram = true;
    if (!e.value.IsScalar()) errors.Add(ErrorKind::kBadValue, e.value_loc(), "diagram: is a file name");
    else header.diagram = ResolveRelative(dir, e.value.Scalar());
  } else if (e.key == "set") {
    if (e.value.IsMap()) {
      for (const RawEntry& s : MapEntries(e.value, e.origin, "set", errors)) {
        YAML::Emitter out;
        out << YAML::Flow << s.value;
        header.load.sets.push_back(s.key + "=" + out.c_str());
      }
    } else {
      for (const std::string& s : texts("set")) header.load.sets.push_back(s);
    }
  } else if (e.key == "params") {
    for (const std::string& s : texts("params"))
      header.load.overlay_files.push_back(ResolveRelative(dir, s));
  } else if (e.key == "t_end") {
    ParamValue v;
    if (NodeToValue(e.value, e.origin, "s", Scope{}, "t_end", &v, errors)) {
      if (v.shape != ParamValue::Shape::kScalar || !(v.data[0] > 0) || !std::isfinite(v.data[0]))
        errors.Add(ErrorKind::kOutOfRange, e.value_loc(), "t_end must be a finite time > 0");
      else header.load.t_end = v.data[0];
    }
  } else {
    return false;
  }
  return true;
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

// Header keys, then the study's own; reports unknown keys.
StudyBase ParseStudy(const std::string& path, const YAML::Node& root, const std::string& what,
                     const std::vector<std::string>& own_keys, DiagnosticList& errors,
                     const std::function<void(const RawEntry&)>& own) {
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
               "unknown key '" + e.key + "'" + DidYouMean(e.key, keys) + "; " + what + " has: " + JoinNames(keys));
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


}  // namespace blockflow::loader_internal
