// The table of `make bench` (bench/bench_table.h): one row per benchmark,
// only what it measured, the ratio beside the two times.
#include "blockflow/bench/bench_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace blockflow::bench {
namespace {

TEST(BenchTable, ARowShowsTheTimesSideBySideAndOnlyTheCountersItMeasured) {
  BenchRow row;
  row.name = "BM_Fig3Cvode";
  row.time = 3.6213;
  row.unit = "ms";
  row.counters = {{"ratio", 1.0612}, {"hand_ms", 3.4125}, {"rt_factor", 2761.4}, {"steps", 1016},
                  {"rhs", 1387}, {"jac", 31}, {"blocks", 12}, {"rss_MB", NAN}};
  EXPECT_EQ(BenchTableRow(row, 14),
            "BM_Fig3Cvode    3.62 ms     3.41 ms       1.06   2761x real time, 12 blocks, 1016 steps, 1387 rhs, "
            "31 jac\n");
}

TEST(BenchTable, ARowWithoutAHandWrittenLoopLeavesItsColumnsEmpty) {
  BenchRow row;
  row.name = "BM_Fig3Evaluations/1";
  row.time = 58.2;
  row.unit = "ms";
  row.counters = {{"threads", 1}, {"runs_per_s", 274.9}};
  const std::string text = BenchTableRow(row, 20);
  EXPECT_EQ(text, "BM_Fig3Evaluations/1  58.2 ms                          1 thread, 275 runs/s\n");
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST(BenchTable, AnUnknownCounterIsNamedAndTheLabelFollows) {
  BenchRow row;
  row.name = "BM_X";
  row.time = 1.5;
  row.unit = "s";
  row.counters = {{"widgets", 12345}};
  row.label = "ode4; 100 rows";
  EXPECT_EQ(BenchTableRow(row, 4), "BM_X  1.5 s                            widgets 12345, ode4; 100 rows\n");
}

TEST(BenchTable, AFailedRunSaysWhy) {
  BenchRow row;
  row.name = "BM_Chain/10";
  row.error = "the hand-written chain does not agree with the engine";
  EXPECT_EQ(BenchTableRow(row, 11), "BM_Chain/10  error: the hand-written chain does not agree with the engine\n");
}

TEST(BenchTable, TheHeaderNamesTheColumns) {
  EXPECT_EQ(BenchTableHeader(9),
            "benchmark  time        hand-written  ratio  what else\n"
            "-----------------------------------------------------\n");
}

}  // namespace
}  // namespace blockflow::bench
