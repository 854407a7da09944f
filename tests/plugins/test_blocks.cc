// A plugin of two block types, for the tests of plugins:
//   test_offset    y = u + c   (c one number; width 1; inherits its sample time)
//   test_throwing  its factory throws std::runtime_error, as a buggy plugin's might
#include <stdexcept>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"
#include "blockflow/engine/plugin.h"

namespace {

using namespace blockflow;

class TestOffset final : public Block {
 public:
  TestOffset(std::string name, double c) : Block(std::move(name), "test_offset") {
    c_ = DeclareParameter("c", {c});
    DeclareInputPort("u", 1);
    DeclareOutputPort("y", 1, {0});
  }
  void CalcOutput(const BlockContext& c, int, double* y) const override {
    y[0] = c.input(0)[0] + c.scalar_parameter(c_);
  }

 private:
  int c_;
};

BlockDescriptor Describe(const char* type, const char* summary) {
  BlockDescriptor d;
  d.type = type;
  d.summary = summary;
  d.params = {{.name = "c", .type = ParamType::kReal, .default_value = "1", .doc = "the offset"}};
  d.inputs = {{.name = "u", .width = "1", .doc = "input"}};
  d.outputs = {{.name = "y", .width = "1", .doc = "u + c"}};
  return d;
}

}  // namespace

BLOCKFLOW_PLUGIN(registry) {
  registry.Register(Describe("test_offset", "y = u + c (a test plugin)"),
                    [](const BlockArgs& args) -> std::unique_ptr<Block> {
                      return std::make_unique<TestOffset>(args.id(), args.Real("c"));
                    });
  registry.Register(Describe("test_throwing", "its factory throws (a test plugin)"),
                    [](const BlockArgs& args) -> std::unique_ptr<Block> {
                      throw std::runtime_error("the test plugin refuses to make '" + args.id() + "'");
                    });
}
