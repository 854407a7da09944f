#include "blockflow/engine/codegen.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <set>

#include "blockflow/engine/block_code.h"
#include "blockflow/engine/context.h"

namespace blockflow {

std::vector<ScheduledCall> RhsSchedule(const Diagram& diagram) {
  const std::vector<PortRef>& rhs = diagram.rhs_outputs();
  std::vector<int> position(diagram.output_buffer_size(), -1);  // by output offset
  for (size_t i = 0; i < rhs.size(); ++i) position[diagram.OutputOffset(rhs[i])] = static_cast<int>(i);
  std::vector<std::vector<int>> after(rhs.size() + 1);  // derivatives after output i - 1
  for (int b : diagram.continuous_state_blocks()) {
    const Block& block = diagram.block(b);
    int last = -1;
    for (int in = 0; in < block.num_inputs(); ++in) {
      PortRef src = diagram.Driver(b, in);
      if (src.block >= 0) last = std::max(last, position[diagram.OutputOffset(src)]);
    }
    for (int p = 0; p < block.num_outputs(); ++p) last = std::max(last, position[diagram.OutputOffset({b, p})]);
    after[last + 1].push_back(b);
  }
  std::vector<ScheduledCall> calls;
  for (int b : after[0]) calls.push_back({b, -1});
  for (size_t i = 0; i < rhs.size(); ++i) {
    calls.push_back({rhs[i].block, rhs[i].port});
    for (int b : after[i + 1]) calls.push_back({b, -1});
  }
  return calls;
}

std::string CommentText(std::string_view text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7f && c != '%' && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

std::string CppStringLiteral(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\' || c == '?') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char octal[5];
      std::snprintf(octal, sizeof octal, "\\%03o", c);
      out += octal;
    }
  }
  return out + "\"";
}

bool InlinedValues::Matches(const Context& context) const {
  for (const Range& r : ranges) {
    const double* now = (r.run_constants ? context.run_constant_buffer() : context.parameter_buffer()) + r.offset;
    // Bit for bit: a NaN is the NaN it was, and -0.0 is not 0.0.
    if (std::memcmp(now, r.values.data(), r.values.size() * sizeof(double)) != 0) return false;
  }
  return true;
}

std::string InlineTable::Array(bool run_constants, int offset, const double* values, int n) {
  std::string name = (run_constants ? "K_" : "P_") + std::to_string(offset);
  if (!defined_.insert({run_constants, offset}).second) return name;
  InlinedValues::Range range{run_constants, offset, std::vector<double>(values, values + n)};
  definitions_ += "static constexpr double " + name + "[" + std::to_string(n) + "] = {";
  for (int i = 0; i < n; ++i) definitions_ += (i ? ", " : "") + BlockCode::Real(values[i]);
  definitions_ += "};\n";
  inlined_.ranges.push_back(std::move(range));
  return name;
}

bool InlineTable::AllInlined(int block) const {
  for (int p = 0; p < diagram_.block(block).num_parameters(); ++p)
    if (values_->parameter_tunable(block, p)) return false;
  return true;
}

std::string InlineTable::Parameter(int block, int param) {
  const int n = static_cast<int>(diagram_.block(block).parameter(param).value.size());
  const bool inline_it = values_ && !values_->parameter_tunable(block, param) && n > 0;
  const int index = diagram_.layout(block).param_begin + param;
  if (static_cast<int>(parameter_seen_.size()) <= index) parameter_seen_.resize(index + 1, 0);
  if (parameter_seen_[index] == 0) {
    parameter_seen_[index] = 1;
    ++(inline_it ? inlined_.parameters : inlined_.runtime_parameters);
  }
  if (!inline_it) return "";
  const int offset = diagram_.ParameterOffset(block, param);
  return Array(false, offset, values_->parameter_buffer() + offset, n);
}

std::string InlineTable::RunConstants(int block) {
  const BlockLayout& l = diagram_.layout(block);
  if (!values_ || l.k_size == 0 || !AllInlined(block)) return "";
  return Array(true, l.k_offset, values_->run_constant_buffer() + l.k_offset, l.k_size);
}

