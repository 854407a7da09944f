#include "blockflow/engine/load/loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "blockflow/engine/conditional.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/load/expression.h"
#include "blockflow/engine/integers.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/load/raw.h"
#include "blockflow/engine/load/solver.h"
#include "blockflow/engine/load/values.h"
#include "blockflow/engine/plugin.h"
#include "blockflow/engine/rate_crossings.h"
#include "blockflow/engine/units.h"

namespace blockflow {

namespace {

namespace fs = std::filesystem;
using namespace loader_internal;


// ---------------------------------------------------------------------------
// Elaboration: raw tree -> flat list of blocks and wires.

struct FlatBlock {
  std::string id;
  const BlockType* type = nullptr;
  std::map<std::string, ParamValue> values;
  SourceLoc loc;
  int width = 0;       // 0 until known
  bool infer = false;  // width comes from the driving signal
  int group = -1;      // the conditional subsystem it lies in (Flat::groups)
  // The parameters of the diagram level that holds the block (in
  // Flat::scopes), for BlockArgs::diagram_parameters.
  const Scope* scope = nullptr;
};

// A conditional subsystem instance (an enabled_subsystem or a
// triggered_subsystem), and where it is written.
struct FlatGroup {
  BlockGroup group;
  SourceLoc loc;
  std::string id;  // the instance's flat id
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
  // Where each exposed port is mapped, in the subsystem's file.
  std::map<std::string, SourceLoc> input_locs, output_locs;
  SourceLoc loc;
  std::string file;  // the subsystem's file, as the diagram names it
};

struct Flat {
  std::vector<FlatBlock> blocks;
  std::vector<FlatWire> wires;
  std::set<std::string> declared;  // every block id, including failed ones
  std::map<std::string, Exposure> subsystems;  // by flat instance id
  std::vector<FlatGroup> groups;  // a parent before the groups inside it
  // Each level's parameters, one per file instance; a deque, so that the
  // blocks' pointers into it stay valid as it grows.
  std::deque<Scope> scopes;
};

// Whether `text` holds `word` as a whole name (not inside a longer one).
bool NamesWord(const std::string& text, const std::string& word) {
  auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = text.find(word); !word.empty() && at != std::string::npos; at = text.find(word, at + 1))
    if ((at == 0 || !part(text[at - 1])) && (at + word.size() == text.size() || !part(text[at + word.size()])))
      return true;
  return false;
}

// The kinds of subsystem block: a plain one, and the two conditional ones
// (docs/format.md, "Enabled and triggered subsystems").
bool IsSubsystemType(const std::string& type) {
  return type == "subsystem" || type == "enabled_subsystem" || type == "triggered_subsystem";
}

// The blocks a conditional subsystem adds (engine/conditional.h): types of
// the loader's own, which no diagram can name.
const BlockType& EnablePortType() {
  static const BlockType type{EnablePort::Describe(), &EnablePort::Make, ""};
  return type;
}
const BlockType& TriggerPortType() {
  static const BlockType type{TriggerPort::Describe(), &TriggerPort::Make, ""};
  return type;
}
const BlockType& OutportGateType() {
  static const BlockType type{OutportGate::Describe(), &OutportGate::Make, ""};
  return type;
}

// "block.port", with spaces around it (a connection's halves); no index:
// a wire connects whole ports.
bool ParseEndpoint(const std::string& text, Endpoint* e) {
  std::string s = text;
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  const std::optional<SignalRef> ref = ParseSignalRef(s);
  if (!ref || ref->index >= 0) return false;
  e->block = ref->block;
  e->port = ref->port;
  return true;
}

bool ValidId(const std::string& id) {
  if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_')) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// Where a subsystem block's file is: its path as shown in messages, and
// the key that identifies it (canonical when it can be).
struct IncludePath {
  std::string shown, key;
};

// Returns nullptr when the block is not a subsystem with a file.
const RawEntry* SubsystemFile(const RawBlock& rb) {
  if (!rb.type || !rb.type->value.IsScalar() || !IsSubsystemType(rb.type->value.Scalar())) return nullptr;
  for (const RawEntry& p : rb.params)
    if (p.key == "file") return p.value.IsScalar() ? &p : nullptr;
  return nullptr;
}

IncludePath ResolveInclude(const RawEntry& file, const std::string& dir) {
  fs::path path = fs::path(file.value.Scalar());
  if (path.is_relative()) path = fs::path(dir) / path;
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  return {path.lexically_normal().string(), ec ? path.string() : canonical.string()};
}

// Counts, on the files alone, how many blocks a diagram holds once its
// subsystems are expanded, and how deep they nest: each file is read and
// parsed once (its parsed tree is kept for the elaboration), and the
// count of a file is remembered, so that a file used a million times costs
// one addition per use. Problems of reading a file are left to the
// elaboration, which reports them where the file is named.
class IncludeCensus {
 public:
  IncludeCensus(const LoadOptions& options, DiagnosticList& errors)
      : options_(options), errors_(errors) {}

  // The size of a diagram level: its blocks once expanded (saturating at
  // SIZE_MAX) and how many levels of subsystems lie under it.
  struct Size {
    size_t blocks = 0;
    int height = 0;
  };

  // Counts `raw`, which lies at depth stack.size(), reporting a nesting
  // deeper than allowed.
  Size Count(const RawDiagram& raw, std::vector<std::string>& stack) {
    Size total;
    for (const RawBlock& rb : raw.blocks) {
      const RawEntry* file = SubsystemFile(rb);
      Size n{1, 0};
      if (file) {
        n = CountFile(*file, raw.dir, stack);
        ++n.height;
      }
      total.blocks = total.blocks > SIZE_MAX - n.blocks ? SIZE_MAX : total.blocks + n.blocks;
      total.height = std::max(total.height, n.height);
    }
    return total;
  }

  // The parsed tree of an included file that was read without problems.
  const YAML::Node* Root(const std::string& key) const {
    auto it = roots_.find(key);
    return it == roots_.end() ? nullptr : &it->second;
  }

  bool too_deep() const { return too_deep_; }

 private:
  Size CountFile(const RawEntry& file, const std::string& dir, std::vector<std::string>& stack) {
    const IncludePath path = ResolveInclude(file, dir);
    if (std::find(stack.begin(), stack.end(), path.key) != stack.end()) return {};  // a cycle: reported later
    // The included file is subsystem level `level` (the diagram is level 0).
    const int level = static_cast<int>(stack.size());
    auto known = sizes_.find(path.key);
    if (known == sizes_.end() && level <= options_.max_subsystem_depth) {
      DiagnosticList ignored;  // reported by the elaboration, where the file is used
      YAML::Node root;
      RawDiagram sub;
      Size n;
      if (ReadYaml(path.shown, options_.max_file_bytes, file.value_loc(), ErrorKind::kIncludeMissing,
                   &root, ignored) &&
          ParseRaw(root, Origin{path.shown}, fs::path(path.shown).parent_path().string(), &sub, ignored,
                   false)) {
        roots_[path.key] = root;
        stack.push_back(path.key);
        n = Count(sub, stack);
        stack.pop_back();
      }
      known = sizes_.emplace(path.key, n).first;
    }
    if (known == sizes_.end() || level + known->second.height > options_.max_subsystem_depth) {
      if (!too_deep_)
        errors_.Add(ErrorKind::kIncludeDepth, file.value_loc(),
                    "subsystems nest more than " + std::to_string(options_.max_subsystem_depth) +
                        " deep from here (a file that includes a file ...)");
      too_deep_ = true;
      return {};
    }
    return known->second;
  }

  const LoadOptions& options_;
  DiagnosticList& errors_;
  std::map<std::string, Size> sizes_;
  std::map<std::string, YAML::Node> roots_;
  bool too_deep_ = false;
};

// Which values of an elaboration depend on some of the diagram's own
// parameters (ParameterDeriver): each expression's names are recorded
// (Scope::RecordUses), and a value that uses a traced one is traced in its
// turn, through the diagram's parameters and a subsystem's parameters: into
// the parameters of its file.
struct Trace {
  std::set<std::string> names;  // the diagram's parameters traced
  std::vector<std::pair<std::string, std::string>> reached;  // (flat block id, parameter)
  std::set<std::string> top;  // the diagram's parameters that depend on them
};

class Elaborator {
 public:
  Elaborator(const BlockRegistry& registry, const LoadOptions& options, const IncludeCensus& census,
             DiagnosticList& errors, Trace* trace = nullptr)
      : registry_(registry), options_(options), census_(census), errors_(errors), trace_(trace) {}

  // Elaborates `raw` into `flat`, with ids prefixed by `prefix` and
  // parameters overridden by `overrides`. `stack` holds the files being
  // included, for cycle detection.
  // `traced`: the names of this level's parameters that are traced (at
  // the top, the trace's names; in a subsystem, those whose value the
  // parent computes from traced values).
  void Run(const RawDiagram& raw, const std::string& prefix,
           const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
           std::vector<std::string>& stack, Flat& flat, Exposure* exposure, Scope* scope_out,
           const std::set<std::string>& traced = {});

 private:
  void Parameters(const RawDiagram& raw,
                  const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
                  Scope& scope, std::set<std::string>& traced);
  // Evaluate, recording whether the value uses a traced name of this level.
  bool EvaluateTraced(const RawEntry& p, const std::string& unit, const Scope& scope,
                      const std::string& what, ParamValue* out, bool* traced);
  void Block(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
             const Scope& scope, std::vector<std::string>& stack, Flat& flat);
  void Subsystem(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
                 const Scope& scope, std::vector<std::string>& stack, Flat& flat);
  // A conditional subsystem's settings (states_when_enabling, trigger, ...),
  // by key, checked; and, around the expansion of its file, its group and
  // control block (before) and the gates of its outputs (after).
  std::map<std::string, ParamValue> ConditionalSettings(const RawBlock& rb, const std::string& kind,
                                                        const std::vector<const RawEntry*>& entries,
                                                        const Scope& scope);
  std::string BeginConditional(const RawBlock& rb, const std::string& kind, const std::string& flat_id,
                               const std::map<std::string, ParamValue>& settings, Flat& flat);
  void EndConditional(const RawBlock& rb, const std::string& kind, const std::string& flat_id,
                      const std::string& control, const std::map<std::string, ParamValue>& settings,
                      Exposure& exposure, Flat& flat);
  // The connections of one level: each "block.port -> block.port" (or
  // {from:, to: [...]}) names ports in this level's scope, through the
  // ports its subsystem instances expose, and becomes flat wires.
  void Connections(const RawDiagram& raw, const std::string& prefix, Flat& flat);
  // What a subsystem's file exposes (inputs:, outputs:), in flat names.
  void Expose(const RawDiagram& raw, const std::string& prefix, const Flat& flat, Exposure& exposure);
  // Resolves a connection endpoint in the scope of one diagram level.
  bool ResolveOutput(const Endpoint& e, const std::string& prefix, const Flat& flat,
                     const SourceLoc& loc, Endpoint* out);
  bool ResolveInputs(const Endpoint& e, const std::string& prefix, const Flat& flat,
                     const SourceLoc& loc, std::vector<Endpoint>* out);
  // NodeToValue, counting towards options_.max_numbers the numbers the node
  // holds (before it is read) and those an expression stands for. Once
  // there are too many, it reports it once for the whole diagram and reads
  // no more values.
  bool Evaluate(const RawEntry& p, const std::string& unit, const Scope& scope,
                const std::string& what, ParamValue* out);
  bool Count(size_t numbers, const SourceLoc& loc);

  const BlockRegistry& registry_;
  const LoadOptions& options_;
  int current_group_ = -1;  // the conditional subsystem being expanded (Flat::groups), or -1
  const IncludeCensus& census_;
  DiagnosticList& errors_;
  Trace* trace_;
  const std::set<std::string>* level_traced_ = nullptr;  // this level's traced names
  size_t numbers_ = 0;
  bool too_many_numbers_ = false;
};

bool Elaborator::EvaluateTraced(const RawEntry& p, const std::string& unit, const Scope& scope,
                                const std::string& what, ParamValue* out, bool* traced) {
  *traced = false;
  if (!trace_ || !level_traced_) return Evaluate(p, unit, scope, what, out);
  std::set<std::string> used;
  scope.RecordUses(&used);
  const bool ok = Evaluate(p, unit, scope, what, out);
  scope.RecordUses(nullptr);
  for (const std::string& name : used) *traced = *traced || level_traced_->count(name) > 0;
  return ok;
}

bool Elaborator::Evaluate(const RawEntry& p, const std::string& unit, const Scope& scope,
                          const std::string& what, ParamValue* out) {
  const YAML::Node& node = p.value;
  size_t numbers = 1;
  if (node.IsSequence() && node.size() > 0)
    numbers = node[0].IsSequence() ? node.size() * node[0].size() : node.size();
  // NodeToValue refuses a value beyond kMaxValueNumbers before reading it.
  if ((numbers <= kMaxValueNumbers && !Count(numbers, p.value_loc())) ||
      !NodeToValue(node, p.origin, unit, scope, what, out, errors_))
    return false;
  // An expression ("= b", "= 2*b") can stand for many numbers.
  return out->size() <= numbers || Count(out->size() - numbers, p.value_loc());
}

bool Elaborator::Count(size_t numbers, const SourceLoc& loc) {
  if (too_many_numbers_) return false;
  numbers_ += numbers;
  if (numbers_ <= options_.max_numbers) return true;
  too_many_numbers_ = true;
  errors_.Add(ErrorKind::kFileTooLarge, loc,
              "the diagram's values hold more than " + std::to_string(options_.max_numbers) +
                  " numbers in all (YAML aliases repeat a list wherever they are used)");
  return false;
}

void Elaborator::Parameters(const RawDiagram& raw,
                            const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
                            Scope& scope, std::set<std::string>& traced) {
  std::set<std::string> known;
  level_traced_ = &traced;
  for (const RawEntry& p : raw.parameters) {
    known.insert(p.key);
    auto o = overrides.find(p.key);
    if (o != overrides.end()) {
      scope.Set(p.key, o->second.first);
      continue;
    }
    ParamValue v;
    bool uses_traced = false;
    const bool ok = EvaluateTraced(p, "any", scope, "parameter '" + p.key + "'", &v, &uses_traced);
    if (uses_traced) traced.insert(p.key);
    if (!ok) continue;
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
    errors_.Add(ErrorKind::kUnknownParameter, value.second,
                "'" + name + "' is not a parameter of " + raw.origin.file +
                    DidYouMean(name, names));
  }
}

void Elaborator::Subsystem(const RawBlock& rb, const RawDiagram& raw, const std::string& prefix,
                           const Scope& scope, std::vector<std::string>& stack, Flat& flat) {
  const std::string flat_id = prefix + rb.id;
  // Declared even if it cannot be included, so that the wires to it are not
  // reported again as wires to a block that does not exist.
  flat.declared.insert(flat_id);
  const std::string kind = rb.type->value.Scalar();
  const RawEntry* file = nullptr;
  const RawEntry* params = nullptr;
  std::vector<const RawEntry*> setting_entries;
  for (const RawEntry& p : rb.params) {
    if (p.key == "file") file = &p;
    else if (p.key == "parameters") params = &p;
    else setting_entries.push_back(&p);
  }
  const std::map<std::string, ParamValue> settings = ConditionalSettings(rb, kind, setting_entries, scope);
  if (!file || !file->value.IsScalar()) {
    errors_.Add(ErrorKind::kMissingParameter, file ? file->value_loc() : rb.loc,
                "subsystem '" + rb.id + "' needs 'file: other.yaml'");
    return;
  }
  const IncludePath include = ResolveInclude(*file, raw.dir);
  const std::string& key = include.key;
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
  std::set<std::string> traced;  // the file's parameters given traced values
  if (params && !params->value.IsNull()) {
    if (!params->value.IsMap()) {
      errors_.Add(ErrorKind::kBadValue, params->value_loc(),
                  "subsystem '" + rb.id + "': parameters: must be a map of name: value");
    } else {
      for (const RawEntry& p : MapEntries(params->value, params->origin, "parameters", errors_)) {
        ParamValue v;
        bool uses_traced = false;
        if (EvaluateTraced(p, "any", scope, "subsystem '" + rb.id + "', parameter '" + p.key + "'", &v,
                           &uses_traced))
          overrides[p.key] = {std::move(v), p.loc()};
        if (uses_traced) traced.insert(p.key);
      }
    }
  }
  YAML::Node root;
  const std::string& shown = include.shown;
  // Read once, by the census; a file it could not read is read again here,
  // so that its problem is reported where this instance names it.
  if (const YAML::Node* known = census_.Root(key)) {
    root = *known;
  } else if (!ReadYaml(shown, options_.max_file_bytes, file->value_loc(), ErrorKind::kIncludeMissing,
                       &root, errors_)) {
    return;
  }
  RawDiagram sub;
  if (!ParseRaw(root, Origin{shown}, fs::path(shown).parent_path().string(), &sub, errors_, false)) return;
  if (!sub.plugins.empty())
    errors_.Add(ErrorKind::kPlugin, sub.plugins.front().loc,
                "a subsystem file cannot load plugins: name them under plugins: in the diagram "
                "that uses it (or pass --plugin)");
  stack.push_back(key);
  Exposure exposure;
  exposure.loc = rb.loc;
  exposure.file = shown;
  const int outer_group = current_group_;
  const bool conditional = kind != "subsystem";
  const std::string control = conditional ? BeginConditional(rb, kind, flat_id, settings, flat) : "";
  Run(sub, flat_id + "/", overrides, stack, flat, &exposure, nullptr, traced);
  current_group_ = outer_group;
  if (conditional) EndConditional(rb, kind, flat_id, control, settings, exposure, flat);
  stack.pop_back();
  flat.subsystems[flat_id] = std::move(exposure);
}

std::map<std::string, ParamValue> Elaborator::ConditionalSettings(const RawBlock& rb, const std::string& kind,
                                                                  const std::vector<const RawEntry*>& entries,
                                                                  const Scope& scope) {
  // Each setting with its choices (none: a value of any unit), and its default.
  struct Setting {
    std::string key;
    std::vector<std::string> choices;
    std::string default_value;
  };
  std::vector<Setting> known;
  if (kind == "enabled_subsystem")
    known = {{"states_when_enabling", {"held", "reset"}, "held"},
             {"outputs_when_disabled", {"held", "reset"}, "held"},
             {"initial_output", {}, ""}};
  else if (kind == "triggered_subsystem")
    known = {{"trigger", {"rising", "falling", "either"}, "rising"}, {"initial_output", {}, ""}};
  std::vector<std::string> keys{"file", "parameters"};
  for (const Setting& k : known) keys.push_back(k.key);
  std::map<std::string, ParamValue> out;
  for (const RawEntry* p : entries) {
    auto k = std::find_if(known.begin(), known.end(), [&](const Setting& s) { return s.key == p->key; });
    if (k == known.end()) {
      errors_.Add(ErrorKind::kUnknownParameter, p->loc(),
                  "subsystem '" + rb.id + "' (" + kind + ") has no parameter '" + p->key + "'" +
                      DidYouMean(p->key, keys) + "; it takes " + JoinNames(keys));
      continue;
    }
    const std::string what = "subsystem '" + rb.id + "', " + p->key;
    ParamValue v;
    bool traced = false;
    if (!EvaluateTraced(*p, "any", scope, what, &v, &traced)) continue;
    // A study that varies a parameter the initial output uses sets the
    // gates' initial_output (EndConditional).
    if (traced) out["(traced) " + p->key] = ParamValue::Scalar(1.0);
    const bool is_text = v.shape == ParamValue::Shape::kString;
    if (!k->choices.empty() &&
        (!is_text || std::find(k->choices.begin(), k->choices.end(), v.text) == k->choices.end())) {
      errors_.Add(ErrorKind::kBadValue, p->value_loc(),
                  what + ": expected one of " + JoinNames(k->choices) + ", got '" + (is_text ? v.text : "a number") +
                      "'" + (is_text ? DidYouMean(v.text, k->choices) : ""));
      continue;
    }
    if (k->choices.empty() && (is_text || v.shape == ParamValue::Shape::kMatrix)) {
      errors_.Add(ErrorKind::kBadValue, p->value_loc(), what + ": expected a number or a list of numbers");
      continue;
    }
    out[p->key] = std::move(v);
  }
  for (const Setting& k : known)
    if (!out.count(k.key))
      out[k.key] = k.choices.empty() ? ParamValue::Scalar(0.0, rb.loc) : ParamValue::String(k.default_value, rb.loc);
  return out;
}

std::string Elaborator::BeginConditional(const RawBlock& rb, const std::string& kind, const std::string& flat_id,
                                         const std::map<std::string, ParamValue>& settings, Flat& flat) {
  const bool enabled = kind == "enabled_subsystem";
  // The control block lies beside the subsystem, in the group around it; a
  // name with parentheses is no block id, so it cannot clash with one.
  FlatBlock control;
  control.id = flat_id + (enabled ? "/(enable)" : "/(trigger)");
  control.type = enabled ? &EnablePortType() : &TriggerPortType();
  control.loc = rb.loc;
  control.group = current_group_;
  if (!enabled) control.values["trigger"] = settings.at("trigger");
  BlockGroup group;
  group.kind = enabled ? BlockGroup::Kind::kEnabled : BlockGroup::Kind::kTriggered;
  group.control = control.id;
  group.parent = current_group_;
  group.reset_states = enabled && settings.at("states_when_enabling").text == "reset";
  flat.groups.push_back({std::move(group), rb.loc, flat_id});
  current_group_ = static_cast<int>(flat.groups.size()) - 1;
  flat.declared.insert(control.id);
  flat.blocks.push_back(std::move(control));
  return flat.blocks.back().id;
}

void Elaborator::EndConditional(const RawBlock& rb, const std::string& kind, const std::string& flat_id,
                                const std::string& control, const std::map<std::string, ParamValue>& settings,
                                Exposure& exposure, Flat& flat) {
  const std::string port = kind == "enabled_subsystem" ? "enable" : "trigger";
  if (exposure.inputs.count(port)) {
    errors_.Add(ErrorKind::kBadConnection, exposure.input_locs[port],
                "an " + kind + "'s file cannot expose an input named '" + port + "': " + rb.id + "." + port +
                    " is the subsystem's own " + port + " input");
    return;
  }
  exposure.inputs[port] = {{control, "u"}};
  exposure.input_locs[port] = rb.loc;
  // Each output passes a gate that holds it while the subsystem does not
  // run, and gives the initial output before it first runs.
  for (auto& [name, source] : exposure.outputs) {
    FlatBlock gate;
    gate.id = flat_id + "/(" + name + ")";
    gate.type = &OutportGateType();
    gate.loc = exposure.output_locs[name];
    gate.group = current_group_;
    gate.values["initial_output"] = settings.at("initial_output");
    gate.values["outputs_when_disabled"] =
        kind == "enabled_subsystem" ? settings.at("outputs_when_disabled") : ParamValue::String("held", rb.loc);
    if (trace_ && settings.count("(traced) initial_output")) trace_->reached.push_back({gate.id, "initial_output"});
    flat.wires.push_back({source, {gate.id, "u"}, gate.loc});
    flat.wires.push_back({{control, "y"}, {gate.id, "enable"}, gate.loc});
    source = {gate.id, "y"};
    flat.declared.insert(gate.id);
    flat.blocks.push_back(std::move(gate));
  }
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
  if (IsSubsystemType(type_name)) {
    Subsystem(rb, raw, prefix, scope, stack, flat);
    return;
  }
  flat.declared.insert(flat_id);
  const BlockType* type = registry_.Find(type_name);
  if (!type) {
    std::vector<std::string> names = registry_.TypeNames();
    names.insert(names.end(), {"subsystem", "enabled_subsystem", "triggered_subsystem"});
    errors_.Add(ErrorKind::kUnknownBlockType, rb.type->value_loc(),
                "unknown block type '" + type_name + "'" +
                    DidYouMean(type_name, names) +
                    "; known types: " + JoinNames(names));
    return;
  }
  const BlockDescriptor& desc = type->descriptor;
  FlatBlock fb;
  fb.id = flat_id;
  fb.type = type;
  fb.loc = rb.loc;
  fb.group = current_group_;
  fb.scope = &scope;
  bool ok = true;
  for (const RawEntry& p : rb.params) {
    const ParamSpec* spec = desc.FindParam(p.key);
    if (!spec) {
      errors_.Add(ErrorKind::kUnknownParameter, p.loc(),
                  "block '" + rb.id + "' (" + type_name + ") has no parameter '" + p.key + "'" +
                      DidYouMean(p.key, desc.ParamNames()) +
                      "; its parameters are: " + JoinNames(desc.ParamNames()));
      ok = false;
      continue;
    }
    const std::string what = "block '" + rb.id + "' (" + type_name + "), parameter '" + p.key + "'";
    ParamValue v;
    bool uses_traced = false;
    bool evaluated = false;
    // A choice is a word, never a number: "==" is no expression and NAND
    // no NaN in unit "D". A word that is one of the choices is taken as
    // written; another, unless it names a parameter (whose value is then
    // the choice), is checked as text below, so that a slip ("NANDD") is
    // told the choices.
    const bool is_choice =
        spec->type == ParamType::kChoice && p.value.IsScalar() &&
        (std::find(spec->choices.begin(), spec->choices.end(), p.value.Scalar()) != spec->choices.end() ||
         (!p.value.Scalar().empty() && p.value.Scalar()[0] != '=' && !scope.Find(p.value.Scalar())));
    if ((spec->type == ParamType::kString || is_choice) && p.value.IsScalar()) {
      // Text is taken as written: "2*u0" is an fcn's expression, not a
      // quantity, and "= ..." could never give text. A text that names a
      // traced parameter reaches the block (which a study then refuses to
      // vary: the text is no context parameter).
      v = ParamValue::String(p.value.Scalar(), p.value_loc());
      evaluated = true;
      if (level_traced_)
        for (const std::string& name : *level_traced_) uses_traced = uses_traced || NamesWord(v.text, name);
    } else {
      evaluated = EvaluateTraced(p, spec->unit, scope, what, &v, &uses_traced);
    }
    if (uses_traced && trace_) trace_->reached.push_back({flat_id, p.key});
    if (!evaluated || (spec->type != ParamType::kString && !CheckValue(*spec, what, &v, errors_))) {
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
    for (const auto& [n, ep] : sub->second.outputs) names.push_back(n);
    errors_.Add(ErrorKind::kUnknownPort, loc,
                "subsystem '" + e.block + "' has no output '" + e.port + "'" +
                    DidYouMean(e.port, names) +
                    "; its outputs are: " + JoinNames(names));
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
    for (const auto& [n, eps] : sub->second.inputs) names.push_back(n);
    errors_.Add(ErrorKind::kUnknownPort, loc,
                "subsystem '" + e.block + "' has no input '" + e.port + "'" +
                    DidYouMean(e.port, names) +
                    "; its inputs are: " + JoinNames(names));
    return false;
  }
  out->insert(out->end(), it->second.begin(), it->second.end());
  return true;
}

void Elaborator::Run(const RawDiagram& raw, const std::string& prefix,
                     const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides,
                     std::vector<std::string>& stack, Flat& flat, Exposure* exposure,
                     Scope* scope_out, const std::set<std::string>& traced_in) {
  Scope& scope = flat.scopes.emplace_back();
  std::set<std::string> traced = traced_in;
  const std::set<std::string>* parent_traced = level_traced_;
  Parameters(raw, overrides, scope, traced);
  for (const RawBlock& rb : raw.blocks) {
    level_traced_ = &traced;  // a subsystem before this block ran its own level
    Block(rb, raw, prefix, scope, stack, flat);
  }
  level_traced_ = parent_traced;
  if (trace_ && prefix.empty()) trace_->top = traced;
  Connections(raw, prefix, flat);
  if (exposure) Expose(raw, prefix, flat, *exposure);
  if (scope_out) *scope_out = scope;
}

void Elaborator::Connections(const RawDiagram& raw, const std::string& prefix, Flat& flat) {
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
}

void Elaborator::Expose(const RawDiagram& raw, const std::string& prefix, const Flat& flat,
                        Exposure& exposure) {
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
        for (const Endpoint& d : dsts) exposure.inputs[in.key].push_back(d);
      exposure.input_locs[in.key] = in.value_loc();
    }
  }
  for (const RawEntry& out : raw.outputs) {
    Endpoint e, src;
    if (!out.value.IsScalar() || !ParseEndpoint(out.value.Scalar(), &e)) {
      errors_.Add(ErrorKind::kBadConnection, out.value_loc(),
                  "output '" + out.key + "' must name block.port");
      continue;
    }
    if (ResolveOutput(e, prefix, flat, out.value_loc(), &src)) {
      exposure.outputs[out.key] = src;
      exposure.output_locs[out.key] = out.value_loc();
    }
  }
}

// ---------------------------------------------------------------------------
// Diagram-level settings.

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

// ---------------------------------------------------------------------------
// LoadFromRaw's phases, in the order it runs them.

// The overlays (--params FILE), in order, then the --set values, replace
// what the diagram says.
void ApplyOverlaysAndSets(const LoadOptions& options, RawDiagram& raw, DiagnosticList& errors) {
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
}

// The diagram's plugins are loaded before any block type is looked up, each
// only with the user's consent, into a copy of the registry (the caller's
// stays as it was): the copy, or nothing when the diagram names none. When
// one fails, the load stops there: the blocks of its types would each be
// reported again as of an unknown type.
std::optional<BlockRegistry> LoadPlugins(const RawDiagram& raw, const BlockRegistry& registry,
                                         const LoadOptions& options, DiagnosticList& errors) {
  std::optional<BlockRegistry> with_plugins;
  if (raw.plugins.empty()) return with_plugins;
  with_plugins.emplace(registry);
  bool loaded = true;
  for (const RawPlugin& p : raw.plugins) {
    try {
      std::error_code ec;
      const std::string canonical = fs::weakly_canonical(fs::absolute(p.path, ec), ec).string();
      // Already loaded with the user's consent (--plugin LIB).
      if (!ec && with_plugins->HasPlugin(canonical)) continue;
      if (!options.allow_plugins)
        throw InputError(ErrorKind::kPlugin, p.loc,
                         "this names a plugin, a shared library whose code would run in this "
                         "program: '" + (ec ? p.path : canonical) +
                             "'; it is loaded only with your consent: pass --allow-plugins to "
                             "load the plugins the diagram names, or --plugin " +
                             (ec ? p.path : canonical) + " to load this one");
      if (options.before_plugin) options.before_plugin(ec ? p.path : canonical, p.loc);
      LoadPlugin(p.path, *with_plugins, p.loc);
    } catch (const InputError& e) {
      errors.Append(e);
      loaded = false;
    }
  }
  if (!loaded) errors.ThrowIfAny();
  return with_plugins;
}

// The diagram, once its subsystems are expanded, holds at most
// options.max_blocks blocks and nests at most max_subsystem_depth deep;
// both are counted on the files alone, before anything is expanded, and
// the load stops at once when either is exceeded.
void ThrowIfExpansionTooLarge(const RawDiagram& raw, const LoadOptions& options,
                              IncludeCensus& census, std::vector<std::string>& stack,
                              DiagnosticList& errors) {
  const size_t blocks = census.Count(raw, stack).blocks;
  if (census.too_deep()) errors.ThrowIfAny();
  if (blocks > options.max_blocks) {
    errors.Add(ErrorKind::kTooManyBlocks, raw.root_loc,
               "the diagram holds " + (blocks == SIZE_MAX ? std::string("more than 2^64") : std::to_string(blocks)) +
                   " blocks once its subsystems are expanded, more than the " +
                   std::to_string(options.max_blocks) + " allowed");
    errors.ThrowIfAny();
  }
}

// The file's own name and description, and its subsystem instances.
void DescribeDiagram(const RawDiagram& raw, const Flat& flat, const std::string& file,
                     LoadedDiagram& out) {
  out.file = file;
  for (const auto& [id, exposure] : flat.subsystems) {
    out.subsystems.push_back({id, exposure.file});
    for (const auto& [name, port] : exposure.outputs) out.exposed_outputs[id + "." + name] = port.block + "." + port.port;
  }
  if (raw.name && raw.name->value.IsScalar()) out.name = raw.name->value.Scalar();
  if (raw.description && raw.description->value.IsScalar())
    out.description = raw.description->value.Scalar();
}

// t_end (--t-end over the diagram's) and the solver section, evaluated in
// the diagram's scope.
void ReadSettings(const RawDiagram& raw, const LoadOptions& options, const Scope& scope,
                  SimulationOptions& sim, DiagnosticList& errors) {
  if (raw.t_end) sim.t_end = TimeValue(*raw.t_end, scope, "t_end", false, errors, sim.t_end);
  if (options.t_end) {
    if (!(std::isfinite(*options.t_end) && *options.t_end > 0.0))
      errors.Add(ErrorKind::kOutOfRange, SourceLoc{"--t-end"}, "t_end must be a finite time > 0");
    else sim.t_end = *options.t_end;
  }
  if (raw.solver) ParseSolver(*raw.solver, sim, scope, errors);
  for (const RawEntry& set : raw.solver_sets) ParseSolverOption(set, sim, scope, errors);
}

// What is to be logged: the signals by name, each where it is named, and
// where log_dt is written (for what the run would make of it).
struct LogRequest {
  std::vector<std::pair<std::string, SourceLoc>> signals;
  SourceLoc log_dt_loc;
  // labels: a logged signal's name, where it is written, its channels' names.
  struct Labels {
    std::string signal;
    SourceLoc loc;
    std::vector<std::string> names;
  };
  std::vector<Labels> labels;
  // `--log` named the signals: labels of the diagram's others are dropped.
  bool replaced = false;
};

// The most characters of a channel's label.
constexpr size_t kMaxLabelLength = 64;

// log: labels: {block.port: [name, ...]}, one name per channel (a single
// name for a signal of one channel). A name is printable text without ','
// or '=' (the separators of the CSV's "# labels:" line).
void ReadLabels(const RawEntry& entry, LogRequest& log, DiagnosticList& errors) {
  if (!entry.value.IsMap()) {
    errors.Add(ErrorKind::kBadValue, entry.value_loc(),
               "labels: is a map of block.port: [a name per channel]");
    return;
  }
  for (const RawEntry& e : MapEntries(entry.value, entry.origin, "labels", errors)) {
    LogRequest::Labels labels{e.key, e.loc(), {}};
    bool ok = true;
    auto add = [&](const YAML::Node& n) {
      const SourceLoc at = LocOf(n, entry.origin);
      if (!n.IsScalar()) {
        errors.Add(ErrorKind::kBadValue, at, "a channel's label is text");
        ok = false;
        return;
      }
      const std::string& name = n.Scalar();
      const bool printable = std::all_of(name.begin(), name.end(), [](char c) {
        return std::isprint(static_cast<unsigned char>(c)) && c != ',' && c != '=';
      });
      if (name.empty() || name.size() > kMaxLabelLength || !printable) {
        errors.Add(ErrorKind::kBadValue, at,
                   "a channel's label is 1 to " + std::to_string(kMaxLabelLength) +
                       " printable characters without ',' or '='");
        ok = false;
        return;
      }
      labels.names.push_back(name);
    };
    if (e.value.IsSequence()) {
      for (const YAML::Node& n : e.value) add(n);
    } else {
      add(e.value);
    }
    if (ok) log.labels.push_back(std::move(labels));
  }
}

// log_dt, and log: as a list of block.port or {signals: [...], log_dt: T};
// `--log SIGNAL` names the signals in place of the diagram's list (its
// log_dt stays).
LogRequest ReadLog(const RawDiagram& raw, const LoadOptions& options, const Scope& scope,
                   SimulationOptions& sim, DiagnosticList& errors) {
  LogRequest log;
  log.log_dt_loc = raw.log ? raw.log->value_loc() : raw.root_loc;
  if (raw.log_dt) {
    sim.log_dt = TimeValue(*raw.log_dt, scope, "log_dt", false, errors, 0.0);
    log.log_dt_loc = raw.log_dt->value_loc();
  }
  if (raw.log) {
    // Nodes are rebound with reset(): assigning one would overwrite the node
    // it refers to, in the diagram's tree.
    YAML::Node list = raw.log->value;
    SourceLoc list_loc = raw.log->value_loc();
    if (list.IsMap()) {
      YAML::Node signals;
      for (const RawEntry& p : MapEntries(list, raw.log->origin, "log", errors)) {
        if (p.key == "signals") {
          signals.reset(p.value);
          list_loc = p.value_loc();
        } else if (p.key == "log_dt") {
          sim.log_dt = TimeValue(p, scope, "log_dt", false, errors, 0.0);
          log.log_dt_loc = p.value_loc();
        } else if (p.key == "labels") {
          ReadLabels(p, log, errors);
        } else {
          errors.Add(ErrorKind::kUnknownKey, p.loc(),
                     "unknown key '" + p.key + "' in log: (expected signals, log_dt and labels)");
        }
      }
      list.reset(signals);
    }
    if (list.IsSequence()) {
      for (const YAML::Node& s : list) {
        if (s.IsScalar()) log.signals.push_back({s.Scalar(), LocOf(s, raw.log->origin)});
        else errors.Add(ErrorKind::kBadValue, LocOf(s, raw.log->origin), "a logged signal is block.port");
      }
    } else if (list.IsScalar()) {
      log.signals.push_back({list.Scalar(), list_loc});
    } else if (list.IsDefined() && !list.IsNull()) {
      errors.Add(ErrorKind::kBadValue, list_loc,
                 "log: must be a list of block.port, or {signals: [...], log_dt: T, labels: {...}}");
    }
  }
  if (!options.log.empty()) {
    log.signals.clear();
    log.replaced = true;
    for (const std::string& name : options.log) log.signals.push_back({name, SourceLoc{"--log " + name}});
  }
  return log;
}

// The blocks made by their factories, by id, and the ids whose factory
// failed (reported).
struct Constructed {
  std::map<std::string, std::unique_ptr<blockflow::Block>> blocks;
  std::set<std::string> failed;
};

// A block's width is what the diagram gives (width:, a per-channel or
// vector value), 1 for a block without widths or of channels, or else it
// is inferred from the signal that drives it (`infer`).
void AssignWidths(Flat& flat) {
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
  }
}

