#include "blockflow/blocks/sources/clock.h"

#include "blockflow/blocks/kernels/clock.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

Clock::Clock(std::string name) : Block(std::move(name), "clock") {
  DeclareOutputPort("y", 1, /* feedthrough = */ {});
  DeclareSampleTime(SampleTime::Continuous());
  DeclareTimeVarying();
}

BlockDescriptor Clock::Describe() {
  BlockDescriptor d;
  d.type = "clock";
  d.summary = "The simulation time, continuous";
  d.equations = "y = t";
  d.width_rule = WidthRule::kNone;
  d.outputs = {{.name = "y", .width = "1", .doc = "the time, in s"}};
  return d;
}

std::unique_ptr<Block> Clock::Make(const BlockArgs& args) { return std::make_unique<Clock>(args.id()); }

void Clock::CalcOutput(const BlockContext& c, int, double* y) const { kernels::ClockOutput(c.time(), y); }

bool Clock::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/clock.h");
  code.Statement("blockflow::kernels::ClockOutput(" + BlockCode::time() + ", " + code.output(0) + ")");
  return true;
}

}  // namespace blockflow
