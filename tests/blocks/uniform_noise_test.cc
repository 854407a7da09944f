#include "blockflow/blocks/sources/uniform_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "blockflow/engine/random.h"
#include "blockflow/blocks/testing.h"

namespace blockflow {
namespace {

std::string Diagram(const std::string& noise, double t_end) {
  const std::string path = ::testing::TempDir() + "/uniform_noise.yaml";
  std::ofstream(path) << "file_format: 1\nt_end: " << t_end << "\nblocks:\n  noise: " << noise
                      << "\nlog: [noise.y]\n";
  return path;
}

TEST(UniformNoiseTest, EachHitDrawsChannelsInOrderFromThePortableStream) {
  DiagramRun run = BuiltinDiagramRun(Diagram("{type: uniform_noise, width: 2, seed: 1, amplitude: [0.3, 3]}", 1.0));
  run.Run();
  std::vector<double> a = run.Signal("noise.y[0]"), b = run.Signal("noise.y[1]");
  ASSERT_EQ(a.size(), 51u);
  PortableRandom r(1);
  // The first uniform of seed 1 is the test vector.
  EXPECT_EQ(a[0], 0.3 * (2 * 0.417022004702574 - 1));
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], 0.3 * (2 * r.Uniform() - 1));
    EXPECT_EQ(b[k], 3.0 * (2 * r.Uniform() - 1));
  }
}

TEST(UniformNoiseTest, DrawsLieInTheBandWithTheUniformMoments) {
  // 20001 draws of U[-dM, dM]: mean 0 and variance dM^2 / 3, within 4
  // standard errors (sqrt(dM^2 / 3 / N) and dM^2 sqrt(4 / 45 / N)).
  const double dm = 3.0;
  DiagramRun run = BuiltinDiagramRun(Diagram("{type: uniform_noise, seed: 8, amplitude: 3}", 400.0));
  run.Run();
  std::vector<double> y = run.Signal("noise.y");
  double sum = 0, sq = 0;
  for (double v : y) {
    EXPECT_LE(std::fabs(v), dm);
    sum += v;
    sq += v * v;
  }
  const double n = static_cast<double>(y.size()), mean = sum / n, var = sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4 * std::sqrt(dm * dm / 3 / n));
  EXPECT_NEAR(var, dm * dm / 3, 4 * dm * dm * std::sqrt(4.0 / 45.0 / n));
}

}  // namespace
}  // namespace blockflow
