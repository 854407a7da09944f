// The portable stream against the test vectors of the issue, bit for bit.
#include "blockflow/engine/random.h"

#include <gtest/gtest.h>

namespace blockflow {
namespace {

TEST(RandomTest, Mt19937Seeded5489Gives4123659995AsIts10000thOutput) {
  PortableRandom r(5489u);
  std::uint32_t v = 0;
  for (int i = 0; i < 10000; ++i) v = r.NextRaw();
  EXPECT_EQ(v, 4123659995u);
}

TEST(RandomTest, FirstUniformOfSeedOneMatchesNumpy) {
  PortableRandom r(1u);
  EXPECT_EQ(r.Uniform(), 0.417022004702574);
}

TEST(RandomTest, FirstNormalsOfSeedOneAreBoxMuller) {
  PortableRandom r(1u);
  EXPECT_EQ(r.Normal(), -0.1925803402108228);
  EXPECT_EQ(r.Normal(), -0.0048841638912387455);
  EXPECT_EQ(r.Normal(), 0.4712070437631509);
}

TEST(RandomTest, ReseedingRestartsTheStream) {
  PortableRandom a(7u), b(99u);
  const double first = a.Uniform();
  a.Uniform();
  b.Seed(7u);
  EXPECT_EQ(b.Uniform(), first);
}

}  // namespace
}  // namespace blockflow
