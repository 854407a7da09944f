// One parameter of a block type, stated once: its name, kind, unit,
// default, constraint and meaning. The same ParamSpec value is the row of
// the type's descriptor (the loader validates a diagram against it,
// `blockflow blocks` prints it, docs/blocks.md is generated from it) and
// the declaration in the block's constructor (Block::DeclareParameter),
// whose rule Context::SetParameter enforces on every value set later:
//
//   const ParamSpec kOmegaO{.name = "omega_o", .type = ParamType::kChannels,
//                           .unit = "rad/s", .required = true,
//                           .constraint = Constraint::Positive(),
//                           .doc = "observer bandwidth"};
//   ...
//   omega_o_ = DeclareParameter(kOmegaO, std::move(omega_o), /* size = */ width);
//
// docs/adding.md#adding-a-block shows a whole block.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "blockflow/engine/constraint.h"
#include "blockflow/engine/diagnostics.h"

namespace blockflow {

enum class ParamType {
  kReal,        // one number
  kChannels,    // one number per channel, or one for every channel
  kVector,      // a list of numbers of any length (or one number)
  kMatrix,      // a list of lists, row-major (a list is one row)
  kInt,         // an integer
  kChoice,      // one of `choices`
  kBool,        // true or false
  kSampleTime,  // a period > 0, [period, offset], or continuous/inherited/constant
  kTable,       // a list of rows [t, value...], e.g. [[0, 1], [2, 0.5]]
  kString,      // any text ("+-" for a sum's signs)
};

// Written with designated initializers, in this order; a field left out
// keeps its default (every field has one, so that -Wextra is quiet).
struct ParamSpec {
  std::string name{};
  ParamType type = ParamType::kReal;
  // The SI unit the value is in: "" for a plain number (a unit is an
  // error), "any" for a signal value that may carry any unit, else e.g.
  // "s", "rad", "rad/s", "kg*m^2", "N*m".
  std::string unit{};
  // The default as YAML text ("0", "[1, 0]", "sign"); empty for none.
  std::string default_value{};
  bool required = false;
  Constraint constraint{};
  std::vector<std::string> choices{};  // kChoice
  std::string doc{};

  // What every numeric value of the parameter must satisfy: the
  // constraint, and a whole number for kInt.
  ValueRule rule() const { return {constraint, type == ParamType::kInt}; }
};

// A parameter value a block refuses, thrown by its constructor: a value
// its spec's rule refuses or of the wrong size (Block::DeclareParameter),
// or a check no constraint can express (Block::FailParameter, e.g. den[0]
// != 0). what() is "block 'obs' (leso), parameter 'omega_o': must be > 0,
// got 0". A registered factory's ParameterError becomes an InputError of
// `kind()` at the parameter's place in the diagram file (BlockRegistry).
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(const std::string& block, const std::string& type, std::string parameter,
                 ErrorKind kind, std::string problem);

  const std::string& parameter() const { return parameter_; }
  ErrorKind kind() const { return kind_; }
  // What is wrong, without the block and the parameter: "must be > 0, got 0".
  const std::string& problem() const { return problem_; }

 private:
  std::string parameter_;
  ErrorKind kind_;
  std::string problem_;
};

}  // namespace blockflow
