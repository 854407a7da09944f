#include "engine/metrics.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/sample_time.h"

namespace blockflow {

ErrorStats WindowStats(const std::vector<double>& times, const std::vector<double>& values,
                       double t0, double t1) {
  if (times.size() != values.size())
    throw std::invalid_argument("times and values differ in length");
  double sum = 0.0, sum_sq = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if ((t < t0 && !SameHit(t, t0)) || (t > t1 && !SameHit(t, t1))) continue;
    sum += values[i];
    sum_sq += values[i] * values[i];
    ++n;
  }
  if (n == 0) throw std::invalid_argument("no sample in the window");
  ErrorStats s;
  s.samples = n;
  const double mean = sum / n;
  s.ame = std::fabs(mean);
  // Second pass for the deviation, so that a large mean costs no precision.
  double dev = 0.0;
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if ((t < t0 && !SameHit(t, t0)) || (t > t1 && !SameHit(t, t1))) continue;
    dev += (values[i] - mean) * (values[i] - mean);
  }
  s.std = std::sqrt(dev / n);
  s.rms = std::sqrt(sum_sq / n);
  return s;
}

namespace {

// The time at which y first reaches `level` moving in `direction`,
// interpolated between samples; NaN if never.
double FirstCrossing(const std::vector<double>& t, const std::vector<double>& y, double level,
                     double direction) {
  for (size_t i = 0; i < y.size(); ++i) {
    if (direction * (y[i] - level) >= 0) {
      if (i == 0) return t[0];
      const double a = y[i - 1], b = y[i];
      const double f = (b == a) ? 1.0 : (level - a) / (b - a);
      return t[i - 1] + f * (t[i] - t[i - 1]);
    }
  }
  return NAN;
}

}  // namespace

StepInfo MeasureStep(const std::vector<double>& t, const std::vector<double>& y, double initial,
                     double target, double step_time, const StepOptions& options) {
  StepInfo info;
  const double step = target - initial;
  if (step == 0 || y.empty()) return {NAN, NAN, NAN};
  const double dir = step > 0 ? 1.0 : -1.0;
  double peak = 0;
  for (double v : y) peak = std::max(peak, dir * (v - target) / std::fabs(step));
  info.overshoot_percent = 100.0 * peak;
  const double t_lo = FirstCrossing(t, y, initial + options.rise_from_percent / 100.0 * step, dir);
  const double t_hi = FirstCrossing(t, y, initial + options.rise_to_percent / 100.0 * step, dir);
  info.rise_time = t_hi - t_lo;  // NaN if either never happens
  const double band = options.band_percent / 100.0 * std::fabs(step);
  size_t last_out = y.size();
  for (size_t i = 0; i < y.size(); ++i)
    if (std::fabs(y[i] - target) > band) last_out = i;
  if (last_out == y.size()) {
    info.settling_time = t.front() - step_time;
  } else if (last_out + 1 == y.size()) {
    info.settling_time = NAN;
  } else {
    // Where it enters the band for the last time.
    const double a = std::fabs(y[last_out] - target), b = std::fabs(y[last_out + 1] - target);
    const double frac = a == b ? 1.0 : (a - band) / (a - b);
    info.settling_time = t[last_out] + frac * (t[last_out + 1] - t[last_out]) - step_time;
  }
  return info;
}

int CsvTable::Find(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  CsvTable table;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (line[0] == '#') {
      table.comment = line.substr(1);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (table.columns.empty()) {
      table.columns = cells;
      table.data.resize(cells.size());
      continue;
    }
    if (cells.size() != table.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(table.columns.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      const std::string& text = cells[c];
      auto r = std::from_chars(text.data(), text.data() + text.size(), v);
      if (r.ec != std::errc() || r.ptr != text.data() + text.size())
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + text +
                                 "' is not a number");
      table.data[c].push_back(v);
    }
  }
  if (table.columns.empty()) throw std::runtime_error(path + ": no header");
  return table;
}

}  // namespace blockflow
