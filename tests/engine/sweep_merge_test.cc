// `blockflow sweep merge` (MergeSweepShards): the summaries of shards run
// with --runs A:B, joined, are the summary of one invocation of all the
// runs, byte for byte, whatever the shards and their order; a shard that
// does not belong (another seed, a changed value, a garbled row), a run in
// two shards or in none is refused, citing the shard's line.
#include "blockflow/engine/study/sweep.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/files.h"

namespace blockflow {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(BLOCKFLOW_TEST_DATA) + "/study/";

// A grid over the fuse of fragile.yaml: the runs of k = 300 and 400 fail
// (it overflows for k > 236), saying where.
const std::string kFailingGrid =
    "file_format: 1\ndiagram: fragile.yaml\n"
    "grid:\n  fuse.k: [100, 300, 200, 400, 50]\n  want.value: [1, 2]\n"
    "metrics:\n  - {name: miss, rms: miss.y}\n  - {name: worst, max: x.y}\n";

class SweepMergeTest : public ::testing::Test {
 protected:
  SweepMergeTest() : dir_("blockflow_merge"), registry_(BuiltinBlockRegistry()) {}

  // The CSV summary of runs [begin, end) of `spec`, run with `threads`.
  std::string Shard(const SweepSpec& spec, size_t begin, size_t end, int threads = 2) {
    const std::string path = dir_.File("shard_" + std::to_string(begin) + "_" + std::to_string(end) + ".csv");
    WriteSweepSummary(RunSweep(spec, registry_, threads, begin, end, false), path);
    return path;
  }
  std::string Merged(const SweepSpec& spec, const std::vector<std::string>& shards, size_t begin = 0,
                     size_t end = SIZE_MAX) {
    const std::string path = dir_.File("merged.csv");
    WriteSweepSummary(MergeSweepShards(spec, registry_, shards, begin, end), path);
    return Read(path);
  }
  static std::string Read(const std::string& path) { return ReadRegularFile(path, 1 << 24).text; }
  // The message of the InputError the merge throws.
  std::string Refusal(const SweepSpec& spec, const std::vector<std::string>& shards) {
    try {
      MergeSweepShards(spec, registry_, shards);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "merged without error";
    return "";
  }
  // Writes `text` as a shard file.
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_.File(name);
    WriteFileAtomically(path, text);
    return path;
  }