// Makes one block through its type's factory; a factory that fails, in any
// way, is reported at the block, not fatal.
void Construct(const FlatBlock& fb, Constructed& made, DiagnosticList& errors) {
  try {
    BlockArgs args(fb.id, &fb.type->descriptor, fb.width, fb.values, fb.loc,
                   fb.scope ? &fb.scope->values() : nullptr);
    std::unique_ptr<blockflow::Block> b = fb.type->factory(args);
    b->AdoptParameterRules(fb.type->descriptor);
    if (b->name() != fb.id)
      throw std::logic_error("factory of '" + fb.type->descriptor.type + "' named its block '" +
                             b->name() + "'");
    made.blocks[fb.id] = std::move(b);
  } catch (const InputError& e) {
    errors.Append(e);
    made.failed.insert(fb.id);
  } catch (const std::invalid_argument& e) {
    errors.Add(ErrorKind::kBadValue, fb.loc, "block '" + fb.id + "': " + e.what());
    made.failed.insert(fb.id);
  } catch (const std::exception& e) {
    errors.Add(ErrorKind::kBadValue, fb.loc,
               "block '" + fb.id + "' (" + fb.type->descriptor.type + "): its factory failed: " +
                   e.what());
    made.failed.insert(fb.id);
  } catch (...) {
    errors.Add(ErrorKind::kBadValue, fb.loc,
               "block '" + fb.id + "' (" + fb.type->descriptor.type +
                   "): its factory threw something that is not a std::exception");
    made.failed.insert(fb.id);
  }
}

