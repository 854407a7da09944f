// The one table `make bench` prints: a row per benchmark with its time, the
// hand-written loop's time and the ratio of the two when it was measured
// side by side, and, in words, the few counters that benchmark reports
// (bench_util.h lists them). No column is printed for what a benchmark
// does not measure: each row says only what applies to it.
//
//   benchmark                  time        hand-written  ratio  what else
//   BM_Fig3Cvode               3.62 ms     3.41 ms       1.06   2760x real time, 12 blocks, 1016 steps, ...
//   BM_LoadYaml10kBlocks       91.3 ms                          10000 blocks
//
// It needs no Google Benchmark: main.cc turns each run into a BenchRow.
#pragma once

#include <map>
#include <string>

namespace blockflow::bench {

struct BenchRow {
  std::string name;                       // "BM_Chain/1000"
  double time = 0.0;                      // wall time per iteration, in `unit`
  std::string unit;                       // "ns", "us", "ms" or "s"
  std::map<std::string, double> counters; // by the names of bench_util.h; NaN: not measured
  std::string label;                      // the benchmark's own words, if any
  std::string error;                      // why it did not run, if it did not
};

// The table's head, the name column `name_width` wide, and its underline.
std::string BenchTableHeader(size_t name_width);

// One row of the table, ending in a line end.
std::string BenchTableRow(const BenchRow& row, size_t name_width);

}  // namespace blockflow::bench
