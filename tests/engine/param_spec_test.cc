// A parameter declared by its spec (engine/param_spec.h): the constructor
// broadcasts and checks it, the context keeps its rule, and a registered
// factory's refusal points at the parameter in the file.
#include "blockflow/engine/param_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/block.h"
#include "blockflow/engine/block_harness.h"
#include "blockflow/engine/descriptor.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/registry.h"

namespace blockflow {
namespace {

const ParamSpec kGains{.name = "k",
                       .type = ParamType::kChannels,
                       .default_value = "1",
                       .constraint = Constraint::Positive(),
                       .doc = "one gain per channel"};
const ParamSpec kCount{.name = "count",
                       .type = ParamType::kInt,
                       .default_value = "2",
                       .constraint = Constraint::Range(0, 10),
                       .doc = "a whole number"};
const ParamSpec kOffset{.name = "offset", .type = ParamType::kReal, .doc = "not declared by spec"};

// y = k u per channel; `count` is a context parameter too. `offset` is
// declared by name only, as a plugin written before specs does.
class Scaled final : public Block {
 public:
  Scaled(std::string name, std::vector<double> k, int width, double count = 2)
      : Block(std::move(name), "scaled"), width_(width) {
    k_ = DeclareParameter(kGains, std::move(k), width);
    DeclareParameter(kCount, count);
    DeclareParameter(kOffset.name, {0.0});
    if (width > 1 && parameter(k_).value[0] == 7.0)
      FailParameter(kGains, ErrorKind::kBadValue, "k[0] must not be 7");
    const int u = DeclareInputPort("u", width);
    DeclareOutputPort("y", width, {u});
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    for (int i = 0; i < width_; ++i) y[i] = c.parameter(k_)[i] * c.input(0)[i];
  }