namespace {

// One call's statements: the block's kernel call, or a call back into the
// interpreter; inside the block's group's condition when it has one. True
// when they may call the interpreter.
bool WriteCall(const Diagram& diagram, const ScheduledCall& call, int index, InlineTable& inlined,
               std::string& body, std::vector<std::pair<std::string, std::string>>& sources, GeneratedCode& out) {
  const Block& block = diagram.block(call.block);
  const BlockLayout& l = diagram.layout(call.block);
  BlockCode code(diagram, call.block, index, &inlined);
  const bool compiled = call.port >= 0 ? block.EmitOutput(code, call.port) : block.EmitDerivatives(code);
  body += "  // " + CommentText(block.name()) + " (" + CommentText(block.type_name()) + "): " +
          (call.port >= 0 ? CommentText(block.output(call.port).name) : std::string("derivatives")) +
          (compiled ? "" : ", interpreted") + "\n";
  const std::string indent = l.group >= 0 ? "    " : "  ";
  if (l.group >= 0) body += "  if (A[" + std::to_string(l.group) + "]) {\n";
  if (compiled) {
    ++out.compiled_calls;
    for (const std::string& s : code.statements()) body += indent + s + ";\n";
    for (const auto& source : code.sources()) sources.push_back(source);
  } else {
    ++out.interpreted_calls;
    body += indent + code.Interpret() + ";\n";
  }
  if (l.group >= 0) {
    body += "  }";
    if (call.port < 0)  // a gated block's state is frozen
      body += " else {\n    for (int i = 0; i < " + std::to_string(l.x_size) + "; ++i) xdot[" +
              std::to_string(l.x_offset) + " + i] = 0.0;\n  }";
    body += "\n";
  }
  return code.interprets();
}

// The frame's buffers under the short names the calls use. They are
// distinct arrays (the context's, and the solver's x and xdot), which a
// part of compiled calls only tells the compiler (__restrict), so that it
// keeps an output it has just written in a register for the next block;
// a part that calls back into the interpreter, which writes through
// pointers of its own, does not.
std::string Locals(bool restrict) {
  const std::string r = restrict ? "__restrict " : "";
  return "  double* const " + r + "Y = f->outputs;\n"
         "  const double* const " + r + "P = f->parameters;\n"
         "  const double* const " + r + "K = f->constants;\n"
         "  const double* const XD = f->discrete_states;\n"
         "  const double* const M = f->modes;\n"
         "  const char* const A = f->group_active;\n"
         "  const double* const " + r + "x = x_;\n"
         "  double* const " + r + "xdot = xdot_;\n"
         "  (void)Y, (void)P, (void)K, (void)XD, (void)M, (void)A, (void)t, (void)x, (void)xdot;\n";
}

// Calls per function: a compiler's optimiser takes time that grows faster
// than a function's length, so a long schedule is cut into parts of this
// many calls, each a function of its own (a call costs nanoseconds; ten
// thousand calls in one function cost a minute of compiling).
constexpr size_t kCallsPerPart = 128;

}  // namespace

GeneratedCode GenerateCode(const Diagram& diagram, const std::vector<ScheduledCall>& rhs, const Context* values) {
  GeneratedCode out;
  InlineTable inlined(diagram, values);
  std::vector<std::string> parts;
  std::vector<bool> interprets;  // per part: it calls back into the interpreter
  std::vector<std::pair<std::string, std::string>> sources;
  for (size_t i = 0; i < rhs.size(); ++i) {
    if (i % kCallsPerPart == 0) {
      parts.emplace_back();
      interprets.push_back(false);
    }
    if (WriteCall(diagram, rhs[i], static_cast<int>(i), inlined, parts.back(), sources, out)) interprets.back() = true;
  }
  out.inlined = inlined.inlined();

  std::string& s = out.source;
  s = "// Generated by blockflow (docs/compiled.md): do not edit.\n// " +
      std::to_string(diagram.num_blocks()) + " blocks; " +
      std::to_string(out.compiled_calls) + " calls compiled, " + std::to_string(out.interpreted_calls) +
      " interpreted; " + std::to_string(out.inlined.parameters) + " parameters inlined, " +
      std::to_string(out.inlined.runtime_parameters) + " read at run time.\n\n";
  s += "// engine/compiled_abi.h\n";
  s += EmbeddedSource("engine/compiled_abi.h");
  s += "\n// blocks/kernels/kernel.h\n";
  s += EmbeddedSource("blocks/kernels/kernel.h");
  std::set<std::string> written;
  for (const auto& [name, text] : sources) {
    if (!written.insert(name).second) continue;
    s += "\n// " + CommentText(name) + "\n" + text;
  }
  if (!inlined.definitions().empty()) {
    s += "\n// The parameters and run constants the run does not change, inlined.\n";
    s += inlined.definitions();
  }
  s += "\n#define BLOCKFLOW_EXPORT extern \"C\" __attribute__((visibility(\"default\")))\n\n";
  s += "BLOCKFLOW_EXPORT int blockflow_compiled_abi() { return BLOCKFLOW_COMPILED_ABI; }\n";
  const std::string signature = "(const BlockflowFrame* f, double t, const double* x_, double* xdot_)";
  if (parts.size() <= 1) {
    // One part: the entry point is it, one call less per evaluation.
    s += "\nBLOCKFLOW_EXPORT void blockflow_compiled_rhs" + signature + " {\n";
    if (!parts.empty()) s += Locals(!interprets[0]) + parts[0];
    s += "}\n";
    return out;
  }
  for (size_t p = 0; p < parts.size(); ++p) {
    s += "\n// Calls " + std::to_string(p * kCallsPerPart) + " to " +
         std::to_string(std::min(rhs.size(), (p + 1) * kCallsPerPart) - 1) + " of the schedule.\n";
    s += "__attribute__((noinline)) static void part_" + std::to_string(p) + signature + " {\n";
    s += Locals(!interprets[p]) + parts[p] + "}\n";
  }
  s += "\nBLOCKFLOW_EXPORT void blockflow_compiled_rhs" + signature + " {\n";
  for (size_t p = 0; p < parts.size(); ++p) s += "  part_" + std::to_string(p) + "(f, t, x_, xdot_);\n";
  s += "}\n";
  return out;
}

}  // namespace blockflow
