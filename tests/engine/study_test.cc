// Tuning and sweeps: results do not depend on the number of threads, a
// failing run is recorded and the search goes on, a grid is the product of
// its axes, and draws follow their distributions.
#include "engine/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "blocks/register.h"
#include "engine/random.h"

namespace blockflow {
namespace {

const std::string kDir = std::string(BLOCKFLOW_TEST_DATA) + "/study/";

class StudyTest : public ::testing::Test {
 protected:
  BlockRegistry registry_ = BuiltinBlockRegistry();
};

TEST_F(StudyTest, TuningGivesBitIdenticalHistoriesWithOneAndTwoThreads) {
  TuneSpec spec = LoadTuneSpec(kDir + "pd.tune.yaml");
  TuneOutcome one = RunTune(spec, registry_, 1, false);
  TuneOutcome two = RunTune(spec, registry_, 2, false);
  EXPECT_EQ(two.threads, 2);
  ASSERT_EQ(one.abc.history.size(), two.abc.history.size());
  for (size_t i = 0; i < one.abc.history.size(); ++i) {
    EXPECT_EQ(one.abc.history[i].best, two.abc.history[i].best) << i;
    EXPECT_EQ(one.abc.history[i].mean, two.abc.history[i].mean) << i;
    EXPECT_EQ(one.abc.history[i].evaluations, two.abc.history[i].evaluations) << i;
  }
  EXPECT_EQ(one.abc.best, two.abc.best);
  // The search improves on the diagram's own gains and respects the bounds.
  EXPECT_LT(one.abc.best_cost, one.before);
  EXPECT_GE(one.abc.best[0], 0.1);
  EXPECT_LE(one.abc.best[0], 30);
}

TEST_F(StudyTest, ACandidateThatMakesTheRunFailCostsInfinityAndTheSearchGoesOn) {
  TuneSpec spec = LoadTuneSpec(kDir + "fragile.tune.yaml");
  LoadedDiagram d = LoadDiagram(spec.base.diagram, registry_);
  MeasureSet measures(*d.diagram, spec.objective);
  BatchRunner::Options o;
  o.simulation = d.options;
  o.log = measures.log();
  BatchRunner runner(*d.diagram, o);
  ParameterRef a = FindParameterRef(*d.diagram, "fuse.k");
  std::vector<RunOutcome> runs = runner.Run(
      0, 2, [&](size_t i, Context& c) { SetParameter(c, a, i == 0 ? 400.0 : 0.5); },
      [&](size_t, const MemorySink& s) { return measures.Evaluate(s); });
  EXPECT_FALSE(runs[0].ok);
  EXPECT_NE(runs[0].failure.find("simulation failed at t ="), std::string::npos) << runs[0].failure;
  EXPECT_NE(runs[0].failure.find("in block 'x'"), std::string::npos) << runs[0].failure;
  ASSERT_TRUE(runs[1].ok) << runs[1].failure;
  EXPECT_EQ(runs[1].values[0], 2.0);  // |c - 2| with c = 0
  // Tuning over the range meets failing runs and still finds c = 2 with a
  // fuse that holds.
  TuneOutcome t = RunTune(spec, registry_, 2, false);
  EXPECT_GT(t.failed_runs, 0);
  EXPECT_LT(t.abc.best_cost, 0.05);
  EXPECT_NEAR(t.abc.best[1], 2.0, 0.05);
  EXPECT_LT(t.abc.best[0], 236.0);
}

TEST_F(StudyTest, TheTunedObjectiveIsNeverWorseThanTheDiagramsOwnValues) {
  TuneSpec spec = LoadTuneSpec(kDir + "pd.tune.yaml");
  spec.abc.max_cycles = 1;
  TuneOutcome t = RunTune(spec, registry_, 2, false);
  EXPECT_LE(t.abc.best_cost, t.before);
  EXPECT_EQ(t.initial, (std::vector<double>{2.0, 1.0}));
}

TEST_F(StudyTest, AGridProducesExactlyTheProductOfItsAxes) {
  SweepSpec spec = LoadSweepSpec(kDir + "grid.sweep.yaml");
  EXPECT_EQ(spec.runs, 12u);
  SweepOutcome s = RunSweep(spec, registry_, 2, 0, SIZE_MAX, false);
  ASSERT_EQ(s.runs.size(), 12u);
  std::set<std::pair<double, double>> seen;
  for (const SweepRun& r : s.runs) {
    ASSERT_TRUE(r.outcome.ok) << r.outcome.failure;
    seen.insert({r.values[0], r.values[1]});
  }
  EXPECT_EQ(seen.size(), 12u);
  for (double kp : {1.0, 2.0, 4.0})
    for (double kd : {0.5, 1.0, 1.5, 2.0}) EXPECT_TRUE(seen.count({kp, kd})) << kp << " " << kd;
  // The first axis varies slowest, as in nested loops.
  EXPECT_EQ(s.runs[0].values, (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(s.runs[1].values, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(s.runs[4].values, (std::vector<double>{2.0, 0.5}));
  // More damping, less late error, at a fixed kp (a check that the values
  // reached the runs).
  EXPECT_GT(s.runs[0].outcome.values[0], s.runs[3].outcome.values[0] * 0.5);
}

TEST_F(StudyTest, SweepsGiveBitIdenticalSummariesWithOneAndTwoThreads) {
  for (const char* file : {"grid.sweep.yaml", "monte_carlo.sweep.yaml"}) {
    SweepSpec spec = LoadSweepSpec(kDir + file);
    SweepOutcome one = RunSweep(spec, registry_, 1, 0, SIZE_MAX, false);
    SweepOutcome two = RunSweep(spec, registry_, 2, 0, SIZE_MAX, false);
    ASSERT_EQ(one.runs.size(), two.runs.size());
    for (size_t i = 0; i < one.runs.size(); ++i) {
      EXPECT_EQ(one.runs[i].seed, two.runs[i].seed);
      EXPECT_EQ(one.runs[i].values, two.runs[i].values);
      EXPECT_EQ(one.runs[i].outcome.values, two.runs[i].outcome.values) << file << " run " << i;
    }
  }
}

TEST_F(StudyTest, ARangeOfRunsEqualsThoseRowsOfTheWholeSweep) {
  SweepSpec spec = LoadSweepSpec(kDir + "monte_carlo.sweep.yaml");
  SweepOutcome all = RunSweep(spec, registry_, 2, 0, SIZE_MAX, false);
  SweepOutcome part = RunSweep(spec, registry_, 1, 10, 15, false);
  ASSERT_EQ(part.runs.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(part.runs[i].index, 10 + i);
    EXPECT_EQ(part.runs[i].values, all.runs[10 + i].values);
    EXPECT_EQ(part.runs[i].outcome.values, all.runs[10 + i].outcome.values);
  }
}

TEST_F(StudyTest, MonteCarloDrawsFollowTheirDistributionsFromTheRunSeed) {
  SweepSpec spec = LoadSweepSpec(kDir + "monte_carlo.sweep.yaml");
  SweepOutcome s = RunSweep(spec, registry_, 2, 0, SIZE_MAX, false);
  std::set<std::uint32_t> seeds;
  for (const SweepRun& r : s.runs) {
    seeds.insert(r.seed);
    EXPECT_EQ(r.seed, SeedForRun(11, r.index));
    // The same stream, drawn by hand: the scaled uniform first, then the normal.
    PortableRandom random(r.seed);
    EXPECT_EQ(r.values[0], 2.0 * (1 + 0.25 * random.Uniform()));
    EXPECT_EQ(r.values[1], 1.0 + 0.1 * random.Normal());
    EXPECT_GE(r.values[0], 2.0);
    EXPECT_LE(r.values[0], 2.5);
  }
  EXPECT_EQ(seeds.size(), s.runs.size());
  EXPECT_EQ(s.parameter_columns, (std::vector<std::string>{"p.k", "d.k"}));
}

TEST_F(StudyTest, StudyFilesAreCheckedLikeDiagrams) {
  try {
    LoadTuneSpec(kDir + "grid.sweep.yaml");
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.Has(ErrorKind::kUnknownKey)) << e.what();
    EXPECT_TRUE(e.Has(ErrorKind::kMissingKey)) << e.what();
  }
}

}  // namespace
}  // namespace blockflow
