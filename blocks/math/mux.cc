#include "blockflow/blocks/math/mux.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blockflow/blocks/kernels/mux.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

Mux::Mux(std::string name, std::vector<int> widths)
    : Block(std::move(name), "mux"), widths_(std::move(widths)) {
  if (widths_.empty()) throw std::invalid_argument("a mux needs at least one input");
  std::vector<int> inputs;
  long long total = 0;
  for (size_t i = 0; i < widths_.size(); ++i) {
    if (widths_[i] < 1) throw std::invalid_argument("every input width must be >= 1");
    inputs.push_back(DeclareInputPort("u" + std::to_string(i), widths_[i]));
    total += widths_[i];
  }
  DeclareOutputPort("y", ConcatenatedWidth(total), inputs);
}

BlockDescriptor Mux::Describe() {
  BlockDescriptor d;
  d.type = "mux";
  d.summary = "Concatenate signals into one vector";
  d.equations = "y = [u0; u1; ...]";
  d.width_rule = WidthRule::kNone;
  d.params = {{.name = "widths",
               .type = ParamType::kVector,
               .default_value = "[1, 1]",
               .constraint = Constraint::Range(1, kMaxPortWidth),
               .doc = "the width of each input, e.g. [1, 3]"}};
  d.inputs = {{.name = "u0, u1, ...",
               .width = "widths[i]",
               .doc = "one input per entry of widths"}};
  d.outputs = {{.name = "y", .width = "sum(widths)", .doc = "the inputs, one after the other"}};
  return d;
}

std::vector<int> PortWidths(const BlockArgs& args, const std::string& name) {
  std::vector<int> widths;
  for (double w : args.Vector(name)) {
    if (w != std::floor(w) || w < 1 || w > kMaxPortWidth)
      args.Fail(name, ErrorKind::kBadValue,
                "every width must be an integer in [1, " + std::to_string(kMaxPortWidth) + "]");
    widths.push_back(static_cast<int>(w));
  }
  return widths;
}

int ConcatenatedWidth(long long sum_of_widths) {
  if (sum_of_widths > kMaxPortWidth)
    throw std::invalid_argument("the widths add up to " + std::to_string(sum_of_widths) +
                                "; a port is at most " + std::to_string(kMaxPortWidth) + " wide");
  return static_cast<int>(sum_of_widths);
}

std::unique_ptr<Block> Mux::Make(const BlockArgs& args) {
  return std::make_unique<Mux>(args.id(), PortWidths(args, "widths"));
}

void Mux::CalcOutput(const BlockContext& c, int, double* y) const {
  for (size_t k = 0; k < widths_.size(); ++k) y = kernels::MuxPiece(widths_[k], c.input(static_cast<int>(k)), y);
}

bool Mux::EmitOutput(BlockCode& code, int) const {
  code.UseKernel("blocks/kernels/mux.h");
  int offset = 0;
  for (size_t k = 0; k < widths_.size(); ++k) {
    code.Statement("blockflow::kernels::MuxPiece(" + BlockCode::Int(widths_[k]) + ", " +
                   code.input(static_cast<int>(k)) + ", " + code.output(0) + " + " + BlockCode::Int(offset) + ")");
    offset += widths_[k];
  }
  return true;
}

}  // namespace blockflow
