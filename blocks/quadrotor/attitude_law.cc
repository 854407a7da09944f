#include "blockflow/blocks/quadrotor/attitude_law.h"

#include <stdexcept>

namespace blockflow {

AttitudeLaw::AttitudeLaw(std::string name, std::string type_name, int width,
                         SampleTime sample_time)
    : Block(std::move(name), std::move(type_name)), width_(width) {
  if (width < 1) throw std::invalid_argument("a control law needs width >= 1");
  if (!sample_time.is_discrete())
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a control law is discrete: give it a sample period > 0, not '" +
                      sample_time.ToString() + "'");
  DeclareInputPort("z", 3 * width);
  DeclareInputPort("r", width);
  DeclareInputPort("rdot", width, /* optional = */ true);
  DeclareInputPort("rddot", width, /* optional = */ true);
  DeclareSampleTime(sample_time);
}

int AttitudeLaw::DeclareNominalGain(std::vector<double> b) {
  const int index = DeclareGain(NominalGainParam(), std::move(b));
  const std::vector<double>& value = parameter(index).value;
  for (int i = 0; i < width_; ++i)
    if (value[i] == 0.0)
      FailParameter(NominalGainParam(), ErrorKind::kOutOfRange,
                    "the nominal input gain must not be 0 (channel " + std::to_string(i) + ")");
  return index;
}

std::vector<PortSpec> AttitudeLawInputs() {
  return {
      {.name = "z",
       .width = "3*width",
       .doc = "observer estimate [z1, z2, z3] per channel (channel-major)"},
      {.name = "r", .width = "width", .doc = "reference angle"},
      {.name = "rdot", .width = "width", .optional = true, .doc = "reference rate"},
      {.name = "rddot", .width = "width", .optional = true, .doc = "reference acceleration"},
  };
}

std::vector<PortSpec> SlidingLawOutputs() {
  return {{.name = "u", .width = "width", .doc = "torque"},
          {.name = "s", .width = "width", .doc = "the sliding variable, for logging"}};
}

ParamSpec AttitudeLawSampleTimeParam() {
  return SampleTimeParam("0.02", "the law's period in s, or [period, offset]");
}

const ParamSpec& NominalGainParam() {
  static const ParamSpec b{.name = "b",
                           .type = ParamType::kChannels,
                           .unit = "1/kg*m^2",
                           .required = true,
                           .doc = "nominal input gain 1/I (not 0)"};
  return b;
}

SampleTime AttitudeLawSampleTime(const BlockArgs& args) {
  const SampleTime st = args.sample_time();
  if (!st.is_discrete())
    args.Fail("sample_time", ErrorKind::kSampleTime,
              "a control law is discrete: give it a period in s, not '" + st.ToString() + "'");
  return st;
}

}  // namespace blockflow
