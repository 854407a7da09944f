#include "blockflow/solvers/explicit_rk_integrator.h"

#include <arkode/arkode_butcher_erk.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "blockflow/solvers/fixed_step.h"

namespace blockflow {
namespace {

// A Butcher table: a (stages x stages, row-major, strictly lower), b, c.
struct ButcherTable {
  const char* name = "";
  int order = 0;
  int stages = 0;
  std::vector<double> a, b, c;
};

ButcherTable Euler() {
  ButcherTable table;
  table.name = "ode1";
  table.order = 1;
  table.stages = 1;
  table.a = {0.0};
  table.b = {1.0};
  table.c = {0.0};
  return table;
}

// SUNDIALS' table `id`, whose method (weights b) is of order `order`.
ButcherTable LoadErk(const char* name, ARKODE_ERKTableID id, const char* id_name, int order) {
  struct Free {
    void operator()(ARKodeButcherTableMem* table) const { ARKodeButcherTable_Free(table); }
  };
  const std::unique_ptr<ARKodeButcherTableMem, Free> loaded(ARKodeButcherTable_LoadERK(id));
  if (!loaded)
    throw std::runtime_error(std::string("ARKodeButcherTable_LoadERK(") + id_name + ") failed");
  if (loaded->q != order)
    throw std::logic_error(std::string(id_name) + " is of order " + std::to_string(loaded->q) +
                           ", not " + std::to_string(order));
  ButcherTable table;
  table.name = name;
  table.order = order;
  table.stages = loaded->stages;
  const int s = table.stages;
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < s; ++j) table.a.push_back(loaded->A[i][j]);
    table.b.push_back(loaded->b[i]);
    table.c.push_back(loaded->c[i]);
  }
  return table;
}

ButcherTable TableOf(SolverConfig::Type type) {
  using T = SolverConfig::Type;
  switch (type) {
    case T::kOde1: return Euler();
    case T::kOde2: return LoadErk("ode2", ARKODE_HEUN_EULER_2_1_2, "ARKODE_HEUN_EULER_2_1_2", 2);
    case T::kOde3:
      return LoadErk("ode3", ARKODE_BOGACKI_SHAMPINE_4_2_3, "ARKODE_BOGACKI_SHAMPINE_4_2_3", 3);
    case T::kOde5:
      return LoadErk("ode5", ARKODE_DORMAND_PRINCE_7_4_5, "ARKODE_DORMAND_PRINCE_7_4_5", 5);
    case T::kOde8: return LoadErk("ode8", ARKODE_FEHLBERG_13_7_8, "ARKODE_FEHLBERG_13_7_8", 8);
    default:
      throw std::invalid_argument(
          "ExplicitRkIntegrator takes ode1, ode2, ode3, ode5 or ode8 (ode4 is Rk4Integrator)");
  }
}

// Which stages a step needs: those the solution weighs and those a needed
// later stage reads.
std::vector<bool> NeededStages(const ButcherTable& table) {
  const int s = table.stages;
  std::vector<bool> needed(s, false);
  for (int i = s - 1; i >= 0; --i) {
    needed[i] = table.b[i] != 0.0;
    for (int j = i + 1; j < s && !needed[i]; ++j)
      needed[i] = needed[j] && table.a[j * s + i] != 0.0;
  }
  return needed;
}

}  // namespace

ExplicitRkIntegrator::ExplicitRkIntegrator(OdeSystem& system, SolverConfig::Type type, double h,
                                           long max_num_steps)
    : system_(&system), h_(h), max_num_steps_(max_num_steps), crossings_(system) {
  const ButcherTable table = TableOf(type);
  name_ = table.name;
  order_ = table.order;
  const int s = table.stages;
  const std::vector<bool> needed = NeededStages(table);
  for (int i = 0; i < s; ++i) {
    if (!needed[i]) continue;
    Stage stage{i, table.c[i], {}};
    // A needed stage reads only needed stages (NeededStages).
    for (int j = 0; j < i; ++j)
      if (table.a[i * s + j] != 0.0) stage.terms.push_back({j, table.a[i * s + j]});
    stages_.push_back(std::move(stage));
    if (table.b[i] != 0.0) weights_.push_back({i, table.b[i]});
  }
  const size_t n = system.size();
  x_.assign(n, 0.0);
  stage_x_.assign(n, 0.0);
  k_.assign(static_cast<size_t>(s) * n, 0.0);
}

void ExplicitRkIntegrator::Reset(double t0, const double* x0) {
  t_ = t0;
  for (size_t i = 0; i < x_.size(); ++i) x_[i] = x0[i];
  ++stats_.restarts;
  crossings_.Begin(t0, x_.data());
}

void ExplicitRkIntegrator::Step(double t, double h) {
  const size_t n = x_.size();
  for (const Stage& stage : stages_) {
    for (size_t m = 0; m < n; ++m) {
      double sum = 0.0;
      for (const Term& term : stage.terms) sum += term.coefficient * k_[term.stage * n + m];
      stage_x_[m] = x_[m] + h * sum;
    }
    system_->CalcRhs(t + stage.c * h, stage_x_.data(), &k_[stage.index * n]);
  }
  for (size_t m = 0; m < n; ++m) {
    double sum = 0.0;
    for (const Term& term : weights_) sum += term.coefficient * k_[term.stage * n + m];
    x_[m] += h * sum;
  }
}

Advance ExplicitRkIntegrator::AdvanceTo(double t_stop, double* x) {
  return AdvanceFixedSteps(name_, h_, max_num_steps_, t_stop, {t_, x_, stats_, crossings_},
                           static_cast<long>(stages_.size()), x, [this](double t, double h) { Step(t, h); });
}

}  // namespace blockflow
