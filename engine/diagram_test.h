// Diagram unit tests: a `*.test.yaml` file names a diagram, may override
// it, and lists expectations on its logged signals; `blockflow test` runs
// them. Values take units ("2 deg") like diagram parameters.
//
//   file_format: 1
//   name: SMC-LESO tracks its steps
//   diagram: ../fig3_smc_leso.yaml        # relative to this file
//   set: ["ctrl.k=4"]                     # like --set (optional)
//   params: [overlay.yaml]                # like --params (optional)
//   t_end: 10                             # (optional)
//   expect:
//     - final: plant.angles[0]            # the last sample
//       value: "57 deg"
//       tol: "2 deg"
//     - band: plant.angles[0]             # |y - around| <= within for t >= after
//       around: ref.y[0]                  # a signal or a value
//       within: "3 deg"
//       after: 4
//     - overshoot: plant.angles[0]        # of a step from the first sample to target
//       target: "57 deg"
//       max_percent: 20
//     - settling_time: plant.angles[0]    # into band_percent (default 2) of the step
//       target: "57 deg"                  # for good, measured from step_time
//       max: 5                            # (default: the first sample)
//     - rise_time: plant.angles[0]        # from 10 % to 90 % of the step (from_percent, to_percent)
//       target: "57 deg"
//       max: 2
//     - bound: ctrl.u[0]                  # max |y| over [from, to] (default: the run)
//       max_abs: 1
//     - metric: plant.angles[0]           # itae, ame, std or rms of (y - minus) over [from, to]
//       of: rms
//       minus: "57 deg"                   # a value or a signal (optional)
//       from: 5
//       max: "0.5 deg"                    # and/or min
//     - golden: ../../tests/golden/x.csv  # every column of the file, row by row
//       tol: 1e-6                         # |run - golden| <= tol + rtol |golden|
//       rtol: 0
//       columns: {plant.angles[0]: 1e-5}  # per-column tol
//
// Times of crossings (rise and settling) are interpolated linearly between
// samples and measured from the first sample. ITAE is the trapezoidal
// integral of t |y - minus| over the window.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostics.h"
#include "engine/registry.h"

namespace blockflow {

struct ExpectationResult {
  std::string kind;    // "final", "band", ...
  std::string signal;  // or the golden file
  bool passed = false;
  std::string measured;  // "1.0024", "12.3 %", "never settles"
  std::string bound;     // "0.99484 +- 0.0349", "<= 10 %"
  SourceLoc loc;
};

struct DiagramTestResult {
  std::string file;
  std::string name;
  std::vector<ExpectationResult> expectations;
  std::string failure;  // why the simulation stopped; then nothing passes
  double seconds = 0.0;
  bool passed() const;
};

struct DiagramTestOptions {
  bool update_golden = false;  // rewrite golden files from this run
};

// Loads and runs one test file. Throws InputError for a malformed test
// file or diagram (exit code 2); a failing simulation is a failed result.
DiagramTestResult RunDiagramTest(const std::string& path, const BlockRegistry& registry,
                                 const DiagramTestOptions& options = {});

// The test files named by `paths`: files as given, directories searched
// recursively for *.test.yaml, in sorted order. Throws InputError for a
// path that does not exist.
std::vector<std::string> FindDiagramTests(const std::vector<std::string>& paths);

// Prints one result: a line per expectation with PASS or FAIL, the measured
// value and the bound.
void PrintDiagramTestResult(const DiagramTestResult& result, std::ostream& os);

// JUnit XML for CI dashboards: one testsuite per file, one testcase per
// expectation.
void WriteJUnit(const std::vector<DiagramTestResult>& results, const std::string& path);

}  // namespace blockflow