// Widths are inferred and blocks made in passes: a block that takes its
// width from its input waits for the block that drives it. When every
// remaining block waits on another (a loop of blocks that all take their
// width from their input), the first one is scalar, as in Simulink, and
// the rest follow from it.
Constructed InferWidthsAndConstruct(Flat& flat, DiagnosticList& errors) {
  AssignWidths(flat);
  std::map<std::string, std::vector<const FlatWire*>> wires_into;
  for (const FlatWire& w : flat.wires) wires_into[w.to.block].push_back(&w);
  Constructed made;
  std::vector<FlatBlock*> pending;
  std::set<std::string> pending_ids;
  for (FlatBlock& fb : flat.blocks) {
    pending.push_back(&fb);
    pending_ids.insert(fb.id);
  }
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
          // A port of fixed width (a gate's enable) says nothing of the block's.
          const auto& ins = fb->type->descriptor.inputs;
          if (std::any_of(ins.begin(), ins.end(), [&](const PortSpec& in) {
                return in.name == wire->to.port && !in.width.empty() &&
                       std::all_of(in.width.begin(), in.width.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
              }))
            continue;
          auto src = made.blocks.find(wire->from.block);
          if (src == made.blocks.end()) {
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
      Construct(*fb, made, errors);
      pending_ids.erase(fb->id);
      progress = true;
    }
    pending.swap(still);
  }
  return made;
}

