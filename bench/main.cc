// blockflow_bench: Google Benchmark's runner with one table of our own
// (bench_table.h) in place of its console output, whose tabular form has a
// column for every counter of every benchmark. --benchmark_format=console,
// json or csv gives Google Benchmark's own output instead, and
// --benchmark_out=FILE --benchmark_out_format=json writes the machine's
// record beside the table.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <iostream>

#include "blockflow/bench/bench_table.h"

namespace blockflow::bench {
namespace {

class TableReporter final : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& context) override {
    PrintBasicContext(&GetErrorStream(), context);
    name_width_ = std::max<size_t>(context.name_field_width, 9);
    GetOutputStream() << BenchTableHeader(name_width_);
    return true;
  }

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      BenchRow row;
      row.name = run.benchmark_name();
      row.time = run.GetAdjustedRealTime();
      row.unit = benchmark::GetTimeUnitString(run.time_unit);
      for (const auto& [name, counter] : run.counters) row.counters[name] = counter.value;
      row.label = run.report_label;
      if (run.error_occurred) row.error = run.error_message.empty() ? "failed" : run.error_message;
      GetOutputStream() << BenchTableRow(row, name_width_) << std::flush;
    }
  }

 private:
  size_t name_width_ = 9;
};

}  // namespace
}  // namespace blockflow::bench

int main(int argc, char** argv) {
  bool own_format = false;
  for (int i = 1; i < argc; ++i) own_format = own_format || std::strncmp(argv[i], "--benchmark_format", 18) == 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  blockflow::bench::TableReporter table;
  if (own_format) benchmark::RunSpecifiedBenchmarks();
  else benchmark::RunSpecifiedBenchmarks(&table);
  benchmark::Shutdown();
  return 0;
}
