#include "blockflow/engine/registry.h"

#include <gtest/gtest.h>

#include "blockflow/blocks/sources/constant.h"
#include "blockflow/blocks/register.h"

namespace blockflow {
namespace {

TEST(RegistryTest, ATypeCannotBeRegisteredTwice) {
  BlockRegistry r = BuiltinBlockRegistry();
  EXPECT_THROW(r.Register(Constant::Describe(), &Constant::Make), std::invalid_argument);
}

TEST(RegistryTest, ADefaultThatIsNotYamlIsRefusedAtRegistration) {
  BlockRegistry r;
  BlockDescriptor d = Constant::Describe();
  d.type = "broken";
  d.params[0].default_value = "[1, 2";
  EXPECT_THROW(r.Register(d, &Constant::Make), std::invalid_argument);
}

TEST(RegistryTest, AUnitThatDoesNotParseIsRefusedAtRegistration) {
  BlockRegistry r;
  BlockDescriptor d = Constant::Describe();
  d.type = "broken";
  d.params[0].unit = "furlong/fortnight";
  EXPECT_THROW(r.Register(d, &Constant::Make), std::invalid_argument);
}

TEST(RegistryTest, VectorTypesGetAWidthParameter) {
  BlockRegistry r = BuiltinBlockRegistry();
  ASSERT_TRUE(r.Find("gain"));
  EXPECT_TRUE(r.Find("gain")->descriptor.FindParam("width"));
  EXPECT_FALSE(r.Find("constant")->descriptor.FindParam("width"));
  EXPECT_EQ(r.Find("nope"), nullptr);
}

}  // namespace
}  // namespace blockflow
