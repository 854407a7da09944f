#include "blockflow/engine/registry.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "blockflow/engine/units.h"


namespace blockflow {

void BlockRegistry::Register(BlockDescriptor descriptor, BlockFactory factory) {
  const std::string name = descriptor.type;
  if (name.empty()) throw std::invalid_argument("a block type needs a name");
  if (types_.count(name)) throw std::invalid_argument("block type '" + name + "' is already registered");
  if (!factory) throw std::invalid_argument("block type '" + name + "' has no factory");
  if (descriptor.width_rule != WidthRule::kNone && !descriptor.FindParam("width")) {
    descriptor.params.insert(descriptor.params.begin(),
                             {.name = "width",
                              .type = ParamType::kInt,
                              .constraint = Constraint::Range(1, kMaxPortWidth),
                              .doc = "number of channels"});
  }
  for (const ParamSpec& p : descriptor.params) {
    if (!p.default_value.empty()) {
      try {
        YAML::Load(p.default_value);
      } catch (const YAML::Exception& e) {
        throw std::invalid_argument(name + "." + p.name + ": the default '" + p.default_value +
                                    "' is not YAML (" + e.msg + ")");
      }
    }
    if (!p.unit.empty() && p.unit != "any") {
      std::string error;
      if (!ParseUnit(p.unit, &error))
        throw std::invalid_argument(name + "." + p.name + ": unit '" + p.unit + "': " + error);
    }
    if (p.required && !p.default_value.empty())
      throw std::invalid_argument(name + "." + p.name + ": a required parameter has no default");
  }
  BlockFactory checked = [factory = std::move(factory)](const BlockArgs& args) {
    try {
      return factory(args);
    } catch (const ParameterError& e) {
      args.Fail(e.parameter(), e.kind(), e.problem());
    }
  };
  types_.emplace(name, BlockType{std::move(descriptor), std::move(checked), {}});
}

const BlockType* BlockRegistry::Find(const std::string& type) const {
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

void BlockRegistry::AddPlugin(const std::string& plugin, BlockRegistry other) {
  std::string taken;
  for (const auto& [name, type] : other.types_) {
    auto it = types_.find(name);
    if (it == types_.end()) continue;
    taken += (taken.empty() ? "'" : ", '") + name + "' (" +
             (it->second.plugin.empty() ? "built in" : "from " + it->second.plugin) + ")";
  }
  if (!taken.empty())
    throw std::invalid_argument("it registers block types that already exist: " + taken);
  for (auto& [name, type] : other.types_) {
    type.plugin = plugin;
    types_.emplace(name, std::move(type));
  }
  plugins_.insert(plugin);
}

std::vector<std::string> BlockRegistry::TypeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : types_) names.push_back(name);
  return names;
}

}  // namespace blockflow
