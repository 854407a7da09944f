#include "blockflow/engine/param_spec.h"

#include <utility>

namespace blockflow {

ParameterError::ParameterError(const std::string& block, const std::string& type,
                               std::string parameter, ErrorKind kind, std::string problem)
    : std::invalid_argument("block '" + block + "' (" + type + "), parameter '" + parameter +
                            "': " + problem),
      parameter_(std::move(parameter)), kind_(kind), problem_(std::move(problem)) {}

}  // namespace blockflow
