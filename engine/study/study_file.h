// Internal: what test, tune and sweep files share — the diagram they name,
// relative to the file, and how it is overridden (set:, params:, t_end:).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/study/study.h"
#include "blockflow/engine/load/raw.h"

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
// The same from text (at most 1 MiB); `label` names it in messages.
YAML::Node ReadStudyText(const std::string& text, const std::string& label, DiagnosticList& errors);

// ---------------------------------------------------------------------------
// What the tune and sweep parsers share.

// A number (with units and expressions) from a node, or NaN with a
// diagnostic.
double NumberOf(const YAML::Node& node, const Origin& origin, const std::string& what,
                DiagnosticList& errors);
// A whole number in [lo, hi] from a node, or nothing with a diagnostic
// (the range is checked before any conversion).
std::optional<long long> IntegerOf(const YAML::Node& node, const Origin& origin, const std::string& what,
                                   long long lo, long long hi, DiagnosticList& errors);
// Seeds are in [0, 2^32).
constexpr long long kMaxSeed = 4294967295LL;
// A number as the messages print it (12 significant digits).
std::string Number(double v);
// A pair [a, b] of finite numbers; false (with a diagnostic) otherwise.
bool PairOf(const YAML::Node& node, const Origin& origin, const std::string& what, double* a,
            double* b, DiagnosticList& errors);
// A list of measures (measures.cc); `named`: a measure may have a name.
std::vector<Measure> ParseMeasures(const RawEntry& e, bool named, DiagnosticList& errors);
// The header keys of a study file (ParseStudyKey), then the study's own
// keys, each handed to `own`; reports unknown keys and a missing
// file_format or diagram.
StudyBase ParseStudy(const std::string& path, const YAML::Node& root, const std::string& what,
                     const std::vector<std::string>& own_keys, DiagnosticList& errors,
                     const std::function<void(const RawEntry&)>& own);
// The overrides of `a`, then those of `b` (b's t_end wins).
LoadOptions Merge(const LoadOptions& a, const LoadOptions& b);
// Mean and population standard deviation by two passes; NaN for none.
std::pair<double, double> MeanAndStd(const std::vector<double>& values);

}  // namespace blockflow::loader_internal
