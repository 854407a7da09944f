// The diagram's own parameters (`parameters:` at the top of a diagram,
// "Kp") that a sweep or a tune varies, beside the blocks' ("ctrl.k"): a
// name without a dot is one of them (docs/format.md#diagram-parameters).
//
// A set of values is derived into the block parameters that use them,
// through `= expressions`, other diagram parameters and subsystems'
// parameters:, exactly as `blockflow run --set Kp=value` derives them
// (ParameterDeriver, engine/load/loader.h): the diagram's expressions are
// evaluated again, and nothing is constructed or built. The derived values
// are set into a run's context (Context::SetParameter), on the diagram
// built once. What a diagram parameter must not reach, since it is fixed
// when the diagram is built, is refused before the first run, naming the
// parameter and what it reaches: a block parameter that its block does not
// keep in its context (a width, a sample time, a choice, a table it
// compiles), and the diagram's t_end, solver and log_dt.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/context.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/diagram.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/registry.h"

namespace blockflow {

class DiagramParameters {
 public:
  // A name a study file gives that means a diagram parameter.
  static bool Names(const std::string& name) { return name.find('.') == std::string::npos; }

  // Resolves `names` in the diagram (built from `diagram` with `load`);
  // each problem goes to `errors`, citing names[k]'s entry locs[k]: a
  // name the diagram lacks (with the closest), one whose value is not one
  // number, one that reaches something fixed at build time (above).
  DiagramParameters(const std::string& diagram, const BlockRegistry& registry, const LoadOptions& load,
                    const Diagram& built, std::vector<std::string> names, std::vector<SourceLoc> locs,
                    DiagnosticList& errors);
  ~DiagramParameters();

  bool empty() const { return names_.empty(); }
  size_t size() const { return names_.size(); }
  const std::string& name(size_t k) const { return names_[k]; }
  // Its value in the diagram.
  double nominal(size_t k) const { return nominal_[k]; }

  // The block parameters' values for values[k] of names[k], one vector
  // per block parameter reached. Throws InputError for what the loader
  // would refuse (a value a block parameter's spec refuses), and
  // std::invalid_argument for a value a parameter's rule refuses in the
  // context, naming it ("gives g.k = -2, which must be > 0, got -2").
  std::vector<std::vector<double>> Derive(const std::vector<double>& values) const;
  // Sets derived values into a run's context (thread-safe: reads only).
  void Apply(const std::vector<std::vector<double>>& derived, Context& context) const;
  // Holds every block parameter that Apply sets tunable in `options`
  // (DeclareTunable, engine/study/batch.h).
  void DeclareTunable(SimulationOptions& options) const;

 private:
  struct Target {
    int block = -1, param = -1;
    std::string name;  // "block.param"
  };

  std::unique_ptr<ParameterDeriver> deriver_;
  std::vector<std::string> names_;
  std::vector<double> nominal_;
  std::vector<Target> targets_;  // in the order of Derive's result
  const Diagram* built_ = nullptr;
};

}  // namespace blockflow
