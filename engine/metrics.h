// Statistics of a logged signal (MODEL.md 3.9).
#pragma once

#include <string>
#include <vector>

namespace blockflow {

// Steady-state error statistics over a window: AME = |mean(e)|, STD the
// population standard deviation, RMS = sqrt(mean(e^2)); so
// RMS^2 = AME^2 + STD^2.
struct ErrorStats {
  double ame = 0.0;
  double std = 0.0;
  double rms = 0.0;
  size_t samples = 0;
};

// Over the samples with t0 <= t <= t1 (times within 1e-12 count as
// inside). Throws std::invalid_argument when the window holds no sample.
ErrorStats WindowStats(const std::vector<double>& times, const std::vector<double>& values,
                       double t0, double t1);

// Step-response figures of a signal y(t) that steps from `initial` to
// `target`, as MATLAB's stepinfo: crossing times interpolated linearly
// between samples. NaN where a figure does not exist (no step, never rises,
// still outside the band at the end).
struct StepInfo {
  double rise_time = 0.0;         // from rise_from to rise_to of the step, s
  double settling_time = 0.0;     // entering the band for good, after step_time, s
  double overshoot_percent = 0.0; // beyond target, in % of the step (0 if none)
};

struct StepOptions {
  double band_percent = 2.0;
  double rise_from_percent = 10.0, rise_to_percent = 90.0;
};

StepInfo MeasureStep(const std::vector<double>& times, const std::vector<double>& y,
                     double initial, double target, double step_time,
                     const StepOptions& options = {});

// A CSV written by `blockflow run`: a header row of names, then numbers;
// lines that start with '#' are comments.
struct CsvTable {
  std::vector<std::string> columns;  // "t" first
  std::vector<std::vector<double>> data;  // one vector per column
  std::string comment;  // the text of the last comment line, if any

  // Column index by name, or -1.
  int Find(const std::string& name) const;
};

// Throws std::runtime_error with file:line on a malformed file.
CsvTable ReadCsv(const std::string& path);

}  // namespace blockflow
