#include "blockflow/blocks/sources/band_limited_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/random.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

MemorySink RunNoise(const std::string& noise, double t_end, std::uint32_t seed_override = 0) {
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nt_end: " + std::to_string(t_end) + "\nblocks:\n  noise: " + noise +
          "\nlog: [noise.y]\n",
      "noise.yaml", registry);
  auto context = d.diagram->CreateContext();
  if (seed_override) {
    int b = d.diagram->FindBlock("noise");
    context->SetParameter(b, d.diagram->block(b).FindParameter("seed"),
                          std::vector<double>{double(seed_override)});
  }
  MemorySink sink;
  Simulator sim(*d.diagram, d.options, std::move(context));
  sim.SetLog(d.log_signals, &sink);
  sim.Run();
  return sink;
}

TEST(BandLimitedNoiseTest, FirstValueIsTheFirstDrawOfTheSeed) {
  // Seeded 1, the first three normals are the test vectors.
  MemorySink s = RunNoise("{type: band_limited_noise, width: 3, seed: 1, power: 1}", 0.02);
  const double scale = std::sqrt(1.0 / 0.02);
  EXPECT_EQ(s.times()[0], 0.0);
  EXPECT_EQ(s.value(0, 0), scale * -0.1925803402108228);
  EXPECT_EQ(s.value(0, 1), scale * -0.0048841638912387455);
  EXPECT_EQ(s.value(0, 2), scale * 0.4712070437631509);
}

TEST(BandLimitedNoiseTest, EachHitDrawsChannelsInOrderFromThePortableStream) {
  MemorySink s = RunNoise("{type: band_limited_noise, width: 2, seed: 42, power: [1, 4], "
                          "sample_time: 0.05}",
                          1.0);
  PortableRandom r(42);
  ASSERT_EQ(s.num_rows(), 21u);
  for (size_t row = 0; row < s.num_rows(); ++row) {
    EXPECT_EQ(s.value(row, 0), std::sqrt(1.0 / 0.05) * r.Normal());
    EXPECT_EQ(s.value(row, 1), std::sqrt(4.0 / 0.05) * r.Normal());
  }
}

TEST(BandLimitedNoiseTest, OutputIsHeldBetweenHits) {
  // Logged at 10 ms, a 50 ms noise holds each draw for five rows.
  MemorySink s = RunNoise("{type: band_limited_noise, seed: 3, sample_time: 0.05}", 0.5);
  ASSERT_EQ(s.num_rows(), 11u);  // only hits: nothing else makes major steps
  BlockRegistry registry = BuiltinBlockRegistry();
  LoadedDiagram d = LoadDiagramFromString(
      "file_format: 1\nt_end: 0.5\nblocks:\n  noise: {type: band_limited_noise, seed: 3, "
      "sample_time: 0.05}\n  fast: {type: zoh, sample_time: 0.01}\n"
      "connections: [noise.y -> fast.u]\nlog: [fast.y]\n",
      "noise.yaml", registry);
  MemorySink fast;
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &fast);
  sim.Run();
  ASSERT_EQ(fast.num_rows(), 51u);
  for (size_t row = 0; row < fast.num_rows(); ++row)
    EXPECT_EQ(fast.value(row, 0), s.value(row / 5, 0)) << row;
}

TEST(BandLimitedNoiseTest, SeedIsAContextParameterAndRunsAreReproducible) {
  const std::string block = "{type: band_limited_noise, width: 2, seed: 5}";
  MemorySink a = RunNoise(block, 1.0), b = RunNoise(block, 1.0);
  MemorySink c = RunNoise(block, 1.0, 6);
  PortableRandom r6(6);
  EXPECT_EQ(c.value(0, 0), std::sqrt(1.0 / 0.02) * r6.Normal());
  for (size_t row = 0; row < a.num_rows(); ++row) {
    EXPECT_EQ(a.value(row, 0), b.value(row, 0));
    EXPECT_EQ(a.value(row, 1), b.value(row, 1));
  }
  EXPECT_NE(a.value(0, 0), c.value(0, 0));
}

TEST(BandLimitedNoiseTest, SampleVarianceIsPowerOverTn) {
  // 4 channels x 5001 draws of N(0, power/Tn): the sample variance is within
  // 4 standard errors, sqrt(2/N), of power/Tn = 2/0.02 = 100.
  MemorySink s = RunNoise("{type: band_limited_noise, width: 4, seed: 11, power: 2}", 100.0);
  double sum = 0, sq = 0;
  size_t n = 0;
  for (size_t row = 0; row < s.num_rows(); ++row)
    for (int ch = 0; ch < 4; ++ch, ++n) {
      sum += s.value(row, ch);
      sq += s.value(row, ch) * s.value(row, ch);
    }
  const double var = sq / n - (sum / n) * (sum / n);
  EXPECT_NEAR(var / 100.0, 1.0, 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum / n, 0.0, 4.0 * std::sqrt(100.0 / n));
}

TEST(BandLimitedNoiseTest, ASeedThatIsNotAnIntegerIsRefused) {
  BlockRegistry registry = BuiltinBlockRegistry();
  EXPECT_THROW(LoadDiagramFromString("file_format: 1\nblocks:\n  n: {type: band_limited_noise, "
                                     "seed: 1.5}\n",
                                     "noise.yaml", registry),
               InputError);
}

}  // namespace
}  // namespace blockflow
