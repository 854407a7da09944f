#include "blockflow/engine/load/values.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "blockflow/engine/units.h"

namespace blockflow::loader_internal {

// Converts one scalar text to a number in SI, checking its unit against
// `unit` ("" dimensionless, "any", or an SI unit). Returns false and adds a
// diagnostic when it cannot; *is_string is set for text that is not a
// number at all (a choice such as 'sign').
bool ScalarToNumber(const std::string& text, const std::string& unit, const SourceLoc& loc,
                    const std::string& what, double* out, bool* is_string, DiagnosticList& errors) {
  *is_string = false;
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".nan" || lower == "nan") { *out = NAN; return true; }
  if (lower == ".inf" || lower == "inf" || lower == "+.inf" || lower == "+inf") { *out = INFINITY; return true; }
  if (lower == "-.inf" || lower == "-inf") { *out = -INFINITY; return true; }
  double number = 0.0;
  std::string u;
  if (!SplitQuantity(text, &number, &u)) {
    *is_string = true;
    return false;
  }
  if (u.empty()) {
    *out = number;
    return true;
  }
  std::string err;
  auto parsed = ParseUnit(u, &err);
  if (!parsed) {
    errors.Add(ErrorKind::kBadUnit, loc, what + ": " + err + " in '" + text + "'");
    return false;
  }
  if (unit != "any") {
    Dimension want;  // dimensionless unless a unit is given
    if (!unit.empty()) want = ParseUnit(unit, nullptr).value().dimension;  // checked at registration
    if (!(parsed->dimension == want)) {
      errors.Add(ErrorKind::kBadUnit, loc,
                 what + ": '" + text + "' is in " + parsed->dimension.ToString() + ", expected " +
                     (unit.empty() ? std::string("a plain number") : "a value in " + unit));
      return false;
    }
  }
  *out = number * parsed->factor;
  return true;
}

// Evaluates a node (number, quantity, expression, list, list of lists, or a
// name) into a ParamValue. Returns false and adds diagnostics on failure.
bool NodeToValue(const YAML::Node& node, const Origin& origin, const std::string& unit,
                 const Scope& scope, const std::string& what, ParamValue* out,
                 DiagnosticList& errors) {
  const SourceLoc loc = LocOf(node, origin);
  auto scalar_item = [&](const YAML::Node& n, double* v) -> bool {
    const SourceLoc l = LocOf(n, origin);
    if (!n.IsScalar()) {
      errors.Add(ErrorKind::kBadValue, l, what + ": expected a number, got " + Describe(n));
      return false;
    }
    const std::string& text = n.Scalar();
    if (!text.empty() && text[0] == '=') {
      try {
        ParamValue pv = EvaluateExpression(std::string_view(text).substr(1), scope);
        if (pv.size() != 1) {
          errors.Add(ErrorKind::kBadExpression, l,
                     what + ": an item of a list must be one number; '" + text + "' gives " +
                         std::to_string(pv.size()));
          return false;
        }
        *v = pv.data[0];
        return true;
      } catch (const ExpressionError& e) {
        errors.Add(ErrorKind::kBadExpression, l, what + ": in '" + text + "': " + e.what());
        return false;
      }
    }
    bool is_string = false;
    if (ScalarToNumber(text, unit, l, what, v, &is_string, errors)) return true;
    if (is_string)
      errors.Add(ErrorKind::kBadValue, l, what + ": expected a number, got '" + text + "'");
    return false;
  };

  if (!node.IsDefined() || node.IsNull()) {
    errors.Add(ErrorKind::kBadValue, loc, what + ": has no value");
    return false;
  }
  if (node.IsMap()) {
    errors.Add(ErrorKind::kBadValue, loc, what + ": expected a number or a list, got a map");
    return false;
  }
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    if (!text.empty() && text[0] == '=') {
      try {
        *out = EvaluateExpression(std::string_view(text).substr(1), scope);
        out->loc = loc;
        return true;
      } catch (const ExpressionError& e) {
        errors.Add(ErrorKind::kBadExpression, loc, what + ": in '" + text + "': " + e.what());
        return false;
      }
    }
    double v = 0.0;
    bool is_string = false;
    if (ScalarToNumber(text, unit, loc, what, &v, &is_string, errors)) {
      *out = ParamValue::Scalar(v, loc);
      out->text = text;
      return true;
    }
    if (is_string) {
      *out = ParamValue::String(text, loc);
      return true;
    }
    return false;
  }
  // A sequence: a vector, or a matrix when its items are lists.
  const size_t n = node.size();
  if (n == 0) {
    errors.Add(ErrorKind::kBadValue, loc, what + ": an empty list");
    return false;
  }
  bool rows = node[0].IsSequence();
  const size_t numbers = rows ? n * node[0].size() : n;
  if (numbers > kMaxValueNumbers) {
    errors.Add(ErrorKind::kOutOfRange, loc,
               what + ": holds " + std::to_string(numbers) + " numbers; a value holds at most " +
                   std::to_string(kMaxValueNumbers));
    return false;
  }
  ParamValue pv;
  pv.loc = loc;
  bool ok = true;
  if (!rows) {
    pv.shape = ParamValue::Shape::kVector;
    for (const YAML::Node& item : node) {
      if (item.IsSequence()) {
        errors.Add(ErrorKind::kRaggedMatrix, LocOf(item, origin),
                   what + ": a list mixes numbers and rows");
        return false;
      }
      double v = 0.0;
      ok = scalar_item(item, &v) && ok;
      pv.data.push_back(v);
    }
    pv.rows = 1;
    pv.cols = static_cast<int>(pv.data.size());
  } else {
    pv.shape = ParamValue::Shape::kMatrix;
    size_t cols = node[0].size();
    for (const YAML::Node& row : node) {
      if (!row.IsSequence()) {
        errors.Add(ErrorKind::kRaggedMatrix, LocOf(row, origin),
                   what + ": a matrix mixes rows and numbers; write every row as a list");
        return false;
      }
      if (row.size() != cols) {
        errors.Add(ErrorKind::kRaggedMatrix, LocOf(row, origin),
                   what + ": ragged matrix: this row has " + std::to_string(row.size()) +
                       " entries, the first has " + std::to_string(cols));
        return false;
      }
      for (const YAML::Node& item : row) {
        double v = 0.0;
        ok = scalar_item(item, &v) && ok;
        pv.data.push_back(v);
      }
    }
    pv.rows = static_cast<int>(n);
    pv.cols = static_cast<int>(cols);
    if (cols == 0) {
      errors.Add(ErrorKind::kBadValue, loc, what + ": a matrix with empty rows");
      return false;
    }
  }
  if (!ok) return false;
  *out = std::move(pv);
  return true;
}

