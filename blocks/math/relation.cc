#include "blockflow/blocks/math/relation.h"

#include <stdexcept>

namespace blockflow {

const std::vector<std::string>& RelationNames() {
  static const std::vector<std::string> names = {"==", "~=", "!=", "<", "<=", ">", ">="};
  return names;
}

Relation RelationNamed(const std::string& name) {
  if (name == "==") return Relation::kEq;
  if (name == "~=" || name == "!=") return Relation::kNe;
  if (name == "<") return Relation::kLt;
  if (name == "<=") return Relation::kLe;
  if (name == ">") return Relation::kGt;
  if (name == ">=") return Relation::kGe;
  throw std::invalid_argument("unknown relational operator '" + name + "'");
}

}  // namespace blockflow
