#include "engine/loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "engine/diagram_builder.h"
#include "engine/expression.h"
#include "engine/units.h"

namespace blockflow {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Positions.

// Where a node came from: a file, or a command-line argument ("--set ...").
struct Origin {
  std::string file;
  bool pseudo = false;  // not a file: positions inside it are meaningless
};

SourceLoc LocOf(const YAML::Node& node, const Origin& origin) {
  SourceLoc loc;
  loc.file = origin.file;
  if (!origin.pseudo && node.IsDefined()) {
    YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

// ---------------------------------------------------------------------------
// The raw tree: what a file says, with positions, before evaluation.

struct RawEntry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
  Origin origin;
  SourceLoc loc() const { return LocOf(key_node.IsDefined() ? key_node : value, origin); }
  SourceLoc value_loc() const { return LocOf(value, origin); }
};

struct RawBlock {
  std::string id;
  SourceLoc loc;
  std::optional<RawEntry> type;
  std::vector<RawEntry> params;  // everything but `type`, in file order
};

struct RawDiagram {
  Origin origin;
  std::string dir;  // where relative includes are found
  std::vector<RawEntry> parameters;
  std::vector<RawBlock> blocks;
  std::vector<RawEntry> connections;
  std::vector<RawEntry> inputs, outputs;  // subsystem exposures
  std::optional<RawEntry> t_end, solver, log, log_dt, name, description, file_format;
  SourceLoc root_loc;
};

const std::vector<std::string> kTopKeys = {
    "file_format", "name", "description", "t_end", "solver", "parameters", "blocks",
    "connections", "log", "log_dt", "inputs", "outputs"};

// Reads and parses one file; returns false (with diagnostics) if it cannot.
bool ReadYaml(const std::string& path, size_t max_bytes, const SourceLoc& cited_from,
              ErrorKind missing_kind, YAML::Node* root, DiagnosticList& errors) {
  std::error_code ec;
  if (!fs::exists(path, ec) || fs::is_directory(path, ec)) {
    errors.Add(missing_kind, cited_from.known() ? cited_from : SourceLoc{path},
               "cannot read '" + path + "': no such file");
    return false;
  }
  auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    errors.Add(ErrorKind::kFileTooLarge, SourceLoc{path},
               "the file is " + std::to_string(size) + " bytes; diagrams are limited to " +
                   std::to_string(max_bytes) + " bytes");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.Add(missing_kind, cited_from.known() ? cited_from : SourceLoc{path},
               "cannot open '" + path + "'");
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  try {
    *root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLoc loc{path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                  e.mark.column >= 0 ? e.mark.column + 1 : 0};
    errors.Add(ErrorKind::kYamlSyntax, loc, "YAML syntax: " + e.msg);
    return false;
  }
  if (!root->IsDefined() || root->IsNull()) {
    errors.Add(ErrorKind::kEmptyFile, SourceLoc{path, 1, 1},
               "the file is empty; a diagram starts with 'file_format: 1'");
    return false;
  }
  return true;
}

bool ParseYamlText(const std::string& text, const std::string& label, YAML::Node* root,
                   DiagnosticList& errors) {
  try {
    *root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLoc loc{label, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                  e.mark.column >= 0 ? e.mark.column + 1 : 0};
    errors.Add(ErrorKind::kYamlSyntax, loc, "YAML syntax: " + e.msg);
    return false;
  }
  if (!root->IsDefined() || root->IsNull()) {
    errors.Add(ErrorKind::kEmptyFile, SourceLoc{label, 1, 1},
               "the text is empty; a diagram starts with 'file_format: 1'");
    return false;
  }
  return true;
}

// Iterates a map node into entries, reporting duplicate keys.
std::vector<RawEntry> MapEntries(const YAML::Node& map, const Origin& origin,
                                 const std::string& what, DiagnosticList& errors) {
  std::vector<RawEntry> out;
  std::map<std::string, SourceLoc> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    RawEntry e;
    e.key_node = it->first;
    e.value = it->second;
    e.origin = origin;
    if (!it->first.IsScalar()) {
      errors.Add(ErrorKind::kBadValue, LocOf(it->first, origin), "a key of " + what + " must be a name");
      continue;
    }
    e.key = it->first.Scalar();
    auto [pos, fresh] = seen.emplace(e.key, e.loc());
    if (!fresh) {
      errors.Add(what == "blocks" ? ErrorKind::kDuplicateId : ErrorKind::kUnknownKey, e.loc(),
                 (what == "blocks" ? "block id '" : "key '") + e.key + "' appears twice in " +
                     what + " (first at " + pos->second.ToString() + ")");
      continue;
    }
    out.push_back(std::move(e));
  }
  return out;
}

void ParseRawBlock(const RawEntry& entry, RawBlock* block, DiagnosticList& errors) {
  block->id = entry.key;
  block->loc = entry.loc();
  if (!entry.value.IsMap()) {
    errors.Add(ErrorKind::kBadValue, entry.value_loc(),
               "block '" + entry.key + "' must be a map such as {type: gain, k: 2}");
    return;
  }
  for (RawEntry& p : MapEntries(entry.value, entry.origin, "block '" + entry.key + "'", errors)) {
    if (p.key == "type") block->type = p;
    else block->params.push_back(std::move(p));
  }
}

// Parses a diagram file (or text) into its raw tree.
bool ParseRaw(const YAML::Node& root, const Origin& origin, const std::string& dir,
              RawDiagram* raw, DiagnosticList& errors, bool is_overlay) {
  raw->origin = origin;
  raw->dir = dir;
  raw->root_loc = LocOf(root, origin);
  if (!root.IsMap()) {
    errors.Add(ErrorKind::kBadValue, raw->root_loc,
               is_overlay ? "an overlay must be a map with parameters: and/or blocks:"
                          : "a diagram must be a map that starts with 'file_format: 1'");
    return false;
  }
  for (RawEntry& e : MapEntries(root, origin, "the diagram", errors)) {
    const std::string& k = e.key;
    if (k == "file_format") raw->file_format = e;
    else if (k == "name") raw->name = e;
    else if (k == "description") raw->description = e;
    else if (k == "t_end") raw->t_end = e;
    else if (k == "solver") raw->solver = e;
    else if (k == "log") raw->log = e;
    else if (k == "log_dt") raw->log_dt = e;
    else if (k == "parameters") {
      if (e.value.IsNull()) continue;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "parameters: must be a map of name: value");
        continue;
      }
      raw->parameters = MapEntries(e.value, origin, "parameters", errors);
    } else if (k == "blocks") {
      if (e.value.IsNull()) continue;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "blocks: must be a map of id: {type: ..., ...}");
        continue;
      }
      for (RawEntry& b : MapEntries(e.value, origin, "blocks", errors)) {
        RawBlock rb;
        ParseRawBlock(b, &rb, errors);
        raw->blocks.push_back(std::move(rb));
      }
    } else if (k == "connections") {
      if (e.value.IsNull()) continue;
      if (!e.value.IsSequence()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(),
                   "connections: must be a list such as '- plant.angles -> observer.y'");
        continue;
      }
      for (const YAML::Node& c : e.value) raw->connections.push_back({"", YAML::Node(), c, origin});
    } else if (k == "inputs" || k == "outputs") {
      if (e.value.IsNull()) continue;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), k + ": must be a map of name: block.port");
        continue;
      }
      (k == "inputs" ? raw->inputs : raw->outputs) = MapEntries(e.value, origin, k, errors);
    } else {
      std::string close = ClosestName(k, kTopKeys);
      errors.Add(ErrorKind::kUnknownKey, e.loc(),
                 "unknown key '" + k + "'" + (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; a diagram has: file_format, name, description, t_end, solver, "
                     "parameters, blocks, connections, log, log_dt, inputs, outputs");
    }
  }
  if (!is_overlay) {
    if (!raw->file_format) {
      errors.Add(ErrorKind::kFileFormat, raw->root_loc, "missing 'file_format: 1' (the first line of a diagram)");
    } else {
      const YAML::Node& v = raw->file_format->value;
      if (!v.IsScalar() || v.Scalar() != "1")
        errors.Add(ErrorKind::kFileFormat, raw->file_format->value_loc(),
                   "file_format must be 1 (this blockflow reads format 1), got '" +
                       (v.IsScalar() ? v.Scalar() : std::string("a non-scalar")) + "'");
    }
  }
  return true;
}

