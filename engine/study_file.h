// Internal: what test, tune and sweep files share — the diagram they name,
// relative to the file, and how it is overridden (set:, params:, t_end:).
#pragma once

#include <string>
#include <vector>

#include "engine/loader.h"
#include "engine/loader_raw.h"

namespace blockflow::loader_internal {

// A path written in a study file, relative to that file's directory.
std::string ResolveRelative(const std::string& dir, const std::string& file);

// The diagram and its overrides, as study files write them.
struct StudyHeader {
  std::string name;
  std::string diagram;  // resolved
  LoadOptions load;
  bool has_format = false, has_diagram = false;
};

// Reads one top-level key of a study file into `header` when it is one of
// file_format, name, description, diagram, set, params, t_end; returns false
// for any other key. Problems go to `errors`.
bool ParseStudyKey(const RawEntry& e, const std::string& dir, StudyHeader& header,
                   DiagnosticList& errors);

// The keys ParseStudyKey reads.
const std::vector<std::string>& StudyKeys();

// Reads a study file's YAML; its root must be a map.
YAML::Node ReadStudyFile(const std::string& path, DiagnosticList& errors);

}  // namespace blockflow::loader_internal
