// What the random sources share: a discrete block that draws one number per
// channel at each hit from the portable random stream (docs/semantics.md#random-streams), channel
// 0 first, the first draw at t = 0. The current draws are its discrete
// state, the generator is its abstract state (advanced by the discrete
// update), and the seed is a context parameter, so that each run of a
// batch may have its own.
#pragma once

#include <string>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"
#include "blockflow/engine/random.h"

namespace blockflow {

class RandomSource : public Block {
 public:
  void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                          AbstractState* abstract) const final;
  void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                       AbstractState* abstract) const final;
  std::unique_ptr<AbstractState> AllocateAbstractState() const final;

  // The `seed` parameter (a whole number in [0, 2^32), checked by the
  // constructor), and the check of `sample_time` in Make: a period.
  static const ParamSpec& SeedParam();
  static double CheckedPeriod(const BlockArgs& args);

 protected:
  RandomSource(std::string name, std::string type, int width, double seed, double period);
  // One draw of one channel.
  virtual double Draw(PortableRandom& random) const = 0;

  int width() const { return width_; }
  double period() const { return period_; }

 private:
  int width_;
  double period_;
  int seed_;
};

}  // namespace blockflow
