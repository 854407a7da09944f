// Pictures of diagrams through Graphviz (`blockflow graph`).
//
// The DOT text is written here; the layout is Graphviz's `dot`, called, not
// reimplemented. The picture reads as a control diagram, left to right:
//
// - a block is a box: its input ports as slots on its left, its outputs on
//   its right, and in the middle its id, its type and when it runs;
// - continuous blocks are white with a solid border; discrete blocks are
//   filled with the colour of their rate and show their period
//   ("Ts = 0.02 s"); constant blocks are grey and dashed; blocks that hold
//   an output inherited from several rates are dotted;
// - a wire is labelled with its width;
// - wires that close a loop are feedback: they are found by a depth-first
//   walk from the sources in the diagram's order, and reversed for the
//   layout (`dir=back`), so that the forward path keeps its left-to-right
//   order. A block whose outputs all feed back (an observer) is flipped,
//   inputs on the right and outputs on the left, and sits under the forward
//   path, between the blocks it reads and the block it feeds;
// - the blocks of a subsystem instance are a cluster, labelled with the
//   instance and its file.
#pragma once

#include <stdexcept>
#include <string>

#include "blockflow/engine/load/loader.h"

namespace blockflow {

// The DOT text of a loaded diagram.
std::string DiagramDot(const LoadedDiagram& loaded);

// Thrown when a program the picture needs (dot) is not installed.
class MissingProgram : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `dot` to `out`: the text itself for .dot, or dot's rendering for
// .svg and .png. Throws InputError for another extension, MissingProgram
// when dot is not installed, and std::runtime_error when dot fails.
void WriteGraph(const std::string& dot, const std::string& out);

// True when Graphviz's dot can be run.
bool HaveDot();

}  // namespace blockflow
