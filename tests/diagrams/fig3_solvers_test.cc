// The three Figure 3 diagrams with ode45 at rtol 1e-6 against a tight
// CVODE run (ode15s, rtol 1e-10, atol 1e-12): the logged angles agree to
// 1e-5 rad at every 50 Hz hit. atol is 1e-8, as in the shipped diagrams:
// the angles are of order 1 rad, so rtol sets their error, and atol only
// matters near the states' zeros (docs/solvers.md, "Restarts and the ZOH
// loop"). The shipped solver (cvode bdf, rtol 1e-6) is measured against the
// same run. Both errors are recorded as test properties
// (<diagram>.ode45.angles, <diagram>.cvode.angles, and .all over every
// logged column); docs/solvers.md gives them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

const std::string kDiagrams = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/";
constexpr double kAngleTolerance = 1e-5;  // rad

struct Logged {
  MemorySink sink{1000};
};

// Runs the shipped diagram with `solver` in place of its own.
void RunWith(const std::string& diagram, const SolverConfig* solver, Logged* out) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagram(kDiagrams + diagram + ".yaml", registry);
  if (solver) d.options.solver = *solver;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &out->sink);
  sim.Run();
}

SolverConfig Config(SolverConfig::Type type, double rtol, double atol) {
  SolverConfig c;
  c.type = type;
  c.rtol = rtol;
  c.atol = atol;
  return c;
}

struct Errors {
  double angles = 0.0, all = 0.0;
};

// Max |run - reference| over the hits, for plant.angles (the first three
// columns, as every Figure 3 diagram logs them) and for every column.
Errors Compare(const MemorySink& run, const MemorySink& reference) {
  EXPECT_EQ(run.columns(), reference.columns());
  EXPECT_EQ(run.num_rows(), reference.num_rows());
  EXPECT_EQ(run.columns().at(0), "plant.angles[0]");
  Errors e;
  const size_t rows = std::min(run.num_rows(), reference.num_rows());
  for (size_t r = 0; r < rows; ++r) {
    EXPECT_EQ(run.times()[r], reference.times()[r]) << "row " << r;
    for (size_t c = 0; c < run.columns().size(); ++c) {
      const double d = std::fabs(run.value(r, c) - reference.value(r, c));
      e.all = std::max(e.all, d);
      if (c < 3) e.angles = std::max(e.angles, d);
    }
  }
  return e;
}

void Record(const std::string& name, const Errors& e) {
  ::testing::Test::RecordProperty(name + ".angles", std::to_string(e.angles));
  ::testing::Test::RecordProperty(name + ".all", std::to_string(e.all));
  std::printf("  %-22s max error: angles %.3g rad, every logged column %.3g\n", name.c_str(),
              e.angles, e.all);
}

class Fig3SolversTest : public ::testing::TestWithParam<std::string> {};

TEST_P(Fig3SolversTest, Ode45AgreesWithTightCvodeToMicroradiansAtEveryHit) {
  const SolverConfig tight = Config(SolverConfig::Type::kOde15s, 1e-10, 1e-12);
  const SolverConfig ode45 = Config(SolverConfig::Type::kOde45, 1e-6, 1e-8);
  Logged reference, fast, shipped;
  RunWith(GetParam(), &tight, &reference);
  RunWith(GetParam(), &ode45, &fast);
  RunWith(GetParam(), nullptr, &shipped);
  ASSERT_EQ(reference.sink.num_rows(), 501u);
  const Errors fast_error = Compare(fast.sink, reference.sink);
  const Errors shipped_error = Compare(shipped.sink, reference.sink);
  Record(GetParam() + ".ode45", fast_error);
  Record(GetParam() + ".cvode", shipped_error);
  EXPECT_LE(fast_error.angles, kAngleTolerance);
  // ode45 is at least as accurate as the shipped CVODE default.
  EXPECT_LE(fast_error.angles, shipped_error.angles);
}

INSTANTIATE_TEST_SUITE_P(Diagrams, Fig3SolversTest,
                         ::testing::Values("fig3_smc_leso", "fig3_smc_neso", "fig3_ladrc"));

}  // namespace
}  // namespace blockflow