// Checks a value against its spec: shape, finiteness, constraint, choices.
bool CheckValue(const ParamSpec& spec, const std::string& what, ParamValue* v,
                DiagnosticList& errors) {
  using Shape = ParamValue::Shape;
  const SourceLoc& loc = v->loc;
  auto bad = [&](ErrorKind kind, const std::string& msg) {
    errors.Add(kind, loc, what + ": " + msg);
    return false;
  };
  if (spec.type == ParamType::kString) {
    if (v->shape == Shape::kScalar && !v->text.empty()) v->shape = Shape::kString;
    if (v->shape != Shape::kString) return bad(ErrorKind::kBadValue, "expected text");
    return true;
  }
  const bool is_string = v->shape == Shape::kString;
  switch (spec.type) {
    case ParamType::kChoice: {
      if (!is_string || std::find(spec.choices.begin(), spec.choices.end(), v->text) == spec.choices.end()) {
        std::string got = is_string ? v->text : "a number";
        return bad(ErrorKind::kBadValue, "expected one of " + JoinNames(spec.choices) + ", got '" + got + "'" +
                                             (is_string ? DidYouMean(v->text, spec.choices) : std::string()));
      }
      return true;
    }
    case ParamType::kBool:
      if (!is_string || (v->text != "true" && v->text != "false"))
        return bad(ErrorKind::kBadValue, "expected true or false");
      return true;
    case ParamType::kSampleTime:
      if (is_string) {
        if (v->text == "continuous" || v->text == "inherited" || v->text == "constant") return true;
        return bad(ErrorKind::kBadValue, "expected a period in s, [period, offset], or one of "
                                         "continuous, inherited, constant; got '" + v->text + "'");
      }
      if (v->size() != 1 && v->size() != 2)
        return bad(ErrorKind::kBadValue, "expected a period or [period, offset]");
      if (!std::isfinite(v->data[0]) || v->data[0] <= 0.0)
        return bad(ErrorKind::kSampleTime, "a sample period must be a finite time > 0 (got " +
                                               std::to_string(v->data[0]) +
                                               "); write 'continuous' for a continuous block");
      if (v->size() == 2 && !(v->data[1] >= 0.0 && v->data[1] < v->data[0]))
        return bad(ErrorKind::kSampleTime, "a sample offset must be in [0, period)");
      return true;
    default:
      break;
  }
  if (is_string)
    return bad(ErrorKind::kBadValue, "expected a number, got '" + v->text + "'");
  switch (spec.type) {
    case ParamType::kReal:
    case ParamType::kInt:
      if (v->size() != 1) return bad(ErrorKind::kBadValue, "expected one number, got " +
                                                                std::to_string(v->size()));
      if (spec.type == ParamType::kInt && v->data[0] != std::floor(v->data[0]))
        return bad(ErrorKind::kBadValue, "expected an integer");
      break;
    case ParamType::kChannels:
    case ParamType::kVector:
      if (v->shape == Shape::kMatrix && v->rows != 1)
        return bad(ErrorKind::kBadValue, "expected a number or a list of numbers, got a matrix");
      break;
    default:
      break;
  }
  for (double d : v->data) {
    if (!std::isfinite(d))
      return bad(ErrorKind::kOutOfRange, "must be a finite number, got " +
                                             std::string(std::isnan(d) ? "NaN" : "infinity"));
    if (!spec.constraint.Admits(d)) {
      std::ostringstream os;
      os.precision(12);
      os << "must be " << spec.constraint.ToString() << ", got " << d;
      return bad(ErrorKind::kOutOfRange, os.str());
    }
  }
  return true;
}

}  // namespace blockflow::loader_internal