// The names of a block's inputs or its outputs, for a suggestion.
std::vector<std::string> PortNames(const blockflow::Block& b, bool input) {
  std::vector<std::string> ports;
  const int n = input ? b.num_inputs() : b.num_outputs();
  for (int i = 0; i < n; ++i) ports.push_back(input ? b.input(i).name : b.output(i).name);
  return ports;
}

// Every port a subsystem exposes is a port of the block it maps to. A
// wrong one is reported at its inputs:/outputs: entry (the cause), and the
// wires through it are not reported again at the parent's connections:
// the "block.port" of each wrong one.
std::set<std::string> CheckExposedPorts(const Flat& flat, const DiagramBuilder& builder,
                                        DiagnosticList& errors) {
  std::set<std::string> bad_exposed;
  for (const auto& subsystem : flat.subsystems) {
    // Named, not a structured binding: clang before 16 cannot capture one.
    const std::string& id = subsystem.first;
    const auto& exposure = subsystem.second;
    auto check = [&](const std::string& name, const Endpoint& e, bool input, const SourceLoc& loc) {
      const blockflow::Block* b = builder.FindBlock(e.block);
      if (!b || (input ? b->FindInput(e.port) : b->FindOutput(e.port)) >= 0) return;
      const std::vector<std::string> ports = PortNames(*b, input);
      const std::string local = e.block.substr(id.size() + 1);
      errors.Add(ErrorKind::kUnknownPort, loc,
                 std::string(input ? "input '" : "output '") + name + "' of this subsystem maps to '" + local +
                     "." + e.port + "', but block '" + local + "' (" + b->type_name() + ") has no " +
                     (input ? "input '" : "output '") + e.port + "'" +
                     DidYouMean(e.port, ports) + "; its " +
                     (input ? "inputs" : "outputs") + " are: " + JoinNames(ports));
      bad_exposed.insert(e.block + "." + e.port);
    };
    for (const auto& [name, endpoint] : exposure.outputs) check(name, endpoint, false, exposure.output_locs.at(name));
    for (const auto& [name, endpoints] : exposure.inputs)
      for (const Endpoint& e : endpoints) check(name, e, true, exposure.input_locs.at(name));
  }
  return bad_exposed;
}