 private:
  int width_;
  int k_;
};

// The ParameterError `make` throws; fails the test when it throws none.
template <typename Make>
ParameterError ErrorOf(Make make) {
  try {
    make();
  } catch (const ParameterError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParameterError";
  return ParameterError("", "", "", ErrorKind::kBadValue, "");
}

TEST(ParamSpecTest, DeclareParameterBroadcastsOneValueToTheSize) {
  Scaled b("s", {2.0}, 3);
  EXPECT_EQ(b.parameter(b.FindParameter("k")).value, (std::vector<double>{2.0, 2.0, 2.0}));
  Scaled c("s", {1.0, 2.0, 3.0}, 3);
  EXPECT_EQ(c.parameter(c.FindParameter("k")).value, (std::vector<double>{1.0, 2.0, 3.0}));
}

TEST(ParamSpecTest, DeclareParameterRefusesAnotherCountNamingTheParameterAndTheSize) {
  const ParameterError e = ErrorOf([] { Scaled("s", {1.0, 2.0}, 3); });
  EXPECT_EQ(std::string(e.what()),
            "block 's' (scaled), parameter 'k': has 2 values, expected 1 or width = 3");
  EXPECT_EQ(e.parameter(), "k");
  EXPECT_EQ(e.kind(), ErrorKind::kWidthMismatch);
  EXPECT_EQ(e.problem(), "has 2 values, expected 1 or width = 3");
}

TEST(ParamSpecTest, DeclareParameterRefusesWhatTheConstraintRefusesNamingTheValue) {
  ParameterError e = ErrorOf([] { Scaled("s", {1.0, -0.5, 2.0}, 3); });
  EXPECT_EQ(std::string(e.what()),
            "block 's' (scaled), parameter 'k': must be > 0, got -0.5 (index 1)");
  EXPECT_EQ(e.kind(), ErrorKind::kOutOfRange);
  e = ErrorOf([] { Scaled("s", {std::nan("")}, 1); });
  EXPECT_EQ(e.problem(), "must be a finite number, got NaN");
  e = ErrorOf([] { Scaled("s", {1.0}, 1, 2.5); });
  EXPECT_EQ(std::string(e.what()),
            "block 's' (scaled), parameter 'count': must be a whole number, got 2.5");
  e = ErrorOf([] { Scaled("s", {1.0}, 1, 11); });
  EXPECT_EQ(e.problem(), "must be in [0, 10], got 11");
  // A ParameterError is the invalid_argument the C++ API has always thrown.
  EXPECT_THROW(Scaled("s", {0.0}, 1), std::invalid_argument);
}

TEST(ParamSpecTest, TheDeclaredParameterKeepsItsSpecsRule) {
  Scaled b("s", {1.0}, 2);
  const ValueRule& k = b.parameter(b.FindParameter("k")).rule;
  EXPECT_EQ(k.constraint.kind, Constraint::Kind::kPositive);
  EXPECT_FALSE(k.integer);
  const ValueRule& count = b.parameter(b.FindParameter("count")).rule;
  EXPECT_EQ(count.constraint.kind, Constraint::Kind::kRange);
  EXPECT_TRUE(count.integer);
  // Declared by name only: no rule but finiteness, until a descriptor's is
  // adopted (the loader does that for a plugin's blocks).
  Scaled plugin_style("s", {1.0}, 2);
  const int offset = plugin_style.FindParameter("offset");
  EXPECT_EQ(plugin_style.parameter(offset).rule.constraint.kind, Constraint::Kind::kNone);
  BlockDescriptor d{.type = "scaled",
                    .params = {{.name = "offset", .constraint = Constraint::NonNegative()}}};
  plugin_style.AdoptParameterRules(d);
  EXPECT_EQ(plugin_style.parameter(offset).rule.constraint.kind, Constraint::Kind::kNonNegative);
}

TEST(ParamSpecTest, SetParameterOnABlockBuiltInCppEnforcesTheDeclaredRule) {
  BlockHarness h(std::make_unique<Scaled>("s", std::vector<double>{1.0}, 2));
  Context& context = h.context();
  const int block = context.diagram().FindBlock("s");
  const int k = h.block().FindParameter("k");
  const int count = h.block().FindParameter("count");
  try {
    context.SetParameter(block, k, std::vector<double>{3.0, -1.0});
    ADD_FAILURE() << "k = -1 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "parameter s.k must be > 0, got -1");
  }
  EXPECT_THROW(context.SetParameterElement(block, k, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(context.SetParameter(block, count, std::vector<double>{2.5}),
               std::invalid_argument);
  EXPECT_EQ(context.parameter(block, k)[0], 1.0);  // nothing changed
  context.SetParameter(block, k, std::vector<double>{3.0, 4.0});
  h.SetInput("u", {1.0, 1.0});
  EXPECT_EQ(h.Output("y"), (std::vector<double>{3.0, 4.0}));
}

// A factory whose block refuses a parameter: the loader reports the
// refusal at the parameter, with its kind, as it reports its own checks.
TEST(ParamSpecTest, ARegisteredFactorysParameterErrorPointsAtTheParameter) {
  BlockRegistry registry = BuiltinBlockRegistry();
  registry.Register(
      BlockDescriptor{.type = "scaled",
                      .width_rule = WidthRule::kFromInput,
                      .params = {kGains, kCount, kOffset},
                      .inputs = {{.name = "u", .width = "width"}},
                      .outputs = {{.name = "y", .width = "width"}}},
      [](const BlockArgs& args) -> std::unique_ptr<Block> {
        return std::make_unique<Scaled>(args.id(), args.Vector("k"), args.width());
      });
  const std::string head =
      "file_format: 1\nblocks:\n  src: {type: constant, value: [1, 1]}\n  s: {type: scaled,\n";
  const std::string tail = "}\nconnections:\n  - src.y -> s.u\n";
  try {
    LoadDiagramFromString(head + "     width: 2,\n     k: [7, 1]" + tail, "t.yaml", registry);
    ADD_FAILURE() << "k[0] = 7 was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.kind, ErrorKind::kBadValue);
    EXPECT_EQ(d.loc.line, 6) << e.what();
    EXPECT_EQ(d.message, "block 's' (scaled), parameter 'k': k[0] must not be 7");
  }
  try {
    LoadDiagramFromString(head + "     width: 2,\n     k: [1, 2, 3]" + tail, "t.yaml", registry);
    ADD_FAILURE() << "three gains for two channels were accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics()[0].kind, ErrorKind::kWidthMismatch) << e.what();
    EXPECT_EQ(e.diagnostics()[0].loc.line, 6) << e.what();
  }
}

}  // namespace
}  // namespace blockflow
