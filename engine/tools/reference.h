// The reference of the block types and the solver options, from their
// declarations (the descriptors, solvers/solver_options.h): printed by
// `blockflow blocks TYPE` and `blockflow solvers`, and written as
// docs/blocks.md by `blockflow blocks --markdown` (a test keeps the
// committed page current). One source, three uses.
#pragma once

#include <iosfwd>
#include <string>

#include "blockflow/engine/registry.h"

namespace blockflow {

// One type as text: summary, equations, inputs, outputs, parameters.
void PrintBlockReference(const BlockDescriptor& descriptor, std::ostream& os);
// The solver options as text.
void PrintSolverReference(std::ostream& os);
// docs/blocks.md: every type of the registry, then the solver options.
std::string ReferenceMarkdown(const BlockRegistry& registry);

}  // namespace blockflow