// Every wire goes to the builder, except those already reported: through a
// wrongly exposed port, or to a block that was declared but could not be
// made (whose other end's port name is still checked here).
void ConnectWires(const Flat& flat, const std::set<std::string>& bad_exposed, DiagramBuilder& builder,
                  DiagnosticList& errors) {
  for (const FlatWire& w : flat.wires) {
    if (bad_exposed.count(w.from.block + "." + w.from.port) || bad_exposed.count(w.to.block + "." + w.to.port))
      continue;
    const bool from_missing = !builder.FindBlock(w.from.block);
    const bool to_missing = !builder.FindBlock(w.to.block);
    if ((from_missing && flat.declared.count(w.from.block)) ||
        (to_missing && flat.declared.count(w.to.block))) {
      auto check = [&](const Endpoint& e, bool input) {
        const blockflow::Block* b = builder.FindBlock(e.block);
        if (!b || (input ? b->FindInput(e.port) : b->FindOutput(e.port)) >= 0) return;
        const std::vector<std::string> ports = PortNames(*b, input);
        errors.Add(ErrorKind::kUnknownPort, w.loc,
                   "block '" + e.block + "' (" + b->type_name() + ") has no " +
                       (input ? "input '" : "output '") + e.port + "'" +
                       DidYouMean(e.port, ports) + "; its " +
                       (input ? "inputs" : "outputs") + " are: " + JoinNames(ports));
      };
      check(w.from, false);
      check(w.to, true);
      continue;
    }
    builder.Connect(w.from.block, w.from.port, w.to.block, w.to.port, w.loc);
  }
}

