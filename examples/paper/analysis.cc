#include "analysis.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "blockflow/engine/files.h"

namespace blockflow::paper {

std::vector<double> Col(const CsvTable& t, const std::string& name) {
  const int c = t.Find(name);
  if (c < 0) throw std::runtime_error("no column '" + name + "' in a paper run");
  return t.data[c];
}

std::vector<double> Minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

std::vector<double> TrackingError(const CsvTable& t, int axis) {
  const std::string i = "[" + std::to_string(axis) + "]";
  return Minus(Col(t, "plant.angles" + i), Col(t, "ref.y" + i));
}

std::vector<double> EstimateError(const CsvTable& t, int axis) {
  return Minus(Col(t, "observer.z[" + std::to_string(3 * axis + 2) + "]"),
               Col(t, "lumped.y[" + std::to_string(axis) + "]"));
}

double Itae(const std::vector<double>& t, const std::vector<double>& e) {
  double j = 0.0;
  for (size_t i = 1; i < t.size(); ++i)
    j += 0.5 * (t[i] - t[i - 1]) * (t[i] * std::fabs(e[i]) + t[i - 1] * std::fabs(e[i - 1]));
  return j;
}

double RmsOver(const std::vector<double>& t, const std::vector<double>& e,
               const std::vector<std::pair<double, double>>& windows) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    for (size_t w = 0; w < windows.size(); ++w) {
      const bool last = w + 1 == windows.size();
      const bool after_start = t[i] >= windows[w].first - 1e-12;
      const bool before_end = t[i] < windows[w].second - 1e-12 || (last && t[i] <= windows[w].second + 1e-12);
      if (after_start && before_end) {
        sum += e[i] * e[i];
        ++n;
        break;
      }
    }
  }
  if (n == 0) throw std::runtime_error("an empty window");
  return std::sqrt(sum / static_cast<double>(n));
}

double MaxAbsOver(const std::vector<double>& t, const std::vector<double>& e, double a, double b) {
  double m = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a - 1e-12 && t[i] < b - 1e-12) m = std::max(m, std::fabs(e[i]));
  return m;
}

double SettledAfter(const std::vector<double>& t, const std::vector<double>& e, double band) {
  for (size_t i = t.size(); i-- > 0;)
    if (std::fabs(e[i]) > band) return t[i];
  return 0.0;
}

LawEffort MeasureEffort(const CsvTable& t, double from, double to, double omega_max) {
  LawEffort out;
  const std::vector<double>& time = t.data[0];
  for (int a = 0; a < 3; ++a) {
    const std::vector<double> u = Col(t, "ctrl.u[" + std::to_string(a) + "]");
    out.chatter[a] = MeanAbsChange(time, u, from, to, kLawPeriod);
    out.rms[a] = WindowStats(time, u, from, to).rms;
  }
  std::array<std::vector<double>, 4> omega;
  for (int r = 0; r < 4; ++r) omega[r] = Col(t, "mixer.omega[" + std::to_string(r) + "]");
  for (size_t i = 0; i < time.size(); ++i) {
    if (time[i] < from - 1e-12 || time[i] > to + 1e-12 || !AtPeriodHit(time[i], kLawPeriod)) continue;
    ++out.hits;
    bool clamped = false;
    for (int r = 0; r < 4; ++r) clamped = clamped || omega[r][i] <= 0.0 || omega[r][i] >= omega_max * (1 - 1e-12);
    out.clamped += clamped;
  }
  return out;
}

std::string Num(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream os;
  os << std::setprecision(digits) << std::defaultfloat << v;
  return os.str();
}

std::string Fixed(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

std::string Triple(const std::array<double, 3>& v, int decimals) {
  if (std::isnan(v[0]) && std::isnan(v[1]) && std::isnan(v[2])) return "n/a";
  return Fixed(v[0], decimals) + "/" + Fixed(v[1], decimals) + "/" + Fixed(v[2], decimals);
}

std::string Table::str() const {
  std::ostringstream os;
  auto line = [&](const std::vector<std::string>& cells) {
    os << "|";
    for (const std::string& c : cells) os << " " << c << " |";
    os << "\n";
  };
  line(header_);
  os << "|";
  for (size_t i = 0; i < header_.size(); ++i) os << (i == 0 ? ":---|" : "---:|");
  os << "\n";
  for (const auto& r : rows_) line(r);
  return os.str();
}

void WriteColumns(const std::string& path, const std::string& x_name, const std::vector<double>& x,
                  const std::vector<std::pair<std::string, std::vector<double>>>& columns) {
  std::ostringstream out;
  out.precision(17);
  out << x_name;
  for (const auto& [name, v] : columns) out << "," << name;
  out << "\n";
  for (size_t i = 0; i < x.size(); ++i) {
    out << x[i];
    for (const auto& [name, v] : columns) out << "," << (i < v.size() ? v[i] : NAN);
    out << "\n";
  }
  WriteFileAtomically(path, out.str());
}

}  // namespace blockflow::paper
