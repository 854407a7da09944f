#include "blockflow/engine/codegen.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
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
  // Derivatives wait until the end of a block's run of outputs, so that
  // its calls stay together (the interpreter batches them: Block::
  // RhsBatchFor); a derivative writes only its own xdot, so when it
  // comes after what it reads does not change a number.
  std::vector<int> pending;
  for (size_t i = 0; i < rhs.size(); ++i) {
    calls.push_back({rhs[i].block, rhs[i].port});
    pending.insert(pending.end(), after[i + 1].begin(), after[i + 1].end());
    if (i + 1 < rhs.size() && rhs[i + 1].block == rhs[i].block) continue;
    // The block's own derivatives first, right after its outputs.
    for (int b : pending)
      if (b == rhs[i].block) calls.push_back({b, -1});
    for (int b : pending)
      if (b != rhs[i].block) calls.push_back({b, -1});
    pending.clear();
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

// The block's compiled form of `call` into `code` (Block::EmitOutput,
// EmitDerivatives); false when it has none.
bool Emit(const Block& block, const ScheduledCall& call, BlockCode& code) {
  return call.port >= 0 ? block.EmitOutput(code, call.port) : block.EmitDerivatives(code);
}

// One call's statements: the block's kernel call, or a call back into the
// interpreter; inside the block's group's condition when it has one. True
// when they may call the interpreter.
bool WriteCall(const Diagram& diagram, const ScheduledCall& call, int index, InlineTable& inlined,
               std::string& body, std::vector<std::pair<std::string, std::string>>& sources, GeneratedCode& out) {
  const Block& block = diagram.block(call.block);
  const BlockLayout& l = diagram.layout(call.block);
  BlockCode code(diagram, call.block, index, &inlined);
  const bool compiled = Emit(block, call, code);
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

// ode4's steps with the schedule inlined (engine/compiled_abi.h): the
// expressions of solvers/rk4_integrator.cc, in its order, so that the
// numbers are the integrator's; a step whose new state is not all finite
// (a derivative that was not, or an overflow) is not taken, and the
// integrator takes it again through the simulator, which says what failed;
// after each step but the last, `after_step` (the integrator's crossing
// check) may stop the loop there.
// Small states live in arrays of the function, which the compiler may keep
// in registers; large ones in `work`.
std::string Ode4Loop(int n) {
  const std::string N = std::to_string(std::max(n, 1));
  const bool local = n <= 64;
  // Twice: without a check between steps the compiler may keep the state
  // in registers from one step to the next, which a call between them
  // (that may read it) forbids.
  std::string s = "\ntemplate <bool kCheck>\n"
                  "static inline long Ode4Steps(const BlockflowFrame* f, double t0, double h, long steps, double* x_, "
                  "double* work, bool (*after_step)(void*, double, const double*), void* context, int* stopped) {\n";
  s += "  constexpr int n = " + std::to_string(n) + ";\n";
  s += "  double* const __restrict x = x_;\n";
  if (local) {
    s += "  (void)work;\n  double k1[" + N + "], k2[" + N + "], k3[" + N + "], k4[" + N + "], tmp[" + N + "], next[" + N +
         "];\n";
  } else {
    s += "  double* const __restrict k1 = work;\n  double* const __restrict k2 = work + n;\n"
         "  double* const __restrict k3 = work + 2 * n;\n  double* const __restrict k4 = work + 3 * n;\n"
         "  double* const __restrict tmp = work + 4 * n;\n  double* const __restrict next = work + 5 * n;\n";
  }
  s += "  for (long k = 0; k < steps; ++k) {\n"
       "    const double t = t0 + static_cast<double>(k) * h;\n"
       "    schedule(f, t, x, k1);\n"
       "    for (int i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];\n"
       "    schedule(f, t + 0.5 * h, tmp, k2);\n"
       "    for (int i = 0; i < n; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];\n"
       "    schedule(f, t + 0.5 * h, tmp, k3);\n"
       "    for (int i = 0; i < n; ++i) tmp[i] = x[i] + h * k3[i];\n"
       "    schedule(f, t + h, tmp, k4);\n"
       "    double probe = 0.0;  // 0 * v is NaN exactly when v is not finite\n"
       "    for (int i = 0; i < n; ++i) {\n"
       "      next[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);\n"
       "      probe += 0.0 * next[i];\n"
       "    }\n"
       "    if (probe != probe) return k;\n"
       "    for (int i = 0; i < n; ++i) x[i] = next[i];\n"
       "    if (kCheck && k + 1 < steps && after_step(context, t + h, x)) {\n"
       "      *stopped = 1;\n"
       "      return k + 1;\n"
       "    }\n"
       "  }\n"
       "  return steps;\n"
       "}\n";
  s += "\nBLOCKFLOW_EXPORT long blockflow_compiled_ode4(const BlockflowFrame* f, double t0, double h, long steps, "
       "double* x, double* work, bool (*after_step)(void*, double, const double*), void* context, int* stopped) {\n"
       "  return after_step ? Ode4Steps<true>(f, t0, h, steps, x, work, after_step, context, stopped)\n"
       "                    : Ode4Steps<false>(f, t0, h, steps, x, work, after_step, context, stopped);\n"
       "}\n";
  return s;
}

// Calls per function: a compiler's optimiser takes time that grows faster
// than a function's length, so a long schedule is cut into parts of this
// many calls, each a function of its own (a call costs nanoseconds; ten
// thousand calls in one function cost a minute of compiling).
constexpr size_t kCallsPerPart = 128;

// The outputs that live in local arrays of their part's function
// (InlineTable::KeepLocal), per part: written by a compiled call that
// never calls the interpreter, of a block in no conditional subsystem, and
// read (as an input of the reader's block, whatever the call) only by such
// calls after it in the same part. Nothing else reads them from the frame
// before it is written again: a major step computes every output itself,
// and so does a zero-crossing evaluation for the outputs it reads. A dry
// run of every call's Emit says which calls are compiled.
// Each part's (offset, width).
std::vector<std::vector<std::pair<int, int>>> KeepLocal(const Diagram& diagram, const std::vector<ScheduledCall>& rhs,
                                                        InlineTable& inlined) {
  const size_t n = rhs.size();
  std::vector<char> clean(n, 0);  // compiled, and never calls the interpreter
  {
    InlineTable dry(diagram, nullptr);
    for (size_t i = 0; i < n; ++i) {
      BlockCode code(diagram, rhs[i].block, static_cast<int>(i), &dry);
      clean[i] = Emit(diagram.block(rhs[i].block), rhs[i], code) && !code.interprets();
    }
  }
  std::map<int, size_t> writer;  // output offset -> the call that writes it
  for (size_t i = 0; i < n; ++i)
    if (rhs[i].port >= 0 && clean[i] && diagram.layout(rhs[i].block).group < 0)
      writer[diagram.OutputOffset({rhs[i].block, rhs[i].port})] = i;
  for (size_t j = 0; j < n; ++j) {
    const int b = rhs[j].block;
    for (int in = 0; in < diagram.block(b).num_inputs(); ++in) {
      auto w = writer.find(diagram.InputSourceOffset(b, in));
      if (w == writer.end()) continue;
      if (!clean[j] || j <= w->second || j / kCallsPerPart != w->second / kCallsPerPart) writer.erase(w);
    }
  }
  std::vector<std::vector<std::pair<int, int>>> locals((n + kCallsPerPart - 1) / kCallsPerPart);
  for (const auto& [offset, i] : writer) {
    inlined.KeepLocal(offset);
    locals[i / kCallsPerPart].emplace_back(offset, diagram.block(rhs[i].block).output(rhs[i].port).width);
  }
  return locals;
}

}  // namespace

GeneratedCode GenerateCode(const Diagram& diagram, const std::vector<ScheduledCall>& rhs, const Context* values) {
  GeneratedCode out;
  InlineTable inlined(diagram, values);
  const std::vector<std::vector<std::pair<int, int>>> locals = KeepLocal(diagram, rhs, inlined);
  std::vector<std::string> parts;
  std::vector<bool> interprets;  // per part: it calls back into the interpreter
  std::vector<std::pair<std::string, std::string>> sources;
  for (size_t i = 0; i < rhs.size(); ++i) {
    if (i % kCallsPerPart == 0) {
      parts.emplace_back();
      interprets.push_back(false);
      for (const auto& [offset, width] : locals[i / kCallsPerPart])
        parts.back() += "  double L" + std::to_string(offset) + "[" + std::to_string(width) + "];\n";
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
  // The schedule, inlined where the solver's loop below calls it.
  if (parts.size() <= 1) {
    // One part: it is the schedule, one call less per evaluation.
    s += "\n__attribute__((always_inline)) static inline void schedule" + signature + " {\n";
    if (!parts.empty()) s += Locals(!interprets[0]) + parts[0];
    s += "}\n";
  } else {
    for (size_t p = 0; p < parts.size(); ++p) {
      s += "\n// Calls " + std::to_string(p * kCallsPerPart) + " to " +
           std::to_string(std::min(rhs.size(), (p + 1) * kCallsPerPart) - 1) + " of the schedule.\n";
      s += "__attribute__((noinline)) static void part_" + std::to_string(p) + signature + " {\n";
      s += Locals(!interprets[p]) + parts[p] + "}\n";
    }
    s += "\nstatic inline void schedule" + signature + " {\n";
    for (size_t p = 0; p < parts.size(); ++p) s += "  part_" + std::to_string(p) + "(f, t, x_, xdot_);\n";
    s += "}\n";
  }
  s += "\nBLOCKFLOW_EXPORT void blockflow_compiled_rhs" + signature + " { schedule(f, t, x_, xdot_); }\n";
  s += Ode4Loop(diagram.num_continuous_states());
  return out;
}

}  // namespace blockflow