// What DiagramBuilder::Build() checks, its problems added to the loader's;
// the unconnected inputs of a diagram already known to be incomplete are
// noise. Nothing when the build fails.
std::unique_ptr<Diagram> BuildDiagram(DiagramBuilder& builder, bool complete, DiagnosticList& errors) {
  try {
    return builder.Build();
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) {
      if (!complete && d.kind == ErrorKind::kNotDriven) continue;
      errors.Add(d.kind, d.loc, d.message);
    }
  }
  return nullptr;
}

// Direct wires between two discrete rates (engine/rate_crossings.h), each
// cited at its connection: warnings, errors under `rate_transitions:
// error`, nothing under `off`.
void CheckRateTransitions(const RawDiagram& raw, const Flat& flat, LoadedDiagram& out,
                          DiagnosticList& errors) {
  std::string setting = "warning";
  if (raw.rate_transitions) {
    const YAML::Node& v = raw.rate_transitions->value;
    setting = v.IsScalar() ? v.Scalar() : std::string();
    if (setting != "warning" && setting != "error" && setting != "off") {
      errors.Add(ErrorKind::kBadValue, raw.rate_transitions->value_loc(),
                 "rate_transitions must be warning, error or off" +
                     DidYouMean(setting, {"warning", "error", "off"}));
      return;
    }
  }
  if (setting == "off" || !out.diagram) return;
  const Diagram& d = *out.diagram;
  const std::vector<DirectRateCrossing> crossings = FindDirectRateCrossings(d);
  if (crossings.empty()) return;
  std::map<std::pair<std::string, std::string>, const SourceLoc*> wire_at;  // by input
  for (const FlatWire& w : flat.wires) wire_at[{w.to.block, w.to.port}] = &w.loc;
  for (const DirectRateCrossing& c : crossings) {
    const Block& reader = d.block(c.block);
    auto it = wire_at.find({reader.name(), reader.input(c.port).name});
    const SourceLoc loc = it != wire_at.end() ? *it->second : d.layout(c.block).loc;
    if (setting == "error") errors.Add(ErrorKind::kRateTransition, loc, c.message);
    else out.warnings.push_back({ErrorKind::kRateTransition, loc, c.message, /* warning = */ true});
  }
}

