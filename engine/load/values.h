// Internal to the loader: parameter values from YAML nodes (numbers,
// quantities with units, expressions, vectors, matrices), and their check
// against a parameter's spec.
#pragma once

#include <string>

#include "blockflow/engine/descriptor.h"
#include "blockflow/engine/load/expression.h"
#include "blockflow/engine/load/raw.h"

namespace blockflow::loader_internal {

// The most numbers one value may hold. A YAML alias costs a few bytes and
// repeats its list wherever it is used, so a small file can describe a
// matrix of millions of entries; such a value is refused before it is
// read.
constexpr size_t kMaxValueNumbers = size_t{1} << 16;

// Converts one scalar text to a number in SI, checking its unit against
// `unit` ("" dimensionless, "any", or an SI unit). Returns false and adds a
// diagnostic when it cannot; *is_string is set for text that is not a
// number at all (a choice such as 'sign').
bool ScalarToNumber(const std::string& text, const std::string& unit, const SourceLoc& loc,
                    const std::string& what, double* out, bool* is_string, DiagnosticList& errors);

// Evaluates a node (number, quantity, expression, list, list of lists, or a
// name) into a ParamValue. Returns false and adds diagnostics on failure,
// among them a list of more than kMaxValueNumbers numbers.
bool NodeToValue(const YAML::Node& node, const Origin& origin, const std::string& unit,
                 const Scope& scope, const std::string& what, ParamValue* out,
                 DiagnosticList& errors);

// Checks a value against its spec: shape, finiteness, constraint, choices.
bool CheckValue(const ParamSpec& spec, const std::string& what, ParamValue* v,
                DiagnosticList& errors);

}  // namespace blockflow::loader_internal
