#include "blockflow/blocks/quadrotor/attitude_law.h"

#include <stdexcept>

namespace blockflow {

AttitudeLaw::AttitudeLaw(std::string name, std::string type_name, int width,
                         SampleTime sample_time)
    : Block(std::move(name), std::move(type_name)), width_(width) {
  if (width < 1) throw std::invalid_argument("a control law needs width >= 1");
  if (!sample_time.is_discrete())
    throw std::invalid_argument("a control law is discrete: give it a sample period > 0, not '" +
                                sample_time.ToString() + "'");
  DeclareInputPort("z", 3 * width);
  DeclareInputPort("r", width);
  DeclareInputPort("rdot", width, /* optional = */ true);
  DeclareInputPort("rddot", width, /* optional = */ true);
  DeclareSampleTime(sample_time);
}

std::vector<double> AttitudeLaw::PerChannel(std::vector<double> v, const char* name,
                                            Constraint constraint) const {
  if (v.size() == 1) v.assign(width_, v[0]);
  if (static_cast<int>(v.size()) != width_)
    throw std::invalid_argument(std::string(name) + " must have 1 or " +
                                std::to_string(width_) + " values");
  for (double x : v)
    if (!constraint.Admits(x))
      throw std::invalid_argument(std::string(name) + " must be " + constraint.ToString());
  return v;
}

std::vector<double> AttitudeLaw::NominalGain(std::vector<double> b) const {
  b = PerChannel(std::move(b), "b");
  for (double x : b)
    if (x == 0.0) throw std::invalid_argument("the nominal input gain b must not be 0");
  return b;
}

std::vector<PortSpec> AttitudeLawInputs() {
  return {
      {"z", "3*width", false, "observer estimate [z1, z2, z3] per channel (channel-major)"},
      {"r", "width", false, "reference angle"},
      {"rdot", "width", true, "reference rate"},
      {"rddot", "width", true, "reference acceleration"},
  };
}

std::vector<PortSpec> SlidingLawOutputs() {
  return {{"u", "width", false, "torque"},
          {"s", "width", false, "the sliding variable, for logging"}};
}

ParamSpec AttitudeLawSampleTimeParam() {
  return SampleTimeParam("0.02", "the law's period in s, or [period, offset]");
}

ParamSpec NominalGainParam() {
  return {"b", ParamType::kChannels, "1/kg*m^2", "", true, {}, {},
          "nominal input gain 1/I (not 0)"};
}

SampleTime AttitudeLawSampleTime(const BlockArgs& args) {
  const SampleTime st = args.sample_time();
  if (!st.is_discrete())
    args.Fail("sample_time", ErrorKind::kSampleTime,
              "a control law is discrete: give it a period in s, not '" + st.ToString() + "'");
  return st;
}

std::vector<double> AttitudeLawNominalGain(const BlockArgs& args) {
  std::vector<double> b = args.Channels("b");
  for (int i = 0; i < args.width(); ++i)
    if (b[i] == 0.0)
      args.Fail("b", ErrorKind::kOutOfRange,
                "the nominal input gain must not be 0 (channel " + std::to_string(i) + ")");
  return b;
}

}  // namespace blockflow
