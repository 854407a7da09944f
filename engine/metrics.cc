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
