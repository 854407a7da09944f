#include "blockflow/solvers/solver_config.h"

#include <cmath>
#include <stdexcept>

#include "blockflow/solvers/arkode_integrator.h"
#include "blockflow/solvers/auto_integrator.h"
#include "blockflow/solvers/cvode_integrator.h"
#include "blockflow/solvers/explicit_rk_integrator.h"
#include "blockflow/solvers/rk4_integrator.h"

namespace blockflow {

void SolverConfig::Validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(rtol)) throw std::invalid_argument("solver rtol must be > 0");
  if (!positive(atol)) throw std::invalid_argument("solver atol must be > 0");
  if (!(std::isfinite(max_step) && max_step >= 0.0))
    throw std::invalid_argument("solver max_step must be >= 0 (0: no limit)");
  if (max_num_steps < 1)
    throw std::invalid_argument("solver max_num_steps must be >= 1");
  if (!positive(h)) throw std::invalid_argument("solver h must be > 0");
  if (!(std::isfinite(initial_step) && initial_step >= 0.0))
    throw std::invalid_argument("solver initial_step must be >= 0 (0: the solver's estimate)");
  if (max_consecutive_crossings < 1)
    throw std::invalid_argument("solver max_consecutive_crossings must be >= 1");
}

bool IsFixedStep(SolverConfig::Type type) {
  using T = SolverConfig::Type;
  switch (type) {
    case T::kOde1: case T::kOde2: case T::kOde3: case T::kOde4: case T::kOde5: case T::kOde8:
      return true;
    default:
      return false;
  }
}

bool IsCvode(SolverConfig::Type type) {
  using T = SolverConfig::Type;
  return type == T::kCvode || type == T::kOde15s || type == T::kOde113;
}

std::unique_ptr<ContinuousSolver> MakeSolver(const SolverConfig& config,
                                             OdeSystem& system) {
  config.Validate();
  if (config.type == SolverConfig::Type::kOde4)
    return std::make_unique<Rk4Integrator>(system, config.h, config.max_num_steps);
  if (IsFixedStep(config.type))
    return std::make_unique<ExplicitRkIntegrator>(system, config.type, config.h,
                                                  config.max_num_steps);
  if (IsCvode(config.type)) return std::make_unique<CvodeIntegrator>(system, config);
  if (IsArkode(config.type)) return std::make_unique<ArkodeIntegrator>(system, config);
  if (config.type == SolverConfig::Type::kAuto) return std::make_unique<AutoIntegrator>(system, config);
  throw std::invalid_argument("solver type not available yet");
}

}  // namespace blockflow
