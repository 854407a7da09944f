// What the three control laws share (blocks/attitude_law.h): the same four
// inputs, so that a diagram swaps one law for another by changing only the
// block's type and parameters; a discrete sample time; a nonzero b.
#include "blockflow/blocks/quadrotor/attitude_law.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "blockflow/blocks/quadrotor/ladrc.h"
#include "blockflow/blocks/quadrotor/smc.h"
#include "blockflow/blocks/quadrotor/smc_neso.h"
#include "block_test_util.h"

namespace blockflow {
namespace {

using testing::FindDiagnostic;
using testing::Load;
using testing::LoadError;

// Each law with its own parameters, as a diagram writes it (no width: the
// per-channel b of width 3 fixes it).
const std::vector<std::pair<std::string, std::string>> kLaws = {
    {"smc", "k: 3, eta: 0.5"},
    {"smc_neso", "c: 3, kk: 3"},
    {"ladrc", "omega_c: 6"},
};

// The connections of the paper's Figure 3 around the law; only `ctrl`'s
// map changes from one law to the next.
std::string Diagram(const std::string& ctrl) {
  return R"(
file_format: 1
t_end: 0.1
blocks:
  ref:  {type: step, width: 3, time: 0, final: ["57 deg", "-86 deg", "115 deg"]}
  z:    {type: constant, value: [0, 0, 0, 0, 0, 0, 0, 0, 0]}
  ctrl: )" + ctrl + R"(
connections:
  - ref.y     -> ctrl.r
  - ref.ydot  -> ctrl.rdot
  - ref.yddot -> ctrl.rddot
  - z.y       -> ctrl.z
log: [ctrl.u]
)";
}

std::string Law(const std::string& type, const std::string& params, const std::string& more = "") {
  return "{type: " + type + ", " + params + ", b: [10.6, 10.6, 11.6]" + more + "}";
}

TEST(AttitudeLawTest, EveryLawTakesTheSameConnections) {
  for (const auto& [type, params] : kLaws) {
    SCOPED_TRACE(type);
    LoadedDiagram d = Load(Diagram(Law(type, params)));
    const Block& b = d.diagram->block(d.diagram->FindBlock("ctrl"));
    EXPECT_EQ(b.type_name(), type);
    ASSERT_EQ(b.num_inputs(), 4);
    const char* names[4] = {"z", "r", "rdot", "rddot"};
    const int widths[4] = {9, 3, 3, 3};
    for (int p = 0; p < 4; ++p) {
      EXPECT_EQ(b.input(p).name, names[p]);
      EXPECT_EQ(b.input(p).width, widths[p]);
      EXPECT_EQ(b.input(p).optional, p >= 2);
    }
    EXPECT_EQ(b.output(b.FindOutput("u")).width, 3);
  }
}

TEST(AttitudeLawTest, EveryLawRunsAtFiftyHertzByDefault) {
  for (const auto& [type, params] : kLaws) {
    SCOPED_TRACE(type);
    LoadedDiagram d = Load(Diagram(Law(type, params)));
    EXPECT_EQ(d.diagram->block(d.diagram->FindBlock("ctrl")).sample_time(),
              SampleTime::Discrete(0.02));
    LoadedDiagram offset = Load(Diagram(Law(type, params, ", sample_time: [0.01, 0.005]")));
    EXPECT_EQ(offset.diagram->block(offset.diagram->FindBlock("ctrl")).sample_time(),
              SampleTime::Discrete(0.01, 0.005));
  }
}

TEST(AttitudeLawTest, EveryLawRefusesASampleTimeThatIsNotAPeriod) {
  for (const auto& [type, params] : kLaws) {
    for (const char* st : {"continuous", "inherited", "constant"}) {
      SCOPED_TRACE(type + " " + st);
      InputError e = LoadError(Diagram(Law(type, params, std::string(", sample_time: ") + st)));
      const Diagnostic* d = FindDiagnostic(e, ErrorKind::kSampleTime);
      if (d) {
        EXPECT_NE(d->message.find("sample_time"), std::string::npos) << d->message;
      }
    }
  }
  EXPECT_THROW(Smc("c", 1, {3.0}, {0.5}, {10.0}, Smc::Switching::kSign, {0.1},
                   SampleTime::Continuous()),
               std::invalid_argument);
  EXPECT_THROW(SmcNeso("c", 1, {3.0}, {3.0}, {10.0}, SampleTime::Inherited()),
               std::invalid_argument);
  EXPECT_THROW(Ladrc("c", 1, {6.0}, {10.0}, SampleTime::Constant()), std::invalid_argument);
}

TEST(AttitudeLawTest, EveryLawNeedsANonzeroNominalGain) {
  for (const auto& [type, params] : kLaws) {
    SCOPED_TRACE(type);
    const std::string without_b = "{type: " + type + ", width: 3, " + params + "}";
    FindDiagnostic(LoadError(Diagram(without_b)), ErrorKind::kMissingParameter);
    const std::string zero_b = "{type: " + type + ", " + params + ", b: [10.6, 0, 11.6]}";
    const InputError e = LoadError(Diagram(zero_b));
    const Diagnostic* d = FindDiagnostic(e, ErrorKind::kOutOfRange);
    if (d) {
      EXPECT_NE(d->message.find("channel 1"), std::string::npos) << d->message;
    }
  }
  EXPECT_THROW(Smc("c", 2, {3.0}, {0.5}, {10.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(SmcNeso("c", 2, {3.0}, {3.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(Ladrc("c", 2, {6.0}, {0.0}), std::invalid_argument);
}

TEST(AttitudeLawTest, LawGainsAreParametersOfTheContext) {
  // A tuner overrides gains per run: each is a context parameter of one
  // value per channel.
  const std::vector<std::pair<std::string, std::vector<std::string>>> gains = {
      {"smc", {"k", "eta", "b", "phi"}},
      {"smc_neso", {"c", "kk", "b"}},
      {"ladrc", {"omega_c", "b"}},
  };
  for (size_t n = 0; n < kLaws.size(); ++n) {
    SCOPED_TRACE(kLaws[n].first);
    LoadedDiagram d = Load(Diagram(Law(kLaws[n].first, kLaws[n].second)));
    const Block& b = d.diagram->block(d.diagram->FindBlock("ctrl"));
    for (const std::string& name : gains[n].second) {
      const int p = b.FindParameter(name);
      ASSERT_GE(p, 0) << name;
      EXPECT_EQ(b.parameter(p).value.size(), 3u) << name;
    }
  }
}

}  // namespace
}  // namespace blockflow
