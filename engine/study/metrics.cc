#include "blockflow/engine/study/metrics.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/sample_time.h"

namespace blockflow {

double MeanAbsChange(const std::vector<double>& times, const std::vector<double>& values, double t0,
                     double t1, double period) {
  if (times.size() != values.size())
    throw std::invalid_argument("times and values differ in length");
  if (!(period >= 0.0) || !std::isfinite(period)) throw std::invalid_argument("a period is finite and >= 0");
  double sum = 0.0, previous = 0.0;
  size_t n = 0;
  bool have_previous = false;
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if ((t < t0 && !SameHit(t, t0)) || (t > t1 && !SameHit(t, t1))) continue;
    if (period > 0.0 && !AtPeriodHit(t, period)) continue;
    if (have_previous) {
      sum += std::fabs(values[i] - previous);
      ++n;
    }
    previous = values[i];
    have_previous = true;
  }
  if (n == 0) throw std::invalid_argument("fewer than two samples in the window");
  return sum / static_cast<double>(n);
}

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

std::vector<int> CsvTable::ColumnsOf(const std::string& signal) const {
  if (int c = Find(signal); c > 0) return {c};
  std::vector<int> cols;
  for (size_t i = 1; i < columns.size(); ++i)
    if (columns[i].rfind(signal + "[", 0) == 0) cols.push_back(static_cast<int>(i));
  return cols;
}

void CsvTable::ThrowNoColumn(const std::string& signal, const std::string& file) const {
  constexpr size_t kShown = 24;
  std::vector<std::string> names(columns.begin() + (columns.empty() ? 0 : 1), columns.end());
  std::vector<std::string> shown(names.begin(), names.begin() + std::min(names.size(), kShown));
  throw InputError(ErrorKind::kUnknownPort, SourceLoc{file},
                   "no column '" + signal + "'" + DidYouMean(signal, names) + "; the columns are: " +
                       JoinNames(shown) +
                       (names.size() > kShown ? " and " + std::to_string(names.size() - kShown) + " more" : ""));
}

int CsvTable::Find(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> ColumnsOf(const CsvTable& table, const std::string& signal, const std::string& file) {
  std::vector<int> cols = table.ColumnsOf(signal);
  if (cols.empty()) table.ThrowNoColumn(signal, file);
  return cols;
}

namespace {

// "col=name,col=name": a part without '=' is not a label, and is skipped.
void ReadLabels(std::string_view text, std::map<std::string, std::string>& labels) {
  for (size_t start = 0; start <= text.size();) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view part = text.substr(start, comma - start);
    if (const size_t eq = part.find('='); eq != std::string_view::npos && eq > 0)
      labels[std::string(part.substr(0, eq))] = std::string(part.substr(eq + 1));
    start = comma + 1;
  }
}

// A cell as a message may show it: printable characters, at most 32.
std::string Shown(std::string_view cell) {
  std::string out;
  for (char c : cell.substr(0, 32)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return cell.size() > 32 ? out + "..." : out;
}

}  // namespace

CsvTable ReadCsv(const std::string& path) {
  FileText file = ReadRegularFile(path, kMaxCsvBytes);
  if (!file.ok()) throw std::runtime_error(file.message);
  const std::string_view text = file.text;
  CsvTable table;
  int number = 0;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) {
      // No line end: a row cut short by a killed writer is not read.
      table.truncated = true;
      break;
    }
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    constexpr std::string_view kLabels = "# labels: ";
    if (line.substr(0, kLabels.size()) == kLabels) {
      ReadLabels(line.substr(kLabels.size()), table.labels);
      continue;
    }
    if (line[0] == '#') {
      table.comment = std::string(line.substr(1));
      constexpr std::string_view kStopped = "# stopped: ";
      if (line.substr(0, kStopped.size()) == kStopped) table.stopped = std::string(line.substr(kStopped.size()));
      continue;
    }
    std::vector<std::string_view> cells;
    for (size_t start = 0;;) {
      const size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (table.columns.empty()) {
      for (std::string_view c : cells) table.columns.emplace_back(c);
      table.data.resize(cells.size());
      continue;
    }
    if (cells.size() != table.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(table.columns.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      const std::string_view cell = cells[c];
      auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + Shown(cell) +
                                 "' is not a number");
      table.data[c].push_back(v);
    }
  }
  if (table.columns.empty()) throw std::runtime_error(path + ": no header");
  return table;
}

}  // namespace blockflow