// Every logged signal is an output of the diagram (a subsystem's exposed
// output stands for the port it maps to).
std::vector<PortRef> ResolveLog(const LogRequest& log, const Flat& flat, const Diagram& diagram,
                                DiagnosticList& errors, std::map<std::string, PortRef>* resolved) {
  std::vector<PortRef> signals;
  // What is suggested for an unknown id, worked out once per id: a YAML
  // alias can repeat one wrong signal thousands of times.
  std::map<std::string, std::string> did_you_mean;
  for (const auto& [name, loc] : log.signals) {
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
    int b = diagram.FindBlock(e.block);
    if (b < 0 && flat.declared.count(e.block)) continue;  // reported with the block
    if (b < 0) {
      auto [known, fresh] = did_you_mean.try_emplace(e.block);
      if (fresh) {
        std::vector<std::string> ids;
        for (int i = 0; i < diagram.num_blocks(); ++i) ids.push_back(diagram.block(i).name());
        known->second = DidYouMean(e.block, ids);
      }
      errors.Add(ErrorKind::kUnknownBlock, loc,
                 "cannot log '" + name + "': no block '" + e.block + "'" + known->second);
      continue;
    }
    const blockflow::Block& blk = diagram.block(b);
    int p = blk.FindOutput(e.port);
    if (p < 0) {
      errors.Add(ErrorKind::kUnknownPort, loc,
                 "cannot log '" + name + "': block '" + e.block + "' (" + blk.type_name() +
                     ") has no output '" + e.port + "'" +
                     DidYouMean(e.port, PortNames(blk, false)));
      continue;
    }
    signals.push_back({b, p});
    (*resolved)[name] = {b, p};
  }
  return signals;
}

// Each labelled signal is one the diagram logs, and has a name per channel:
// the labels by column, as the simulator names its columns.
std::map<std::string, std::string> ResolveLabels(const LogRequest& log,
                                                 const std::map<std::string, PortRef>& logged,
                                                 const Diagram& diagram, DiagnosticList& errors) {
  std::map<std::string, std::string> columns;
  std::vector<std::string> logged_names;
  for (const auto& [name, loc] : log.signals) logged_names.push_back(name);
  for (const LogRequest::Labels& l : log.labels) {
    auto it = logged.find(l.signal);
    if (it == logged.end()) {
      if (!log.replaced && std::find(logged_names.begin(), logged_names.end(), l.signal) == logged_names.end())
        errors.Add(ErrorKind::kUnknownPort, l.loc,
                   "labels for '" + l.signal + "', which is not logged (logged: " + JoinNames(logged_names) +
                       ")" + DidYouMean(l.signal, logged_names));
      continue;  // else reported where it is logged
    }
    const blockflow::Block& block = diagram.block(it->second.block);
    const OutputPortDecl& port = block.output(it->second.port);
    if (static_cast<int>(l.names.size()) != port.width) {
      errors.Add(ErrorKind::kWidthMismatch, l.loc,
                 "labels for '" + l.signal + "': " + std::to_string(l.names.size()) + " given, but it has " +
                     std::to_string(port.width) + " channel" + (port.width == 1 ? "" : "s"));
      continue;
    }
    for (int i = 0; i < port.width; ++i)
      columns[block.name() + "." + port.name + "[" + std::to_string(i) + "]"] = l.names[i];
  }
  return columns;
}

// The options hold together (SimulationOptions::Validate()), and, for a
// diagram without other problems, what the run would need (major steps,
// solver memory) is within bounds, before it starts; each problem cites the
// block, log_dt or the solver section.
void CheckRun(const RawDiagram& raw, const LoadedDiagram& out, const SourceLoc& log_dt_loc,
              DiagnosticList& errors) {
  try {
    out.options.Validate();
  } catch (const std::invalid_argument& e) {
    errors.Add(ErrorKind::kOutOfRange, raw.root_loc, e.what());
  }
  if (!out.diagram || !errors.empty()) return;
  const SourceLoc solver = raw.solver ? raw.solver->value_loc() : raw.root_loc;
  for (const SimulationProblem& p : CheckSimulation(*out.diagram, out.options)) {
    switch (p.setting) {
      case SimulationProblem::Setting::kRate:
        errors.Add(ErrorKind::kSampleTime, out.diagram->layout(p.block).loc,
                   "block '" + out.diagram->block(p.block).name() + "': " + p.message);
        break;
      case SimulationProblem::Setting::kLogDt: errors.Add(ErrorKind::kOutOfRange, log_dt_loc, p.message); break;
      case SimulationProblem::Setting::kSolver: errors.Add(ErrorKind::kOutOfRange, solver, p.message); break;
    }
  }
}

// Every conditional subsystem's enable or trigger input is connected.
void CheckConditionalInputs(const Flat& flat, DiagnosticList& errors) {
  for (const FlatGroup& g : flat.groups) {
    const bool wired = std::any_of(flat.wires.begin(), flat.wires.end(),
                                   [&](const FlatWire& w) { return w.to.block == g.group.control; });
    if (wired) continue;
    const bool enabled = g.group.kind == BlockGroup::Kind::kEnabled;
    const std::string local = g.id.substr(g.id.rfind('/') + 1);
    errors.Add(ErrorKind::kNotDriven, g.loc,
               (enabled ? "enabled_subsystem '" : "triggered_subsystem '") + local + "' runs only " +
                   (enabled ? "while its enable input is > 0" : "at the edges of its trigger input") +
                   ", but nothing is connected to " + local + (enabled ? ".enable" : ".trigger"));
  }
}

