#include "blockflow/blocks/math/demux.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "blockflow/blocks/kernels/demux.h"
#include "blockflow/blocks/math/mux.h"
#include "blockflow/engine/block_code.h"

namespace blockflow {

Demux::Demux(std::string name, std::vector<int> widths)
    : Block(std::move(name), "demux"), widths_(std::move(widths)) {
  if (widths_.empty()) throw std::invalid_argument("a demux needs at least one output");
  for (int w : widths_)
    if (w < 1) throw std::invalid_argument("every output width must be >= 1");
  const long long sum = std::accumulate(widths_.begin(), widths_.end(), 0LL);
  const int u = DeclareInputPort("u", ConcatenatedWidth(sum));
  int offset = 0;
  for (size_t i = 0; i < widths_.size(); ++i) {
    DeclareOutputPort("y" + std::to_string(i), widths_[i], {u});
    offsets_.push_back(offset);
    offset += widths_[i];
  }
}

BlockDescriptor Demux::Describe() {
  BlockDescriptor d;
  d.type = "demux";
  d.summary = "Split a vector into consecutive pieces";
  d.equations = "[y0; y1; ...] = u";
  d.width_rule = WidthRule::kNone;
  d.params = {{.name = "widths",
               .type = ParamType::kVector,
               .default_value = "[1, 1]",
               .constraint = Constraint::Range(1, kMaxPortWidth),
               .doc = "the width of each output, e.g. [1, 3]"}};
  d.inputs = {{.name = "u", .width = "sum(widths)"}};
  d.outputs = {{.name = "y0, y1, ...",
                .width = "widths[i]",
                .doc = "one output per entry of widths"}};
  return d;
}

std::unique_ptr<Block> Demux::Make(const BlockArgs& args) {
  return std::make_unique<Demux>(args.id(), PortWidths(args, "widths"));
}

void Demux::CalcOutput(const BlockContext& c, int port, double* y) const {
  kernels::DemuxOutput(offsets_[port], widths_[port], c.input(0), y);
}

bool Demux::EmitOutput(BlockCode& code, int port) const {
  code.UseKernel("blocks/kernels/demux.h");
  code.Statement("blockflow::kernels::DemuxOutput(" + BlockCode::Int(offsets_[port]) + ", " +
                 BlockCode::Int(widths_[port]) + ", " + code.input(0) + ", " + code.output(port) + ")");
  return true;
}

}  // namespace blockflow
