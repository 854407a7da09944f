#include "blockflow/blocks/discrete/unit_delay.h"

#include <algorithm>
#include <stdexcept>

namespace blockflow {

UnitDelay::UnitDelay(std::string name, std::vector<double> initial, int width,
                     SampleTime sample_time)
    : Block(std::move(name), "unit_delay"), width_(width) {
  if (initial.size() == 1) initial.assign(width, initial[0]);
  if (static_cast<int>(initial.size()) != width)
    throw std::invalid_argument("initial must have 1 or " + std::to_string(width) + " values");
  if (sample_time.is_continuous() || sample_time.is_constant())
    throw std::invalid_argument("a unit_delay is discrete: give it a period or 'inherited'");
  initial_ = DeclareParameter("initial", std::move(initial));
  DeclareInputPort("u", width);
  DeclareOutputPort("y", width, /* feedthrough = */ {});
  DeclareDiscreteState(width, initial_);
  DeclareSampleTime(sample_time);
}

BlockDescriptor UnitDelay::Describe() {
  BlockDescriptor d;
  d.type = "unit_delay";
  d.summary = "Delay by one sample";
  d.equations = "y[k] = x[k],  x[k+1] = u[k],  x[0] = initial";
  d.width_rule = WidthRule::kFromInput;
  ParamSpec st = SampleTimeParam("", "the period in s, [period, offset], or inherited");
  st.required = true;
  d.params = {
      {"initial", ParamType::kChannels, "any", "0", false, {}, {},
       "output before the first sample"},
      st,
  };
  d.inputs = {{"u", "width", false, ""}};
  d.outputs = {{"y", "width", false, "the input one sample ago (no feedthrough)"}};
  return d;
}

std::unique_ptr<Block> UnitDelay::Make(const BlockArgs& args) {
  SampleTime st = args.sample_time();
  if (st.is_continuous() || st.is_constant())
    args.Fail("sample_time", ErrorKind::kSampleTime,
              "a unit_delay is discrete: give it a period in s or 'inherited', not '" +
                  st.ToString() + "'");
  return std::make_unique<UnitDelay>(args.id(), args.Channels("initial"), args.width(), st);
}

void UnitDelay::CalcOutput(const BlockContext& c, int, double* y) const {
  std::copy(c.discrete_state(), c.discrete_state() + width_, y);
}

void UnitDelay::CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                                   AbstractState*) const {
  std::copy(c.input(0), c.input(0) + width_, xd_next);
}

}  // namespace blockflow
