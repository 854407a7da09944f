#include "engine/study_file.h"

#include <cmath>
#include <filesystem>

#include "engine/loader_values.h"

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

}  // namespace blockflow::loader_internal
