#include "blockflow/bench/bench_table.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace blockflow::bench {
namespace {

// A number with `digits` significant digits ("3.62", "1016", "2760").
std::string Significant(double v, int digits = 3) {
  char text[64];
  if (std::fabs(v) >= std::pow(10.0, digits)) std::snprintf(text, sizeof text, "%.0f", v);
  else std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::string Padded(std::string text, size_t width) {
  if (text.size() < width) text.resize(width, ' ');
  return text + "  ";
}

// The counter `name`, when the row measured it.
const double* Counter(const BenchRow& row, const char* name) {
  auto it = row.counters.find(name);
  return it == row.counters.end() || std::isnan(it->second) ? nullptr : &it->second;
}

// What the row's counters say, besides the hand-written time and the ratio,
// in the order of bench_util.h; a counter this table does not know is
// printed with its name.
std::string WhatElse(const BenchRow& row) {
  struct Known {
    const char* name;
    const char* before;
    const char* after;
  };
  static const Known kKnown[] = {
      {"rt_factor", "", "x real time"},     {"blocks", "", " blocks"},
      {"ns_blk_step", "", " ns per block and step"},
      {"steps", "", " steps"},              {"rhs", "", " rhs"},
      {"jac", "", " jac"},                  {"rss_MB", "RSS ", " MB"},
      {"peak_MB", "peak ", " MB"},          {"threads", "", " threads"},
      {"runs_per_s", "", " runs/s"},
  };
  std::vector<std::string> parts;
  for (const Known& k : kKnown)
    if (const double* v = Counter(row, k.name))
      parts.push_back(k.before + Significant(*v) + (*v == 1 && k.name == std::string("threads") ? " thread" : k.after));
  for (const auto& [name, value] : row.counters) {
    bool known = name == "ratio" || name == "hand_ms";
    for (const Known& k : kKnown) known = known || name == k.name;
    if (!known && !std::isnan(value)) parts.push_back(name + " " + Significant(value));
  }
  if (!row.label.empty()) parts.push_back(row.label);
  std::string text;
  for (size_t i = 0; i < parts.size(); ++i) text += (i ? ", " : "") + parts[i];
  return text;
}

constexpr size_t kTime = 10, kHand = 12, kRatio = 5;

}  // namespace

std::string BenchTableHeader(size_t name_width) {
  std::string head = Padded("benchmark", name_width) + Padded("time", kTime) + Padded("hand-written", kHand) +
                     Padded("ratio", kRatio) + "what else";
  return head + "\n" + std::string(head.size(), '-') + "\n";
}

std::string BenchTableRow(const BenchRow& row, size_t name_width) {
  std::string line = Padded(row.name, name_width);
  if (!row.error.empty()) return line + "error: " + row.error + "\n";
  line += Padded(Significant(row.time) + " " + row.unit, kTime);
  const double* hand = Counter(row, "hand_ms");
  line += Padded(hand ? Significant(*hand) + " ms" : "", kHand);
  const double* ratio = Counter(row, "ratio");
  line += Padded(ratio ? Significant(*ratio) : "", kRatio);
  std::string text = line + WhatElse(row);
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text + "\n";
}

}  // namespace blockflow::bench
