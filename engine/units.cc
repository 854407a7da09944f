#include "blockflow/engine/units.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace blockflow {

namespace {

struct KnownUnit {
  std::string_view name;
  double factor;
  Dimension dimension;
};

constexpr double kPi = std::numbers::pi;
constexpr Dimension kNone{{0, 0, 0, 0}};
constexpr Dimension kLength{{1, 0, 0, 0}};
constexpr Dimension kMass{{0, 1, 0, 0}};
constexpr Dimension kTime{{0, 0, 1, 0}};
constexpr Dimension kAngle{{0, 0, 0, 1}};
constexpr Dimension kFrequency{{0, 0, -1, 0}};
constexpr Dimension kAngularRate{{0, 0, -1, 1}};
constexpr Dimension kForce{{1, 1, -2, 0}};

const KnownUnit kUnits[] = {
    {"m", 1.0, kLength},           {"cm", 1e-2, kLength},
    {"mm", 1e-3, kLength},         {"km", 1e3, kLength},
    {"kg", 1.0, kMass},            {"g", 1e-3, kMass},
    {"s", 1.0, kTime},             {"ms", 1e-3, kTime},
    {"us", 1e-6, kTime},           {"min", 60.0, kTime},
    {"h", 3600.0, kTime},          {"rad", 1.0, kAngle},
    {"deg", kPi / 180.0, kAngle},  {"mrad", 1e-3, kAngle},
    {"rev", 2.0 * kPi, kAngle},    {"Hz", 1.0, kFrequency},
    {"kHz", 1e3, kFrequency},      {"rpm", 2.0 * kPi / 60.0, kAngularRate},
    {"N", 1.0, kForce},            {"1", 1.0, kNone},
    {"%", 0.01, kNone},
};

const KnownUnit* Lookup(std::string_view name) {
  for (const KnownUnit& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace

std::string Dimension::ToString() const {
  static const char* kNames[] = {"m", "kg", "s", "rad"};
  std::string num, den;
  for (int i : {1, 0, 3, 2}) {
    int e = exp[i];
    if (e == 0) continue;
    std::string& part = e > 0 ? num : den;
    if (!part.empty()) part += '*';
    part += kNames[i];
    if (std::abs(e) != 1) part += "^" + std::to_string(std::abs(e));
  }
  if (num.empty()) num = "1";
  return den.empty() ? num : num + "/" + den;
}

std::optional<UnitFactor> ParseUnit(std::string_view unit, std::string* error) {
  UnitFactor result;
  int sign = +1;  // +1 before '/', -1 after
  size_t i = 0;
  bool any = false;
  auto fail = [&](std::string msg) -> std::optional<UnitFactor> {
    if (error) *error = std::move(msg);
    return std::nullopt;
  };
  while (i < unit.size()) {
    char c = unit[i];
    if (c == ' ' || c == '*' || c == '.') { ++i; continue; }
    if (c == '/') {
      if (sign < 0) return fail("only one '/' is allowed in a unit");
      sign = -1;
      ++i;
      continue;
    }
    size_t j = i;
    while (j < unit.size() && unit[j] != ' ' && unit[j] != '*' && unit[j] != '/' &&
           unit[j] != '^')
      ++j;
    std::string_view name = unit.substr(i, j - i);
    const KnownUnit* u = Lookup(name);
    if (!u) return fail("unknown unit '" + std::string(name) + "'");
    int power = 1;
    if (j < unit.size() && unit[j] == '^') {
      size_t k = j + 1;
      if (k < unit.size() && unit[k] == '-') ++k;
      size_t digits_start = k;
      while (k < unit.size() && std::isdigit(static_cast<unsigned char>(unit[k]))) ++k;
      if (k == digits_start) return fail("expected an integer power after '^'");
      if (k - digits_start > 2) return fail("a power after '^' must be from -99 to 99");
      power = std::atoi(std::string(unit.substr(j + 1, k - j - 1)).c_str());
      j = k;
    }
    const int e = sign * power;
    result.factor *= std::pow(u->factor, e);
    for (int d = 0; d < 4; ++d) result.dimension.exp[d] += e * u->dimension.exp[d];
    any = true;
    i = j;
  }
  if (!any) return fail("empty unit");
  return result;
}

bool SplitQuantity(std::string_view text, double* number, std::string* unit) {
  size_t b = 0;
  while (b < text.size() && text[b] == ' ') ++b;
  size_t start = b;
  if (b < text.size() && text[b] == '+') ++b;
  auto r = std::from_chars(text.data() + b, text.data() + text.size(), *number);
  if (r.ec != std::errc()) return false;
  if (start < b && text[start] == '+' && text[b] == '-') return false;
  size_t u = static_cast<size_t>(r.ptr - text.data());
  while (u < text.size() && text[u] == ' ') ++u;
  size_t e = text.size();
  while (e > u && text[e - 1] == ' ') --e;
  *unit = std::string(text.substr(u, e - u));
  return true;
}

}  // namespace blockflow