  TemporaryDirectory dir_;
  BlockRegistry registry_;
};

TEST_F(SweepMergeTest, MergedShardsAreTheOneInvocationSummaryByteForByte) {
  const SweepSpec mc = LoadSweepSpec(kDir + "monte_carlo.sweep.yaml");
  const SweepSpec grid = LoadSweepSpecFromString(kFailingGrid, kDir + "failing.sweep.yaml");
  for (const SweepSpec* spec : {&mc, &grid}) {
    SCOPED_TRACE(spec->base.file);
    const std::string whole = dir_.File("whole.csv");
    const SweepOutcome one = RunSweep(*spec, registry_, 1, 0, SIZE_MAX, false);
    WriteSweepSummary(one, whole);
    const size_t n = spec->runs, a = n / 3, b = n - 2;
    // Given out of order, with one thread or two.
    const std::vector<std::string> shards = {Shard(*spec, b, n, 1), Shard(*spec, 0, a), Shard(*spec, a, b)};
    EXPECT_EQ(Merged(*spec, shards), Read(whole));
    // A range of the runs is what --runs gives for it.
    const std::string part = dir_.File("part.csv");
    WriteSweepSummary(RunSweep(*spec, registry_, 2, a, n, false), part);
    EXPECT_EQ(Merged(*spec, {shards[0], shards[2]}, a, n), Read(part));
  }
  // The grid's failures survive the merge, with their reasons.
  const SweepOutcome merged =
      MergeSweepShards(grid, registry_, {Shard(grid, 0, 4), Shard(grid, 4, grid.runs)});
  ASSERT_EQ(merged.runs.size(), 10u);
  EXPECT_EQ(merged.failed(), 4u);
  EXPECT_FALSE(merged.runs[2].outcome.ok);
  EXPECT_NE(merged.runs[2].outcome.failure.find("in block 'x': the derivative of state 0 is not finite"),
            std::string::npos)
      << merged.runs[2].outcome.failure;
}

TEST_F(SweepMergeTest, ARunInNoShardOrInTwoIsRefused) {
  const SweepSpec spec = LoadSweepSpec(kDir + "monte_carlo.sweep.yaml");
  const std::string first = Shard(spec, 0, 7), last = Shard(spec, 20, 24);
  const std::string gap = Refusal(spec, {first, last});
  EXPECT_NE(gap.find("no shard holds runs 7 to 19 (13 of 24)"), std::string::npos) << gap;
  const std::string twice = Refusal(spec, {first, Shard(spec, 5, 24)});
  EXPECT_NE(twice.find("shard_5_24.csv:2:1"), std::string::npos) << twice;
  EXPECT_NE(twice.find("run 5 is also at " + first + ":7:1"), std::string::npos) << twice;
  // An interrupted shard keeps its finished runs; the rest are missing.
  std::string text = Read(Shard(spec, 7, 20));
  text = text.substr(0, text.find("\n10,") + 1) + "# stopped: interrupted by SIGINT after 3 of 13 runs\n";
  const std::string stopped = Refusal(spec, {first, Write("stopped.csv", text), last});
  EXPECT_NE(stopped.find("no shard holds runs 10 to 19"), std::string::npos) << stopped;
  EXPECT_NE(stopped.find("stopped.csv ends '# stopped: interrupted by SIGINT after 3 of 13 runs'"), std::string::npos)
      << stopped;
}

TEST_F(SweepMergeTest, AShardOfAnotherSweepOrATamperedRowIsRefusedAtItsLine) {
  const SweepSpec spec = LoadSweepSpec(kDir + "monte_carlo.sweep.yaml");
  const std::string good = Read(Shard(spec, 0, 24));
  // Of the same spec with another seed: run 0's seed and draws differ.
  SweepSpec other = spec;
  other.seed = 12;
  const std::string seed = Refusal(spec, {Shard(other, 0, 24)});
  EXPECT_NE(seed.find(":2:1"), std::string::npos) << seed;
  EXPECT_NE(seed.find("run 0's seed is"), std::string::npos) << seed;
  // Row k of the file is line k + 2.
  auto line_start = [&](int k) {
    size_t pos = 0;
    for (int i = 0; i <= k; ++i) pos = good.find('\n', pos) + 1;
    return pos;
  };
  auto with_row3 = [&](const std::string& row) {
    const size_t a = line_start(3), b = good.find('\n', a);
    return good.substr(0, a) + row + good.substr(b);
  };
  const size_t a = line_start(3);
  const std::string row3 = good.substr(a, good.find('\n', a) - a);
  const size_t comma = row3.find(',', row3.find(',') + 1);  // after the seed
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {with_row3(row3.substr(0, comma + 1) + "0.5" + row3.substr(row3.find(',', comma + 1))),
       "run 3's p.k is 0.5; this sweep gives it"},
      {with_row3("3,1,2"), "a row of 6 fields (run, seed, the columns, status) was expected"},
      {with_row3("x" + row3), "the run 'x3' is not a run index"},
      {with_row3("+3" + row3.substr(1)), "the run '+3' is not a run index"},
      {with_row3("99" + row3.substr(1)), "run 99 is not one of the runs merged, 0 to 23"},
      {with_row3(row3.substr(0, row3.rfind(',')) + ",\"fine\""), "run 3's status is \"fine\""},
      {with_row3(row3.substr(0, row3.rfind(',')) + ",ok"), "run 3's status must be one quoted text"},
      {with_row3(row3.substr(0, row3.rfind(',') - 3) + "abc,\"ok\""), "run 3's itae is"},
      {"run,seed,itae,status\n" + good.substr(good.find('\n') + 1), "this is not a summary of"},
      {"", "the shard is empty"},
  };
  for (const Case& c : cases) {
    const std::string message = Refusal(spec, {Write("bad.csv", c.text)});
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    if (!c.text.empty() && c.expected.find("not a summary") == std::string::npos) {
      EXPECT_NE(message.find("bad.csv:5:1"), std::string::npos) << message;
    }
  }
  // Not a regular file, and one that does not exist.
  EXPECT_NE(Refusal(spec, {dir_.path()}).find("directory"), std::string::npos);
  EXPECT_NE(Refusal(spec, {dir_.File("none.csv")}).find("none.csv"), std::string::npos);
}

}  // namespace
}  // namespace blockflow
