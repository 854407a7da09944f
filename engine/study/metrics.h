// Statistics of a logged signal (docs/paper_blocks.md#error-statistics).
#pragma once

#include <cmath>
#include <map>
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

// Whether t is a hit of a rate of `period` (t = j * period within 1e-9 s).
inline bool AtPeriodHit(double t, double period) {
  return std::fabs(t / period - std::round(t / period)) * period <= 1e-9;
}

// Chatter of a sampled signal: the mean of |y_k - y_(k-1)| over the
// consecutive samples k-1, k with t0 <= t <= t1 (as WindowStats), counting
// only the samples at t = j * period (within 1e-9 s) when period > 0 (the
// hits of a law that runs at that period: samples the log took between
// hits, at events, would otherwise dilute the mean). Throws
// std::invalid_argument when fewer than two samples qualify.
double MeanAbsChange(const std::vector<double>& times, const std::vector<double>& values, double t0,
                     double t1, double period = 0.0);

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
// lines that start with '#' are comments. Lines may end in "\r\n".
struct CsvTable {
  std::vector<std::string> columns;  // "t" first
  std::vector<std::vector<double>> data;  // one vector per column
  std::string comment;  // the text of the last comment line, if any
  // The channels' names of a "# labels: col=name,..." line (CsvSink), by
  // column; that line is not `comment`.
  std::map<std::string, std::string> labels;
  // The text after "# stopped: " when the run that wrote the file stopped
  // early (a failure, or "interrupted by SIGINT at t = ... s"); "" else.
  std::string stopped;
  // The last line had no line end: the writer was killed in the middle of
  // it. That line is not read (it may hold a cut number).
  bool truncated = false;

  // Column index by name, or -1.
  int Find(const std::string& name) const;
  // The columns (after t) a signal names: itself, or every "signal[i]" of
  // a port; empty when none.
  std::vector<int> ColumnsOf(const std::string& signal) const;
  // Throws InputError (kUnknownPort, citing `file`): "no column 'x' (did
  // you mean 'y'?); the columns are: ..." naming at most 24 of them.
  [[noreturn]] void ThrowNoColumn(const std::string& signal, const std::string& file) const;
};

// The columns of `table` that `signal` names, as `blockflow stats` and
// `blockflow plot` read them: the column of that name, or every
// "signal[i]" (all the channels of a port); never the time column. Throws
// InputError (kUnknownPort, citing `file`, with the closest name) when it
// names none.
std::vector<int> ColumnsOf(const CsvTable& table, const std::string& signal, const std::string& file);

// The most bytes ReadCsv reads.
constexpr size_t kMaxCsvBytes = size_t{2} << 30;

// Reads a regular file of at most kMaxCsvBytes. Throws std::runtime_error
// with file:line on a malformed file; a cell quoted in a message is cut to
// a few printable characters.
CsvTable ReadCsv(const std::string& path);

}  // namespace blockflow
