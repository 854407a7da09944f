// What the discrete attitude control laws (smc, smc_neso, ladrc;
// docs/paper_blocks.md#attitude-laws) share: the same four inputs, so that a diagram swaps one law for
// another by changing only the block's type and its parameters, keeping
// every connection.
//
//   z     (3*width)  the observer's estimate, channel-major:
//                    z[3i] = z1 angle, z[3i+1] = z2 rate,
//                    z[3i+2] = z3 lumped disturbance of channel i
//   r     (width)    the reference angle
//   rdot  (width)    its rate, optional: unconnected reads 0
//   rddot (width)    its acceleration, optional: unconnected reads 0
//
// A law is discrete with period `sample_time` (default 0.02 s, the paper's
// 50 Hz): it computes u at its hits and holds it in between. Its error is
// angle minus reference. Every gain is per channel and lives in the
// context, so a tuner overrides it per run.
#pragma once

#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

namespace blockflow {

class AttitudeLaw : public Block {
 public:
  // Input port indices, the same in every law.
  static constexpr int kZ = 0, kR = 1, kRdot = 2, kRddot = 3;

  int width() const { return width_; }

 protected:
  // Declares the four inputs and the sample time. Throws ParameterError
  // unless `sample_time` is discrete.
  AttitudeLaw(std::string name, std::string type_name, int width, SampleTime sample_time);

  // A gain of the law, one per channel (one value is every channel's):
  // DeclareParameter(spec, value, width()), which checks spec's rule.
  int DeclareGain(const ParamSpec& spec, std::vector<double> value) {
    return DeclareParameter(spec, std::move(value), width_);
  }
  // The nominal input gains b (1/I) of NominalGainParam(): a gain, none 0.
  int DeclareNominalGain(std::vector<double> b);

 private:
  int width_;
};

// The descriptor's input specs of every law.
std::vector<PortSpec> AttitudeLawInputs();
// The output specs of a sliding-mode law: the torque u and the sliding
// variable s, both of width `width`.
std::vector<PortSpec> SlidingLawOutputs();
// `sample_time` (default 0.02) and `b` (required, != 0), for descriptors.
ParamSpec AttitudeLawSampleTimeParam();
const ParamSpec& NominalGainParam();

// For factories: the law's sample time, which must be a period (fails
// through args.Fail).
SampleTime AttitudeLawSampleTime(const BlockArgs& args);

}  // namespace blockflow
