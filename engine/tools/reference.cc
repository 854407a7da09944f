#include "blockflow/engine/tools/reference.h"

#include <algorithm>
#include <ostream>
#include <sstream>
#include <vector>

#include "blockflow/solvers/solver_options.h"

namespace blockflow {

namespace {

using Rows = std::vector<std::vector<std::string>>;

std::string TypeName(ParamType t) {
  switch (t) {
    case ParamType::kReal: return "real";
    case ParamType::kChannels: return "per-channel";
    case ParamType::kVector: return "vector";
    case ParamType::kMatrix: return "matrix";
    case ParamType::kInt: return "integer";
    case ParamType::kChoice: return "choice";
    case ParamType::kBool: return "bool";
    case ParamType::kSampleTime: return "sample time";
    case ParamType::kTable: return "table";
    case ParamType::kString: return "text";
  }
  return "?";
}

Rows PortRows(const std::vector<PortSpec>& list) {
  Rows rows;
  for (const PortSpec& p : list)
    rows.push_back({p.name, "[" + p.width + "]", (p.optional ? "optional, reads 0 when unconnected. " : "") + p.doc});
  return rows;
}

Rows ParameterRows(const BlockDescriptor& d) {
  Rows rows = {{"name", "type", "unit", "default", "constraint", "meaning"}};
  for (const ParamSpec& p : d.params) {
    const std::string def = p.required ? "required" : (p.default_value.empty() ? "-" : p.default_value);
    std::string constraint = p.constraint.ToString();
    if (p.type == ParamType::kInt) constraint = constraint.empty() ? "whole" : "whole, " + constraint;
    if (!p.choices.empty()) {
      constraint = "one of:";
      for (const std::string& c : p.choices) constraint += " " + c;
    }
    rows.push_back({p.name, TypeName(p.type), p.unit.empty() ? "-" : p.unit, def,
                    constraint.empty() ? "-" : constraint, p.doc});
  }
  return rows;
}

Rows SolverTypeRows() {
  Rows rows = {{"type", "step", "kind", "method", "library"}};
  for (const SolverDescription& d : SolverDescriptions())
    rows.push_back({d.name, d.step, d.kind, d.method, d.library});
  return rows;
}

Rows SolverRows() {
  Rows rows = {{"option", "solver", "kind", "unit", "default", "constraint", "meaning"}};
  const SolverConfig defaults;
  for (const SolverOption& o : SolverOptions()) {
    std::string kind = "number", constraint = o.rule.constraint.ToString();
    if (o.kind == SolverOption::Kind::kChoice) {
      kind = "choice";
      constraint = "one of:";
      for (const std::string& c : o.choices) constraint += " " + c;
    } else if (o.rule.integer) {
      kind = "integer";
    }
    rows.push_back({o.name, o.applies_to, kind, o.unit.empty() ? "-" : o.unit, o.get(defaults),
                    constraint.empty() ? "-" : constraint, o.doc});
  }
  return rows;
}

// Rows as columns as wide as their widest cell, two spaces apart.
void PrintTable(const std::string& title, const Rows& rows, std::ostream& os) {
  if (rows.empty()) return;
  os << "\n" << title << ":\n";
  std::vector<size_t> widths;
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], row[c].size());
    }
  for (const auto& row : rows) {
    std::string line = " ";
    for (size_t c = 0; c < row.size(); ++c) {
      line += " " + row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 1, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    os << line << "\n";
  }
}

// A Markdown cell: pipes escaped, line breaks as spaces.
std::string Cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

// A Markdown table whose first row is its header (or `header` given).
void MarkdownTable(const Rows& rows, std::ostream& os, const std::vector<std::string>& header = {}) {
  if (rows.empty()) return;
  const std::vector<std::string>& head = header.empty() ? rows[0] : header;
  os << "\n|";
  for (const std::string& h : head) os << " " << Cell(h) << " |";
  os << "\n|";
  for (size_t i = 0; i < head.size(); ++i) os << "---|";
  os << "\n";
  for (size_t r = header.empty() ? 1 : 0; r < rows.size(); ++r) {
    os << "|";
    for (const std::string& c : rows[r]) os << " " << Cell(c.empty() ? "-" : c) << " |";
    os << "\n";
  }
}

}  // namespace

void PrintBlockReference(const BlockDescriptor& d, std::ostream& os) {
  os << d.type << ": " << d.summary << "\n";
  if (!d.equations.empty()) {
    os << "\n";
    std::istringstream lines(d.equations);
    for (std::string line; std::getline(lines, line);) os << "  " << line << "\n";
  }
  PrintTable("inputs", PortRows(d.inputs), os);
  PrintTable("outputs", PortRows(d.outputs), os);
  PrintTable("parameters", ParameterRows(d), os);
}

void PrintSolverReference(std::ostream& os) {
  os << "solvers and their options (a diagram's solver: section, or --set solver.NAME=VALUE; "
        "docs/solvers.md):\n";
  PrintTable("solvers", SolverTypeRows(), os);
  PrintTable("options", SolverRows(), os);
}

std::string ReferenceMarkdown(const BlockRegistry& registry) {
  std::ostringstream os;
  os << "# Block types and solver options\n\n"
     << "Generated by `blockflow blocks --markdown` from the types' descriptors and the\n"
     << "table of solver options; do not edit by hand (a test fails when this page is\n"
     << "stale: regenerate it with `build/bin/blockflow blocks --markdown > docs/blocks.md`).\n"
     << "Units are SI; a value may be written in any unit of the same dimension\n"
     << "(docs/format.md).\n\n";
  for (const std::string& name : registry.TypeNames())
    os << "- [`" << name << "`](#" << name << "): " << Cell(registry.Find(name)->descriptor.summary) << "\n";
  os << "- [Solver options](#solver-options)\n";
  for (const std::string& name : registry.TypeNames()) {
    const BlockDescriptor& d = registry.Find(name)->descriptor;
    os << "\n## " << d.type << "\n\n" << d.summary << "\n";
    if (!d.equations.empty()) os << "\n```\n" << d.equations << (d.equations.back() == '\n' ? "" : "\n") << "```\n";
    if (!d.inputs.empty()) {
      os << "\nInputs:\n";
      MarkdownTable(PortRows(d.inputs), os, {"port", "width", "meaning"});
    }
    if (!d.outputs.empty()) {
      os << "\nOutputs:\n";
      MarkdownTable(PortRows(d.outputs), os, {"port", "width", "meaning"});
    }
    if (!d.params.empty()) {
      os << "\nParameters:\n";
      MarkdownTable(ParameterRows(d), os);
    }
  }
  os << "\n## Solvers\n\nThe choices of `solver: {type: ...}` (docs/solvers.md).\n";
  MarkdownTable(SolverTypeRows(), os);
  os << "\n## Solver options\n\nA diagram's `solver:` section, or `--set solver.NAME=VALUE` on the command line.\n";
  MarkdownTable(SolverRows(), os);
  return os.str();
}

}  // namespace blockflow
