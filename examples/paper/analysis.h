// What the results page (docs/RESULTS.md) measures in a paper run's log:
// tracking and estimate errors, the law's chatter and rotor clamps, and the
// Markdown it prints them in. Every figure is computed from the CSV a run
// wrote, so the page reports what the CSV holds.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "blockflow/engine/study/metrics.h"

namespace blockflow::paper {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
inline constexpr double kLawPeriod = 0.02;  // the laws' Ts, s
inline const char* const kAxes[3] = {"roll", "pitch", "yaw"};

// The column `name` of a run's log; throws std::runtime_error when absent.
std::vector<double> Col(const CsvTable& t, const std::string& name);
std::vector<double> Minus(const std::vector<double>& a, const std::vector<double>& b);
// angle - reference of one axis, rad.
std::vector<double> TrackingError(const CsvTable& t, int axis);
// The observer's disturbance estimate z3 minus the true lumped disturbance
// f = accel - b tau of one axis, rad/s^2.
std::vector<double> EstimateError(const CsvTable& t, int axis);

// The integral of t |e| by the trapezoidal rule over the logged samples
// (the paper's eq. 29 with w1 = 1, w2 = 0).
double Itae(const std::vector<double>& t, const std::vector<double>& e);
// RMS over the union of windows [a, b) (the last one closed).
double RmsOver(const std::vector<double>& t, const std::vector<double>& e,
               const std::vector<std::pair<double, double>>& windows);
// max |e| over [a, b).
double MaxAbsOver(const std::vector<double>& t, const std::vector<double>& e, double a, double b);
// The last time |e| exceeds `band` (0 when it never does; the run's end
// when it does at the last sample): after it, e stays within the band.
double SettledAfter(const std::vector<double>& t, const std::vector<double>& e, double band);

// What the law asks of the actuators over [from, to], at its hits.
struct LawEffort {
  std::array<double, 3> chatter{};  // mean |u_k - u_(k-1)| per sample, N m
  std::array<double, 3> rms{};      // RMS torque, N m
  int clamped = 0;                  // hits at which some rotor is at a limit
  int hits = 0;
  double mean_chatter() const { return (chatter[0] + chatter[1] + chatter[2]) / 3.0; }
};
// From ctrl.u and mixer.omega; a rotor is clamped at 0 or at omega_max.
LawEffort MeasureEffort(const CsvTable& t, double from, double to, double omega_max = 1000.0);

std::string Num(double v, int digits = 3);
std::string Fixed(double v, int decimals);
// "a/b/c" with `decimals`.
std::string Triple(const std::array<double, 3>& v, int decimals);

// A Markdown table.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void Row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Writes columns that share a first column (time, cycle or run) as a CSV
// that `blockflow plot` reads; a failed write throws.
void WriteColumns(const std::string& path, const std::string& x_name, const std::vector<double>& x,
                  const std::vector<std::pair<std::string, std::vector<double>>>& columns);

}  // namespace blockflow::paper
