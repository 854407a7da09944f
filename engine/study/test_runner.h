// Diagram unit tests: a `*.test.yaml` file names a diagram, may override
// it, and lists expectations on its logged signals; `blockflow test` runs
// them. Values take units ("2 deg") like diagram parameters, and are
// printed in the unit they are written in: a measured value in the unit of
// the bound it is compared with ("measured 56.8 deg, expected 57 deg ± 2
// deg"), times in s unless their bound is written otherwise ("300 ms").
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
//     - metric: plant.angles[0]           # a measure of (y - reference) over [from, to]
//       of: rms                           # max, min, final, overshoot, rise, settling, itae,
//       reference: "57 deg"               # iae, ise, ame, std, rms, chatter (MeasureError,
//       from: 5                           # engine/study/metrics.h: a sweep's measures too),
//       max: "0.5 deg"                    # with their options; and/or min. reference (or
//                                         # minus) a value or a signal (optional)
//     - golden: ../../tests/golden/x.csv  # every column of the file, row by row
//       tol: 1e-6                         # |run - golden| <= tol + rtol |golden|
//       rtol: 0
//       columns: {plant.angles[0]: 1e-5}  # per-column tol
//
// Times of crossings (rise and settling) are interpolated linearly between
// samples and measured from the first sample. The step figures and the
// metrics are computed by MeasureError (docs/format.md#measures).
//
// No expectation passes vacuously. What cannot be checked is bad input
// (exit code 2, citing the field), never a pass nor a failure (exit 1):
// before the run, a negative tol, within, max_abs, rtol, max_percent or
// rise/settling max; band_percent outside (0, 100); from_percent or
// to_percent outside [0, 100], or from_percent >= to_percent; metric min >
// max; initial equal to target; a window (from, to, after, step_time)
// that ends before it starts or lies outside [0, t_end] of the run (a
// metric's window must also have a positive width); golden columns: tols
// that are not numbers >= 0; a signal that ParseSignalRef refuses
// ("x.y[-1]"). After the run, a window that holds no logged sample, and a
// step whose first sample is already its target.
//
// --update-golden writes a golden file only under the test file's
// directory (symbolic links resolved), or under DiagramTestOptions::
// golden_dir; elsewhere, or over one of the test's inputs, it is refused as
// bad input. Golden files are written whole (WriteFileAtomically), as
// CsvSink writes a log.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/registry.h"

namespace blockflow {

struct ExpectationResult {
  std::string kind;    // "final", "band", ...
  std::string signal;  // or the golden file
  bool passed = false;
  // It could not be measured (a window without a logged sample, a step
  // that starts at its target): bad input, neither passed nor failed.
  bool bad_input = false;
  std::string measured;  // "1.0024", "12.3 %", "never settles"; or why it is bad input
  std::string bound;     // "57 deg ± 2 deg", "<= 10 %"
  SourceLoc loc;         // the expectation; for bad input, the field at fault
};

struct DiagramTestResult {
  std::string file;
  std::string name;
  std::vector<ExpectationResult> expectations;
  std::string failure;      // why the simulation stopped; then nothing passes
  std::string input_error;  // the report of a malformed test file or diagram
  int interrupted = 0;      // the signal that stopped the run (failure says when)
  double seconds = 0.0;
  bool passed() const;
  // A malformed file, or an expectation that could not be measured.
  bool bad_input() const;
};

struct DiagramTestOptions {
  bool update_golden = false;  // rewrite golden files from this run
  // With update_golden: golden files may also be written under this
  // directory (by default only under the test file's own).
  std::string golden_dir;
  // What every diagram of a test is loaded with besides the test file's own
  // overrides: the consent to load plugins, and how they are announced.
  LoadOptions load;
};

// Loads and runs one test file. Throws InputError for a malformed test
// file or diagram (exit code 2); a failing simulation is a failed result,
// and a run stopped by an interrupt request (engine/interrupt.h) is a
// result with `interrupted` set and no expectation checked.
DiagramTestResult RunDiagramTest(const std::string& path, const BlockRegistry& registry,
                                 const DiagramTestOptions& options = {});

// The diagram a test file runs, loaded as the test loads it (its
// overrides and overlays, `options.load`'s consent and compiled mode).
// Throws InputError as RunDiagramTest does.
LoadedDiagram LoadTestDiagram(const std::string& path, const BlockRegistry& registry,
                              const DiagramTestOptions& options = {});

// The files a test reads: the test file, its diagram, its --params
// overlays and its golden files, as far as the test file can be parsed (a
// malformed one gives itself alone). No output may be written over them.
std::vector<std::string> DiagramTestInputs(const std::string& path);

// The test files named by `paths`: files as given, directories searched
// recursively for *.test.yaml, in sorted order. Throws InputError for a
// path that does not exist.
std::vector<std::string> FindDiagramTests(const std::vector<std::string>& paths);

// Prints one result: a line per expectation with PASS, FAIL or BAD, the
// measured value and the bound.
void PrintDiagramTestResult(const DiagramTestResult& result, std::ostream& os);

// What `blockflow test` ran.
struct DiagramTestReport {
  std::vector<DiagramTestResult> results;  // in order; an interrupted file last
  size_t files = 0;                        // the test files there were to run
  int interrupted = 0;                     // the signal that stopped the tests, or 0
  // 128 + the signal when interrupted; else 2 when a file is bad input;
  // else 1 when an expectation fails or a simulation stops; else 0.
  int ExitCode() const;
  // "interrupted by SIGINT at t = 0.25 s of a.test.yaml; 1 of 3 test files ran".
  std::string InterruptMessage() const;
};

// Runs `files` in order: prints each result and a summary line to `os`,
// the report of a malformed file to `err`. Stops once an interrupt is
// requested: after the file whose run it stopped, or before the next file.
DiagramTestReport RunDiagramTests(const std::vector<std::string>& files,
                                  const BlockRegistry& registry,
                                  const DiagramTestOptions& options, std::ostream& os,
                                  std::ostream& err);

// Text made safe for XML 1.0, in content and in attribute values: & < > "
// ' become entities, tab, newline and carriage return character
// references, and what XML 1.0 forbids (other control characters, U+FFFE,
// U+FFFF, surrogates) or what is not UTF-8 becomes U+FFFD.
std::string EscapeXml(std::string_view text);

// JUnit XML for CI dashboards: one testsuite per file, one testcase per
// expectation; a failed expectation has a <failure>, one that is bad input
// (or a malformed file) an <error>, one an interrupt left unchecked
// <skipped>.
std::string JUnitXml(const std::vector<DiagramTestResult>& results);
// Writes JUnitXml(results) whole (WriteFileAtomically); throws WriteError.
void WriteJUnit(const std::vector<DiagramTestResult>& results, const std::string& path);

}  // namespace blockflow