// The load, phase by phase (the header's stages); every phase adds its
// problems to `errors`, and all are thrown at once at the end (a phase
// whose failure would only repeat itself later throws at once).
LoadedDiagram LoadFromRaw(RawDiagram raw, const BlockRegistry& registry, const LoadOptions& options,
                          DiagnosticList& errors, const std::string& file) {
  ApplyOverlaysAndSets(options, raw, errors);
  const std::optional<BlockRegistry> with_plugins = LoadPlugins(raw, registry, options, errors);
  const BlockRegistry& types = with_plugins ? *with_plugins : registry;

  // The files being included, from this one, for cycles.
  std::vector<std::string> stack;
  {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(file, ec);
    stack.push_back(ec ? file : canonical.string());
  }
  IncludeCensus census(options, errors);
  ThrowIfExpansionTooLarge(raw, options, census, stack, errors);
  Flat flat;
  Scope scope;
  // What --set gives a value stays a run-time value of a compiled run
  // (docs/compiled.md#inlined-parameters): a block's own parameter
  // ("ctrl.k"), and those computed from a diagram parameter it sets
  // ("Kp"), traced through the elaboration.
  Trace set_trace;
  std::vector<std::pair<std::string, std::string>> set_params;
  for (const std::string& set : options.sets) {
    const std::string path = set.substr(0, set.find('='));
    const size_t dot = path.find('.');
    if (dot != std::string::npos) set_params.emplace_back(path.substr(0, dot), path.substr(dot + 1));
    else if (!path.empty()) set_trace.names.insert(path);
  }
  Elaborator(types, options, census, errors, set_trace.names.empty() ? nullptr : &set_trace)
      .Run(raw, "", {}, stack, flat, nullptr, &scope, set_trace.names);

  LoadedDiagram out;
  DescribeDiagram(raw, flat, file, out);
  ReadSettings(raw, options, scope, out.options, errors);
  out.options.compiled = options.compiled;
  const LogRequest log = ReadLog(raw, options, scope, out.options, errors);

  CheckConditionalInputs(flat, errors);
  Constructed made = InferWidthsAndConstruct(flat, errors);
  DiagramBuilder builder;
  for (const FlatGroup& g : flat.groups) builder.AddGroup(g.group, g.loc);
  for (const FlatBlock& fb : flat.blocks) {
    auto it = made.blocks.find(fb.id);
    if (it != made.blocks.end()) builder.AddBlock(std::move(it->second), fb.loc, fb.group);
  }
  ConnectWires(flat, CheckExposedPorts(flat, builder, errors), builder, errors);
  out.diagram = BuildDiagram(builder, /* complete = */ made.failed.empty() && errors.empty(), errors);

  if (out.diagram) {
    // Those of a block the diagram has (not a subsystem's, not solver.*).
    set_params.insert(set_params.begin(), set_trace.reached.begin(), set_trace.reached.end());
    for (const auto& [id, param] : set_params) {
      const int b = out.diagram->FindBlock(id);
      if (b >= 0 && out.diagram->block(b).FindParameter(param) >= 0) out.options.tunable_parameters.emplace_back(id, param);
    }
    std::map<std::string, PortRef> logged;
    out.log_signals = ResolveLog(log, flat, *out.diagram, errors, &logged);
    out.column_labels = ResolveLabels(log, logged, *out.diagram, errors);
  }
  CheckRun(raw, out, log.log_dt_loc, errors);
  CheckRateTransitions(raw, flat, out, errors);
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

struct ParameterDeriver::Impl {
  LoadOptions options;
  DiagnosticList census_errors;  // the census keeps a reference to them
  RawDiagram raw;
  std::optional<BlockRegistry> with_plugins;
  const BlockRegistry* types = nullptr;
  std::unique_ptr<IncludeCensus> census;
  std::string key;  // the file, for the include stack
  Scope scope;      // the diagram's parameters as loaded

  // Elaborates with `overrides`, tracing `traced`.
  Flat Elaborate(const std::map<std::string, std::pair<ParamValue, SourceLoc>>& overrides, Trace* trace,
                 Scope* scope_out, DiagnosticList& errors) const {
    std::vector<std::string> stack = {key};
    Flat flat;
    Elaborator(*types, options, *census, errors, trace)
        .Run(raw, "", overrides, stack, flat, nullptr, scope_out, trace ? trace->names : std::set<std::string>{});
    return flat;
  }
};

ParameterDeriver::ParameterDeriver(const std::string& path, const BlockRegistry& registry,
                                   const LoadOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  DiagnosticList errors;
  YAML::Node root;
  if (!ReadYaml(path, options.max_file_bytes, SourceLoc{}, ErrorKind::kIncludeMissing, &root, errors))
    errors.ThrowIfAny();
  ParseRaw(root, Origin{path}, fs::path(path).parent_path().string(), &m.raw, errors, false);
  ApplyOverlaysAndSets(m.options, m.raw, errors);
  m.with_plugins = LoadPlugins(m.raw, registry, m.options, errors);
  m.types = m.with_plugins ? &*m.with_plugins : &registry;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  m.key = ec ? path : canonical.string();
  std::vector<std::string> stack = {m.key};
  m.census = std::make_unique<IncludeCensus>(m.options, m.census_errors);
  ThrowIfExpansionTooLarge(m.raw, m.options, *m.census, stack, m.census_errors);
  for (const Diagnostic& d : m.census_errors.items()) errors.Add(d.kind, d.loc, d.message);
  m.Elaborate({}, nullptr, &m.scope, errors);
  errors.ThrowIfAny();
}

ParameterDeriver::~ParameterDeriver() = default;

std::vector<std::string> ParameterDeriver::names() const {
  std::vector<std::string> names;
  for (const RawEntry& p : impl_->raw.parameters) names.push_back(p.key);
  return names;
}

const ParamValue* ParameterDeriver::nominal(const std::string& name) const { return impl_->scope.Find(name); }

ParameterDeriver::Derivation ParameterDeriver::Derive(const std::map<std::string, double>& values) const {
  const Impl& m = *impl_;
  std::map<std::string, std::pair<ParamValue, SourceLoc>> overrides;
  Trace trace;
  for (const auto& [name, v] : values) {
    overrides[name] = {ParamValue::Scalar(v), SourceLoc{"--set " + name}};
    trace.names.insert(name);
  }
  DiagnosticList errors;
  Scope scope;
  const Flat flat = m.Elaborate(overrides, &trace, &scope, errors);
  // The settings read from the diagram's scope: which use a traced value.
  Derivation out;
  {
    std::set<std::string> used;
    SimulationOptions ignored;
    DiagnosticList quiet;
    scope.RecordUses(&used);
    auto uses = [&](const char* setting) {
      for (const std::string& u : used)
        if (trace.top.count(u)) {
          out.settings.push_back(setting);
          break;
        }
      used.clear();
    };
    if (m.raw.t_end) TimeValue(*m.raw.t_end, scope, "t_end", false, quiet, 0.0);
    uses("t_end");
    if (m.raw.solver) ParseSolver(*m.raw.solver, ignored, scope, quiet);
    for (const RawEntry& set : m.raw.solver_sets) ParseSolverOption(set, ignored, scope, quiet);
    uses("solver");
    ReadLog(m.raw, m.options, scope, ignored, quiet);
    uses("log_dt");
    scope.RecordUses(nullptr);
  }
  errors.ThrowIfAny();
  std::map<std::string, const FlatBlock*> by_id;
  for (const FlatBlock& fb : flat.blocks) by_id[fb.id] = &fb;
  for (const auto& [id, param] : trace.reached) {
    auto b = by_id.find(id);
    if (b == by_id.end()) continue;
    auto v = b->second->values.find(param);
    if (v == b->second->values.end()) continue;
    out.values.push_back({id, param, v->second.data, v->second.loc});
  }
  return out;
}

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