// ---------------------------------------------------------------------------
// Values.

std::string Describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

// Converts one scalar text to a number in SI, checking its unit against
// `unit` ("" dimensionless, "any", or an SI unit). Returns false and adds a
// diagnostic when it cannot; *is_string is set for text that is not a
// number at all (a choice such as 'sign').
bool ScalarToNumber(const std::string& text, const std::string& unit, const SourceLoc& loc,
                    const std::string& what, double* out, bool* is_string, DiagnosticList& errors) {
  *is_string = false;
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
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
    if (!unit.empty()) want = ParseUnit(unit, nullptr)->dimension;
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
        std::string list;
        for (const std::string& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        std::string got = is_string ? v->text : "a number";
        std::string close = is_string ? ClosestName(v->text, spec.choices) : "";
        return bad(ErrorKind::kBadValue, "expected one of " + list + ", got '" + got + "'" +
                                             (close.empty() ? "" : " (did you mean '" + close + "'?)"));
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

// ---------------------------------------------------------------------------
// Elaboration: raw tree -> flat list of blocks and wires.

struct FlatBlock {
  std::string id;
  const BlockType* type = nullptr;
  std::map<std::string, ParamValue> values;
  SourceLoc loc;
  int width = 0;       // 0 until known
  bool infer = false;  // width comes from the driving signal
};

struct Endpoint {
  std::string block, port;
};

struct FlatWire {
  Endpoint from, to;
  SourceLoc loc;
};

// What a subsystem instance exposes, in flat names.
struct Exposure {
  std::map<std::string, std::vector<Endpoint>> inputs;
  std::map<std::string, Endpoint> outputs;
  SourceLoc loc;
};

struct Flat {
  std::vector<FlatBlock> blocks;
  std::vector<FlatWire> wires;
  std::set<std::string> declared;  // every block id, including failed ones
  std::map<std::string, Exposure> subsystems;  // by flat instance id
};

bool ParseEndpoint(const std::string& text, Endpoint* e) {
  std::string s = text;
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  size_t dot = s.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
  e->block = s.substr(0, dot);
  e->port = s.substr(dot + 1);
  for (char c : s)
    if (std::isspace(static_cast<unsigned char>(c))) return false;
  return true;
}

bool ValidId(const std::string& id) {
  if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_')) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

class Elaborator {
 public:
  Elaborator(const BlockRegistry& registry, const LoadOptions& options, DiagnosticList& errors)
      : registry_(registry), options_(options), errors_(errors) {}

  // Elaborates `raw` into `flat`, with ids prefixed by `prefix` and
  // parameters overridden by `overrides`. `stack` holds the files being
  // included, for cycle detection.
  void Run(const RawDiagram& raw, const std::string& prefix,
           const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
           std::vector<std::string>& stack, Flat& flat, Exposure* exposure, Scope* scope_out);

 private:
  void Parameters(const RawDiagram& raw,
                  const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
                  Scope& scope);
  void Block(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
             const Scope& scope, std::vector<std::string>& stack, Flat& flat);
  void Subsystem(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
                 const Scope& scope, std::vector<std::string>& stack, Flat& flat);
  // Resolves a connection endpoint in the scope of one diagram level.
  bool ResolveOutput(const Endpoint& e, const std::string& prefix, const Flat& flat,
                     const SourceLoc& loc, Endpoint* out);
  bool ResolveInputs(const Endpoint& e, const std::string& prefix, const Flat& flat,
                     const SourceLoc& loc, std::vector<Endpoint>* out);

  const BlockRegistry& registry_;
  const LoadOptions& options_;
  DiagnosticList& errors_;
};

void Elaborator::Parameters(const RawDiagram& raw,
                            const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
                            Scope& scope) {
  std::set<std::string> known;
  for (const RawEntry& p : raw.parameters) {
    known.insert(p.key);
    auto o = overrides.find(p.key);
    if (o != overrides.end()) {
      scope.Set(p.key, o->second.first);
      continue;
    }
    ParamValue v;
    if (!NodeToValue(p.value, p.origin, "any", scope, "parameter '" + p.key + "'", &v, errors_))
      continue;
    if (v.shape == ParamValue::Shape::kString) {
      errors_.Add(ErrorKind::kBadValue, v.loc,
                  "parameter '" + p.key + "': expected a number, a list or '= expression', got '" +
                      v.text + "'");
      continue;
    }
    scope.Set(p.key, std::move(v));
  }
  std::vector<std::string> names(known.begin(), known.end());
  for (const auto& [name, value] : overrides) {
    if (known.count(name)) continue;
    std::string close = ClosestName(name, names);
    errors_.Add(ErrorKind::kUnknownParameter, value.second,
                "'" + name + "' is not a parameter of " + raw.origin.file +
                    (close.empty() ? "" : " (did you mean '" + close + "'?)"));
  }
}

void Elaborator::Subsystem(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
                           const Scope& scope, std::vector<std::string>& stack, Flat& flat) {
  const std::string flat_id = prefix + rb.id;
  const RawEntry* file = nullptr;
  const RawEntry* params = nullptr;
  for (const RawEntry& p : rb.params) {
    if (p.key == "file") file = &p;
    else if (p.key == "parameters") params = &p;
    else {
      std::string close = ClosestName(p.key, {"file", "parameters"});
      errors_.Add(ErrorKind::kUnknownParameter, p.loc(),
                  "subsystem '" + rb.id + "' has no parameter '" + p.key + "'" +
                      (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                      "; a subsystem takes file: and parameters:");
    }
  }
  if (!file || !file->value.IsScalar()) {
    errors_.Add(ErrorKind::kMissingParameter, file ? file->value_loc() : rb.loc,
                "subsystem '" + rb.id + "' needs 'file: other.yaml'");
    return;
  }
  fs::path path = fs::path(file->value.Scalar());
  if (path.is_relative()) path = fs::path(raw.dir) / path;
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  const std::string key = ec ? path.string() : canonical.string();
  if (std::find(stack.begin(), stack.end(), key) != stack.end()) {
    std::string chain;
    for (const std::string& s : stack) chain += fs::path(s).filename().string() + " -> ";
    chain += fs::path(key).filename().string();
    errors_.Add(ErrorKind::kIncludeCycle, file->value_loc(),
                "subsystem '" + rb.id + "' includes itself: " + chain);
    return;
  }
  // Overrides are evaluated in this (the parent's) scope.
  std::map<std::string, std::pair<ParamValue, SourceLoc>> overrides;
  if (params && !params->value.IsNull()) {
    if (!params->value.IsMap()) {
      errors_.Add(ErrorKind::kBadValue, params->value_loc(),
                  "subsystem '" + rb.id + "': parameters: must be a map of name: value");
    } else {
      for (const RawEntry& p : MapEntries(params->value, params->origin, "parameters", errors_)) {
        ParamValue v;
        if (NodeToValue(p.value, p.origin, "any", scope,
                        "subsystem '" + rb.id + "', parameter '" + p.key + "'", &v, errors_))
          overrides[p.key] = {std::move(v), p.loc()};
      }
    }
  }
  YAML::Node root;
  const std::string shown = path.lexically_normal().string();
  if (!ReadYaml(shown, options_.max_file_bytes, file->value_loc(), ErrorKind::kIncludeMissing,
                &root, errors_))
    return;
  RawDiagram sub;
  if (!ParseRaw(root, Origin{shown}, path.parent_path().string(), &sub, errors_, false)) return;
  stack.push_back(key);
  Exposure exposure;
  exposure.loc = rb.loc;
  flat.declared.insert(flat_id);
  Run(sub, flat_id + "/", overrides, stack, flat, &exposure, nullptr);
  stack.pop_back();
  flat.subsystems[flat_id] = std::move(exposure);
}

void Elaborator::Block(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
                       const Scope& scope, std::vector<std::string>& stack, Flat& flat) {
  const std::string flat_id = prefix + rb.id;
  if (!ValidId(rb.id)) {
    errors_.Add(ErrorKind::kBadValue, rb.loc,
                "block id '" + rb.id + "' must start with a letter and hold only letters, "
                "digits, '_' and '-'");
    return;
  }
  if (!rb.type) {
    errors_.Add(ErrorKind::kMissingKey, rb.loc, "block '" + rb.id + "' has no 'type:'");
    flat.declared.insert(flat_id);
    return;
  }
  const std::string type_name = rb.type->value.IsScalar() ? rb.type->value.Scalar() : "";
  if (type_name == "subsystem") {
    Subsystem(rb, raw, prefix, scope, stack, flat);
    return;
  }
  flat.declared.insert(flat_id);
  const BlockType* type = registry_.Find(type_name);
  if (!type) {
    std::vector<std::string> names = registry_.TypeNames();
    names.push_back("subsystem");
    std::string close = ClosestName(type_name, names);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    errors_.Add(ErrorKind::kUnknownBlockType, rb.type->value_loc(),
                "unknown block type '" + type_name + "'" +
                    (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                    "; known types: " + list);
    return;
  }
  const BlockDescriptor& desc = type->descriptor;
  FlatBlock fb;
  fb.id = flat_id;
  fb.type = type;
  fb.loc = rb.loc;
  bool ok = true;
  for (const RawEntry& p : rb.params) {
    const ParamSpec* spec = desc.FindParam(p.key);
    if (!spec) {
      std::string close = ClosestName(p.key, desc.ParamNames());
      std::string list;
      for (const std::string& n : desc.ParamNames()) list += (list.empty() ? "" : ", ") + n;
      errors_.Add(ErrorKind::kUnknownParameter, p.loc(),
                  "block '" + rb.id + "' (" + type_name + ") has no parameter '" + p.key + "'" +
                      (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                      "; its parameters are: " + (list.empty() ? "none" : list));
      ok = false;
      continue;
    }
    const std::string what = "block '" + rb.id + "' (" + type_name + "), parameter '" + p.key + "'";
    ParamValue v;
    if (!NodeToValue(p.value, p.origin, spec->unit, scope, what, &v, errors_) ||
        !CheckValue(*spec, what, &v, errors_)) {
      ok = false;
      continue;
    }
    fb.values[p.key] = std::move(v);
  }
  for (const ParamSpec& spec : desc.params) {
    if (fb.values.count(spec.name)) continue;
    bool given = std::any_of(rb.params.begin(), rb.params.end(),
                             [&](const RawEntry& p) { return p.key == spec.name; });
    if (given) continue;  // given but invalid: already reported
    if (spec.required) {
      errors_.Add(ErrorKind::kMissingParameter, rb.loc,
                  "block '" + rb.id + "' (" + type_name + ") needs parameter '" + spec.name + "'" +
                      (spec.doc.empty() ? "" : " (" + spec.doc + ")"));
      ok = false;
      continue;
    }
    if (spec.default_value.empty()) continue;
    YAML::Node node = YAML::Load(spec.default_value);
    ParamValue v;
    DiagnosticList local;
    if (!NodeToValue(node, Origin{"<default>", true}, spec.unit, scope, spec.name, &v, local))
      throw std::logic_error(type_name + "." + spec.name + ": bad default '" + spec.default_value + "'");
    v.loc = rb.loc;
    fb.values[spec.name] = std::move(v);
  }
  if (!ok) return;
  flat.blocks.push_back(std::move(fb));
}

bool Elaborator::ResolveOutput(const Endpoint& e, const std::string& prefix, const Flat& flat,
                               const SourceLoc& loc, Endpoint* out) {
  const std::string id = prefix + e.block;
  auto sub = flat.subsystems.find(id);
  if (sub == flat.subsystems.end()) {
    *out = {id, e.port};
    return true;
  }
  auto it = sub->second.outputs.find(e.port);
  if (it == sub->second.outputs.end()) {
    std::vector<std::string> names;
    std::string list;
    for (const auto& [n, ep] : sub->second.outputs) {
      names.push_back(n);
      list += (list.empty() ? "" : ", ") + n;
    }
    std::string close = ClosestName(e.port, names);
    errors_.Add(ErrorKind::kUnknownPort, loc,
                "subsystem '" + e.block + "' has no output '" + e.port + "'" +
                    (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                    "; its outputs are: " + (list.empty() ? "none" : list));
    return false;
  }
  *out = it->second;
  return true;
}

bool Elaborator::ResolveInputs(const Endpoint& e, const std::string& prefix, const Flat& flat,
                               const SourceLoc& loc, std::vector<Endpoint>* out) {
  const std::string id = prefix + e.block;
  auto sub = flat.subsystems.find(id);
  if (sub == flat.subsystems.end()) {
    out->push_back({id, e.port});
    return true;
  }
  auto it = sub->second.inputs.find(e.port);
  if (it == sub->second.inputs.end()) {
    std::vector<std::string> names;
    std::string list;
    for (const auto& [n, eps] : sub->second.inputs) {
      names.push_back(n);
      list += (list.empty() ? "" : ", ") + n;
    }
    std::string close = ClosestName(e.port, names);
    errors_.Add(ErrorKind::kUnknownPort, loc,
                "subsystem '" + e.block + "' has no input '" + e.port + "'" +
                    (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                    "; its inputs are: " + (list.empty() ? "none" : list));
    return false;
  }
  out->insert(out->end(), it->second.begin(), it->second.end());
  return true;
}

void Elaborator::Run(const RawDiagram& raw, const std::string& prefix,
                     const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
                     std::vector<std::string>& stack, Flat& flat, Exposure* exposure,
                     Scope* scope_out) {
  Scope scope;
  Parameters(raw, overrides, scope);
  for (const RawBlock& rb : raw.blocks) Block(rb, raw, prefix, scope, stack, flat);

  for (const RawEntry& c : raw.connections) {
    const SourceLoc loc = c.value_loc();
    std::vector<std::pair<std::string, std::string>> pairs;  // from text, to text
    if (c.value.IsScalar()) {
      const std::string& s = c.value.Scalar();
      size_t arrow = s.find("->");
      if (arrow == std::string::npos || s.find("->", arrow + 2) != std::string::npos) {
        errors_.Add(ErrorKind::kBadConnection, loc,
                    "a connection is 'block.port -> block.port', got '" + s + "'");
        continue;
      }
      pairs.push_back({s.substr(0, arrow), s.substr(arrow + 2)});
    } else if (c.value.IsMap() && c.value["from"] && c.value["to"]) {
      const YAML::Node& to = c.value["to"];
      if (!c.value["from"].IsScalar()) {
        errors_.Add(ErrorKind::kBadConnection, loc, "'from:' must be block.port");
        continue;
      }
      if (to.IsScalar()) pairs.push_back({c.value["from"].Scalar(), to.Scalar()});
      else if (to.IsSequence())
        for (const YAML::Node& t : to)
          if (t.IsScalar()) pairs.push_back({c.value["from"].Scalar(), t.Scalar()});
    } else {
      errors_.Add(ErrorKind::kBadConnection, loc,
                  "a connection is 'block.port -> block.port' or {from: block.port, to: "
                  "[block.port, ...]}, got " + Describe(c.value));
      continue;
    }
    for (const auto& [from_text, to_text] : pairs) {
      Endpoint from, to;
      if (!ParseEndpoint(from_text, &from) || !ParseEndpoint(to_text, &to)) {
        errors_.Add(ErrorKind::kBadConnection, loc,
                    "a connection is 'block.port -> block.port', got '" + from_text + "->" +
                        to_text + "'");
        continue;
      }
      Endpoint src;
      std::vector<Endpoint> dsts;
      bool ok = ResolveOutput(from, prefix, flat, loc, &src);
      ok = ResolveInputs(to, prefix, flat, loc, &dsts) && ok;
      if (!ok) continue;
      for (const Endpoint& d : dsts) flat.wires.push_back({src, d, loc});
    }
  }

  if (exposure) {
    for (const RawEntry& in : raw.inputs) {
      std::vector<std::string> targets;
      if (in.value.IsScalar()) targets.push_back(in.value.Scalar());
      else if (in.value.IsSequence())
        for (const YAML::Node& t : in.value)
          if (t.IsScalar()) targets.push_back(t.Scalar());
      if (targets.empty())
        errors_.Add(ErrorKind::kBadConnection, in.value_loc(),
                    "input '" + in.key + "' must name block.port (or a list of them)");
      for (const std::string& t : targets) {
        Endpoint e;
        if (!ParseEndpoint(t, &e)) {
          errors_.Add(ErrorKind::kBadConnection, in.value_loc(),
                      "input '" + in.key + "' must name block.port, got '" + t + "'");
          continue;
        }
        std::vector<Endpoint> dsts;
        if (ResolveInputs(e, prefix, flat, in.value_loc(), &dsts))
          for (const Endpoint& d : dsts) exposure->inputs[in.key].push_back(d);
      }
    }
    for (const RawEntry& out : raw.outputs) {
      Endpoint e, src;
      if (!out.value.IsScalar() || !ParseEndpoint(out.value.Scalar(), &e)) {
        errors_.Add(ErrorKind::kBadConnection, out.value_loc(),
                    "output '" + out.key + "' must name block.port");
        continue;
      }
      if (ResolveOutput(e, prefix, flat, out.value_loc(), &src)) exposure->outputs[out.key] = src;
    }
  }
  if (scope_out) *scope_out = std::move(scope);
}

// ---------------------------------------------------------------------------
// Overlays and --set.

void ApplyOverlay(const RawDiagram& overlay, RawDiagram& base, DiagnosticList& errors) {
  for (const RawEntry& p : overlay.parameters) {
    auto it = std::find_if(base.parameters.begin(), base.parameters.end(),
                           [&](const RawEntry& e) { return e.key == p.key; });
    if (it != base.parameters.end()) *it = p;
    else base.parameters.push_back(p);
  }
  for (const RawBlock& ob : overlay.blocks) {
    auto it = std::find_if(base.blocks.begin(), base.blocks.end(),
                           [&](const RawBlock& b) { return b.id == ob.id; });
    if (ob.type) {
      if (it != base.blocks.end()) *it = ob;
      else base.blocks.push_back(ob);
      continue;
    }
    if (it == base.blocks.end()) {
      std::vector<std::string> ids;
      for (const RawBlock& b : base.blocks) ids.push_back(b.id);
      std::string close = ClosestName(ob.id, ids);
      errors.Add(ErrorKind::kBadOverride, ob.loc,
                 "the diagram has no block '" + ob.id + "' to override" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; give a 'type:' to add a new block");
      continue;
    }
    for (const RawEntry& p : ob.params) {
      auto pit = std::find_if(it->params.begin(), it->params.end(),
                              [&](const RawEntry& e) { return e.key == p.key; });
      if (pit != it->params.end()) *pit = p;
      else it->params.push_back(p);
    }
  }
  if (overlay.t_end) base.t_end = overlay.t_end;
  if (overlay.solver) base.solver = overlay.solver;
  if (overlay.log) base.log = overlay.log;
  if (overlay.log_dt) base.log_dt = overlay.log_dt;
  for (const RawEntry& c : overlay.connections) base.connections.push_back(c);
}

void ApplySet(const std::string& text, RawDiagram& base, DiagnosticList& errors) {
  const Origin origin{"--set " + text, true};
  const SourceLoc loc{origin.file};
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    errors.Add(ErrorKind::kBadOverride, loc, "expected block.param=value or param=value");
    return;
  }
  std::string path = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    errors.Add(ErrorKind::kBadOverride, loc, "the value is not YAML: " + e.msg);
    return;
  }
  YAML::Node key_node;  // undefined: positions come from the pseudo origin
  size_t dot = path.find('.');
  if (dot == std::string::npos) {
    auto it = std::find_if(base.parameters.begin(), base.parameters.end(),
                           [&](const RawEntry& e) { return e.key == path; });
    if (it == base.parameters.end()) {
      std::vector<std::string> names;
      for (const RawEntry& e : base.parameters) names.push_back(e.key);
      std::string close = ClosestName(path, names);
      errors.Add(ErrorKind::kBadOverride, loc,
                 "the diagram has no parameter '" + path + "'" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)"));
      return;
    }
    *it = RawEntry{path, key_node, value, origin};
    return;
  }
  std::string block = path.substr(0, dot), param = path.substr(dot + 1);
  auto it = std::find_if(base.blocks.begin(), base.blocks.end(),
                         [&](const RawBlock& b) { return b.id == block; });
  if (it == base.blocks.end()) {
    std::vector<std::string> ids;
    for (const RawBlock& b : base.blocks) ids.push_back(b.id);
    std::string close = ClosestName(block, ids);
    errors.Add(ErrorKind::kBadOverride, loc,
               "the diagram has no block '" + block + "'" +
                   (close.empty() ? "" : " (did you mean '" + close + "'?)"));
    return;
  }
  RawEntry entry{param, key_node, value, origin};
  if (param == "type") {
    it->type = entry;
    return;
  }
  const bool subsystem = it->type && it->type->value.IsScalar() &&
                         it->type->value.Scalar() == "subsystem";
  if (subsystem && param != "file" && param != "parameters") {
    // "roll.k=3" sets the subsystem's parameter k.
    auto pit = std::find_if(it->params.begin(), it->params.end(),
                            [](const RawEntry& e) { return e.key == "parameters"; });
    YAML::Node params = YAML::Node(YAML::NodeType::Map);
    if (pit != it->params.end() && pit->value.IsMap()) params = YAML::Clone(pit->value);
    params[param] = value;
    RawEntry p{"parameters", key_node, params, origin};
    if (pit != it->params.end()) *pit = p;
    else it->params.push_back(p);
    return;
  }
  auto pit = std::find_if(it->params.begin(), it->params.end(),
                          [&](const RawEntry& e) { return e.key == param; });
  if (pit != it->params.end()) *pit = entry;
  else it->params.push_back(entry);
}

// ---------------------------------------------------------------------------
// Diagram-level settings.

void ParseSolver(const RawEntry& e, SimulationOptions& options, const Scope& scope,
                 DiagnosticList& errors) {
  if (!e.value.IsMap()) {
    errors.Add(ErrorKind::kBadValue, e.value_loc(),
               "solver: must be a map such as {type: cvode, method: bdf, rtol: 1e-6}");
    return;
  }
  SolverConfig& s = options.solver;
  const std::vector<std::string> keys = {"type", "method", "iteration", "rtol", "atol",
                                         "max_step", "max_num_steps", "h", "restart"};
  auto number = [&](const RawEntry& p, double* out, bool positive, const std::string& unit) {
    ParamValue v;
    if (!NodeToValue(p.value, p.origin, unit, scope, "solver " + p.key, &v, errors)) return;
    if (v.shape == ParamValue::Shape::kString || v.size() != 1) {
      errors.Add(ErrorKind::kBadValue, p.value_loc(), "solver " + p.key + ": expected a number");
      return;
    }
    double d = v.data[0];
    if (!std::isfinite(d) || (positive ? d <= 0.0 : d < 0.0)) {
      errors.Add(ErrorKind::kOutOfRange, p.value_loc(),
                 "solver " + p.key + ": must be " + (positive ? "> 0" : ">= 0"));
      return;
    }
    *out = d;
  };
  auto choice = [&](const RawEntry& p, const std::vector<std::string>& allowed) -> std::string {
    std::string v = p.value.IsScalar() ? p.value.Scalar() : "";
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    errors.Add(ErrorKind::kBadValue, p.value_loc(),
               "solver " + p.key + ": expected one of " + list + ", got " + Describe(p.value));
    return "";
  };
  for (const RawEntry& p : MapEntries(e.value, e.origin, "solver", errors)) {
    if (p.key == "type") {
      std::string t = choice(p, {"cvode", "ode4"});
      if (t == "ode4") s.type = SolverConfig::Type::kOde4;
      else if (t == "cvode") s.type = SolverConfig::Type::kCvode;
    } else if (p.key == "method") {
      std::string m = choice(p, {"bdf", "adams"});
      if (m == "adams") s.method = SolverConfig::Method::kAdams;
      else if (m == "bdf") s.method = SolverConfig::Method::kBdf;
    } else if (p.key == "iteration") {
      std::string m = choice(p, {"newton", "fixed_point"});
      if (m == "fixed_point") s.iteration = SolverConfig::Iteration::kFixedPoint;
      else if (m == "newton") s.iteration = SolverConfig::Iteration::kNewton;
    } else if (p.key == "restart") {
      std::string m = choice(p, {"on_change", "always"});
      if (m == "always") s.restart = SolverConfig::Restart::kAlways;
      else if (m == "on_change") s.restart = SolverConfig::Restart::kOnChange;
    } else if (p.key == "rtol") number(p, &s.rtol, true, "");
    else if (p.key == "atol") number(p, &s.atol, true, "any");
    else if (p.key == "max_step") number(p, &s.max_step, false, "s");
    else if (p.key == "h") number(p, &s.h, true, "s");
    else if (p.key == "max_num_steps") {
      double d = static_cast<double>(s.max_num_steps);
      number(p, &d, true, "");
      s.max_num_steps = static_cast<long>(d);
    } else {
      std::string close = ClosestName(p.key, keys);
      errors.Add(ErrorKind::kUnknownKey, p.loc(),
                 "unknown solver option '" + p.key + "'" +
                     (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                     "; options: type, method, iteration, rtol, atol, max_step, max_num_steps, h, "
                     "restart");
    }
  }
}

double TimeValue(const RawEntry& e, const Scope& scope, const std::string& what, bool allow_zero,
                 DiagnosticList& errors, double fallback) {
  ParamValue v;
  if (!NodeToValue(e.value, e.origin, "s", scope, what, &v, errors)) return fallback;
  if (v.shape == ParamValue::Shape::kString || v.size() != 1) {
    errors.Add(ErrorKind::kBadValue, e.value_loc(), what + ": expected a time in s");
    return fallback;
  }
  double d = v.data[0];
  if (!std::isfinite(d) || d < 0.0 || (!allow_zero && d == 0.0)) {
    errors.Add(ErrorKind::kOutOfRange, e.value_loc(),
               what + ": must be a finite time " + (allow_zero ? ">= 0" : "> 0") + ", got " +
                   std::to_string(d));
    return fallback;
  }
  return d;
}

// ---------------------------------------------------------------------------
// Width inference and construction.

int VectorWidth(const FlatBlock& fb) {
  int w = 0;
  for (const ParamSpec& spec : fb.type->descriptor.params) {
    // Per-channel values, and a matrix parameter written as one list (a
    // gain's k = [1, 2, 3]), give the width.
    if (spec.type != ParamType::kChannels && spec.type != ParamType::kMatrix) continue;
    auto it = fb.values.find(spec.name);
    if (it == fb.values.end()) continue;
    if (spec.type == ParamType::kMatrix && it->second.shape != ParamValue::Shape::kVector) continue;
    if (it->second.size() > 1)
      w = std::max(w, static_cast<int>(it->second.size()));
  }
  return w;
}

LoadedDiagram LoadFromRaw(RawDiagram raw, const BlockRegistry& registry, const LoadOptions& options,
                          DiagnosticList& errors, const std::string& file) {
  // Overlays.
  for (const std::string& path : options.overlay_files) {
    YAML::Node root;
    if (!ReadYaml(path, options.max_file_bytes, SourceLoc{}, ErrorKind::kIncludeMissing, &root,
                  errors))
      continue;
    RawDiagram overlay;
    if (ParseRaw(root, Origin{path}, fs::path(path).parent_path().string(), &overlay, errors, true))
      ApplyOverlay(overlay, raw, errors);
  }
  for (const std::string& s : options.sets) ApplySet(s, raw, errors);

  // Elaborate.
  Flat flat;
  Scope scope;
  std::vector<std::string> stack;
  {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(file, ec);
    stack.push_back(ec ? file : canonical.string());
  }
  Elaborator elaborator(registry, options, errors);
  elaborator.Run(raw, "", {}, stack, flat, nullptr, &scope);

  LoadedDiagram out;
  out.file = file;
  if (raw.name && raw.name->value.IsScalar()) out.name = raw.name->value.Scalar();
  if (raw.description && raw.description->value.IsScalar())
    out.description = raw.description->value.Scalar();

  // Settings.
  SimulationOptions& sim = out.options;
  if (raw.t_end) sim.t_end = TimeValue(*raw.t_end, scope, "t_end", false, errors, sim.t_end);
  if (options.t_end) {
    if (!(std::isfinite(*options.t_end) && *options.t_end > 0.0))
      errors.Add(ErrorKind::kOutOfRange, SourceLoc{"--t-end"}, "t_end must be a finite time > 0");
    else sim.t_end = *options.t_end;
  }
  if (raw.solver) ParseSolver(*raw.solver, sim, scope, errors);
  if (raw.log_dt) sim.log_dt = TimeValue(*raw.log_dt, scope, "log_dt", false, errors, 0.0);
  std::vector<std::pair<std::string, SourceLoc>> log_names;
  if (raw.log) {
    YAML::Node list = raw.log->value;
    if (list.IsMap()) {
      for (const RawEntry& p : MapEntries(list, raw.log->origin, "log", errors)) {
        if (p.key == "signals") list = p.value;
        else if (p.key == "log_dt") sim.log_dt = TimeValue(p, scope, "log_dt", false, errors, 0.0);
        else
          errors.Add(ErrorKind::kUnknownKey, p.loc(),
                     "unknown key '" + p.key + "' in log: (expected signals and log_dt)");
      }
      if (list.IsMap()) list = YAML::Node();
    }
    if (list.IsSequence()) {
      for (const YAML::Node& s : list) {
        if (s.IsScalar()) log_names.push_back({s.Scalar(), LocOf(s, raw.log->origin)});
        else errors.Add(ErrorKind::kBadValue, LocOf(s, raw.log->origin), "a logged signal is block.port");
      }
    } else if (list.IsScalar()) {
      log_names.push_back({list.Scalar(), raw.log->value_loc()});
    } else if (list.IsDefined() && !list.IsNull()) {
      errors.Add(ErrorKind::kBadValue, raw.log->value_loc(),
                 "log: must be a list of block.port, or {signals: [...], log_dt: T}");
    }
  }

  // Widths and construction, in passes: a block that takes its width from
  // its input waits for the block that drives it.
  std::map<std::string, const FlatWire*> driver_of;  // "block.port" of an input
  for (const FlatWire& w : flat.wires) driver_of.emplace(w.to.block + "." + w.to.port, &w);
  std::map<std::string, std::vector<const FlatWire*>> wires_into;
  for (const FlatWire& w : flat.wires) wires_into[w.to.block].push_back(&w);

  std::map<std::string, std::unique_ptr<blockflow::Block>> built;
  std::set<std::string> failed;
  std::vector<FlatBlock*> pending;
  for (FlatBlock& fb : flat.blocks) {
    const BlockDescriptor& d = fb.type->descriptor;
    if (d.width_rule == WidthRule::kNone) {
      fb.width = 1;
    } else if (fb.values.count("width")) {
      fb.width = static_cast<int>(fb.values["width"].data[0]);
    } else if (int w = VectorWidth(fb); w > 0) {
      fb.width = w;
    } else if (d.width_rule == WidthRule::kChannels) {
      fb.width = 1;
    } else {
      fb.infer = true;
    }
    pending.push_back(&fb);
  }
  auto construct = [&](FlatBlock& fb) {
    try {
      BlockArgs args(fb.id, &fb.type->descriptor, fb.width, fb.values, fb.loc);
      std::unique_ptr<blockflow::Block> b = fb.type->factory(args);
      if (b->name() != fb.id)
        throw std::logic_error("factory of '" + fb.type->descriptor.type + "' named its block '" +
                               b->name() + "'");
      built[fb.id] = std::move(b);
    } catch (const InputError& e) {
      errors.Append(e);
      failed.insert(fb.id);
    } catch (const std::invalid_argument& e) {
      errors.Add(ErrorKind::kBadValue, fb.loc, "block '" + fb.id + "': " + e.what());
      failed.insert(fb.id);
    }
  };
  std::set<std::string> pending_ids;
  for (const FlatBlock* fb : pending) pending_ids.insert(fb->id);
  // When every remaining block waits on another (a loop of blocks that all
  // take their width from their input), the first one is scalar, as in
  // Simulink, and the rest follow from it.
  bool progress = true, stuck = false;
  while (!pending.empty()) {
    if (!progress) stuck = true;
    progress = false;
    std::vector<FlatBlock*> still;
    for (FlatBlock* fb : pending) {
      if (fb->infer) {
        int w = 0;
        bool waiting = false;
        for (const FlatWire* wire : wires_into[fb->id]) {
          auto src = built.find(wire->from.block);
          if (src == built.end()) {
            if (pending_ids.count(wire->from.block)) waiting = true;
            continue;
          }
          int port = src->second->FindOutput(wire->from.port);
          if (port >= 0) {
            w = src->second->output(port).width;
            break;
          }
        }
        if (w == 0 && waiting && !stuck) {
          still.push_back(fb);
          continue;
        }
        stuck = false;
        fb->width = w > 0 ? w : 1;
        fb->infer = false;
      }
      construct(*fb);
      pending_ids.erase(fb->id);
      progress = true;
    }
    pending.swap(still);
  }

  // Build.
  DiagramBuilder builder;
  std::map<std::string, SourceLoc> locs;
  for (FlatBlock& fb : flat.blocks) {
    auto it = built.find(fb.id);
    if (it != built.end()) builder.AddBlock(std::move(it->second), fb.loc);
  }
  for (const FlatWire& w : flat.wires) {
    const bool from_missing = !builder.FindBlock(w.from.block);
    const bool to_missing = !builder.FindBlock(w.to.block);
    // A wire to a block that was declared but could not be made has
    // already been reported through that block.
    if ((from_missing && flat.declared.count(w.from.block)) ||
        (to_missing && flat.declared.count(w.to.block))) {
      // Still check the port names on the end that exists.
      auto check = [&](const Endpoint& e, bool input) {
        const blockflow::Block* b = builder.FindBlock(e.block);
        if (!b || (input ? b->FindInput(e.port) : b->FindOutput(e.port)) >= 0) return;
        std::vector<std::string> ports;
        int n = input ? b->num_inputs() : b->num_outputs();
        for (int i = 0; i < n; ++i) ports.push_back(input ? b->input(i).name : b->output(i).name);
        std::string close = ClosestName(e.port, ports);
        std::string list;
        for (const std::string& p : ports) list += (list.empty() ? "" : ", ") + p;
        errors.Add(ErrorKind::kUnknownPort, w.loc,
                   "block '" + e.block + "' (" + b->type_name() + ") has no " +
                       (input ? "input '" : "output '") + e.port + "'" +
                       (close.empty() ? "" : " (did you mean '" + close + "'?)") + "; its " +
                       (input ? "inputs" : "outputs") + " are: " + (list.empty() ? "none" : list));
      };
      check(w.from, false);
      check(w.to, true);
      continue;
    }
    builder.Connect(w.from.block, w.from.port, w.to.block, w.to.port, w.loc);
  }
  const bool complete = failed.empty() && errors.empty();
  try {
    out.diagram = builder.Build();
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) {
      // Unconnected inputs of an incomplete diagram are noise.
      if (!complete && d.kind == ErrorKind::kNotDriven) continue;
      errors.Add(d.kind, d.loc, d.message);
    }
  }

  // Logged signals.
  if (out.diagram) {
    for (const auto& [name, loc] : log_names) {
      Endpoint e;
      if (!ParseEndpoint(name, &e)) {
        errors.Add(ErrorKind::kBadValue, loc, "a logged signal is block.port, got '" + name + "'");
        continue;
      }
      auto sub = flat.subsystems.find(e.block);
      if (sub != flat.subsystems.end()) {
        auto it = sub->second.outputs.find(e.port);
        if (it == sub->second.outputs.end()) {
          errors.Add(ErrorKind::kUnknownPort, loc, "subsystem '" + e.block + "' has no output '" + e.port + "'");
          continue;
        }
        e = it->second;
      }
      int b = out.diagram->FindBlock(e.block);
      if (b < 0 && flat.declared.count(e.block)) continue;  // reported with the block
      if (b < 0) {
        std::vector<std::string> ids;
        for (int i = 0; i < out.diagram->num_blocks(); ++i) ids.push_back(out.diagram->block(i).name());
        std::string close = ClosestName(e.block, ids);
        errors.Add(ErrorKind::kUnknownBlock, loc,
                   "cannot log '" + name + "': no block '" + e.block + "'" +
                       (close.empty() ? "" : " (did you mean '" + close + "'?)"));
        continue;
      }
      const blockflow::Block& blk = out.diagram->block(b);
      int p = blk.FindOutput(e.port);
      if (p < 0) {
        std::vector<std::string> ports;
        for (int i = 0; i < blk.num_outputs(); ++i) ports.push_back(blk.output(i).name);
        std::string close = ClosestName(e.port, ports);
        errors.Add(ErrorKind::kUnknownPort, loc,
                   "cannot log '" + name + "': block '" + e.block + "' (" + blk.type_name() +
                       ") has no output '" + e.port + "'" +
                       (close.empty() ? "" : " (did you mean '" + close + "'?)"));
        continue;
      }
      out.log_signals.push_back({b, p});
    }
  }
  try {
    sim.Validate();
  } catch (const std::invalid_argument& e) {
    errors.Add(ErrorKind::kOutOfRange, raw.root_loc, e.what());
  }
  errors.ThrowIfAny();
  return out;
}

LoadedDiagram LoadRoot(const YAML::Node& root, const std::string& file, const std::string& dir,
                       const BlockRegistry& registry, const LoadOptions& options,
                       DiagnosticList& errors) {
  RawDiagram raw;
  ParseRaw(root, Origin{file}, dir, &raw, errors, false);
  return LoadFromRaw(std::move(raw), registry, options, errors, file);
}
}  // namespace

LoadedDiagram LoadDiagram(const std::string& path, const BlockRegistry& registry,
                          const LoadOptions& options) {
  DiagnosticList errors;
  YAML::Node root;
  if (!ReadYaml(path, options.max_file_bytes, SourceLoc{}, ErrorKind::kIncludeMissing, &root, errors))
    errors.ThrowIfAny();
  return LoadRoot(root, path, fs::path(path).parent_path().string(), registry, options, errors);
}

LoadedDiagram LoadDiagramFromString(const std::string& yaml, const std::string& file,
                                    const BlockRegistry& registry, const LoadOptions& options) {
  DiagnosticList errors;
  YAML::Node root;
  if (!ParseYamlText(yaml, file, &root, errors)) errors.ThrowIfAny();
  return LoadRoot(root, file, fs::path(file).parent_path().string(), registry, options, errors);
}

}  // namespace blockflow
