#include "blockflow/engine/diagram_builder.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "blockflow/blocks/math/gain.h"
#include "blockflow/blocks/sources/constant.h"
#include "blockflow/engine/diagram.h"

namespace blockflow {
namespace {

// A constant `source` and a gain `gain`, not yet connected.
void AddSourceAndGain(DiagramBuilder& builder, const std::string& source, const std::string& gain) {
  builder.AddBlock(std::make_unique<Constant>(source, std::vector<double>{1.0}));
  builder.AddBlock(std::make_unique<Gain>(gain, std::vector<double>{2.0}, 1));
}

// "block.port" is read by ParseSignalRef (docs/format.md, Connections):
// split at its last '.', so that a subsystem's block needs no quoting.
TEST(DiagramBuilderTest, ConnectSplitsAnEndAtItsLastDot) {
  DiagramBuilder builder;
  AddSourceAndGain(builder, "roll/one", "roll/k");
  builder.Connect("roll/one.y", "roll/k.u");
  const std::unique_ptr<Diagram> d = builder.Build();
  const PortRef driver = d->Driver(d->FindBlock("roll/k"), 0);
  EXPECT_EQ(driver.block, d->FindBlock("roll/one"));
  EXPECT_EQ(driver.port, 0);
}

// A wire joins whole ports: "block.port[i]" is no end of one, and a text
// ParseSignalRef refuses is refused here too, when it is connected.
TEST(DiagramBuilderTest, ConnectRefusesAnIndexAndWhatIsNoSignal) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"one.y[0]", "k.u"}, {"one.y", "k.u[0]"}, {"one y.y", "k.u"}, {"one.y", "k."}, {"y", "k.u"}}) {
    DiagramBuilder builder;
    AddSourceAndGain(builder, "one", "k");
    try {
      builder.Connect(from, to);
      ADD_FAILURE() << from << " -> " << to << " was accepted";
    } catch (const InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u);
      EXPECT_EQ(e.diagnostics()[0].kind, ErrorKind::kBadConnection);
      EXPECT_EQ(e.diagnostics()[0].message,
                "a connection is 'block.port -> block.port', got '" + from + " -> " + to + "'");
    }
  }
}

// An unknown port is reported at Build(), with the closest name and the
// block's ports (JoinNames, DidYouMean).
TEST(DiagramBuilderTest, AnUnknownPortSuggestsAndListsThePorts) {
  DiagramBuilder builder;
  AddSourceAndGain(builder, "one", "k");
  builder.Connect("one.y", "k.uu");
  try {
    builder.Build();
    FAIL() << "built";
  } catch (const InputError& e) {
    ASSERT_TRUE(e.Has(ErrorKind::kUnknownPort));
    bool found = false;
    for (const Diagnostic& item : e.diagnostics())
      found = found || item.message == "block 'k' (gain) has no input 'uu' (did you mean 'u'?); its inputs are: u";
    EXPECT_TRUE(found) << e.what();
  }
}

}  // namespace
}  // namespace blockflow
