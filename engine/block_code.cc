#include "blockflow/engine/block_code.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "blockflow/engine/codegen.h"

namespace blockflow {

namespace {
std::string At(const char* base, int offset) { return "(" + std::string(base) + " + " + std::to_string(offset) + ")"; }
}  // namespace

std::string BlockCode::input(int port) const {
  const int offset = diagram_.InputSourceOffset(block_, port);
  if (inlined_)
    if (std::string name = inlined_->Local(offset); !name.empty()) return name;
  return At("Y", offset);
}
std::string BlockCode::output(int port) const {
  const int offset = diagram_.OutputOffset({block_, port});
  if (inlined_)
    if (std::string name = inlined_->Local(offset); !name.empty()) return name;
  return At("Y", offset);
}
std::string BlockCode::parameter(int index) const {
  if (inlined_)
    if (std::string name = inlined_->Parameter(block_, index); !name.empty()) return name;
  return At("P", diagram_.ParameterOffset(block_, index));
}
std::string BlockCode::run_constants() const {
  if (inlined_)
    if (std::string name = inlined_->RunConstants(block_); !name.empty()) return name;
  return At("K", diagram_.layout(block_).k_offset);
}
std::string BlockCode::discrete_state() const { return At("XD", diagram_.layout(block_).xd_offset); }
std::string BlockCode::state() const { return At("x", diagram_.layout(block_).x_offset); }
std::string BlockCode::derivative() const { return At("xdot", diagram_.layout(block_).x_offset); }

std::string BlockCode::mode() const { return At("M", diagram_.layout(block_).mode_offset); }

std::string BlockCode::Int(long long value) {
  // The most negative value has no positive literal.
  if (value == std::numeric_limits<long long>::min()) return "(-9223372036854775807LL - 1)";
  return std::to_string(value) + (value > 2147483647LL || value < -2147483647LL ? "LL" : "");
}

std::string BlockCode::Real(double value) {
  if (value != value) return "(__builtin_nan(\"\"))";
  if (value == __builtin_inf()) return "(__builtin_inf())";
  if (value == -__builtin_inf()) return "(-__builtin_inf())";
  char text[64];
  std::snprintf(text, sizeof text, "%a", value);
  return "(" + std::string(text) + ")";
}

std::string BlockCode::Interpret() {
  if (call_ < 0) throw std::logic_error("BlockCode::Interpret outside a schedule");
  interprets_ = true;
  return "f->interpret(f->simulator, " + std::to_string(call_) + ", t, x, xdot)";
}

void BlockCode::UseKernel(std::string_view path) {
  for (std::string_view include : EmbeddedIncludes(path)) UseKernel(include);
  std::string_view text = EmbeddedSource(path);
  if (text.empty()) throw std::logic_error("no kernel header " + std::string(path) + " is built into the engine");
  sources_.emplace_back(std::string(path), std::string(text));
}

void BlockCode::UseSource(std::string name, std::string text) { sources_.emplace_back(std::move(name), std::move(text)); }

}  // namespace blockflow
