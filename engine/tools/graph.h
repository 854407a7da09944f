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
// - wires that close a loop are feedback: a wire of a loop that runs to a
//   block nearer the sources (breadth first, from the sources in the
//   diagram's order) feeds back, and between two blocks at one distance
//   only what must to break a loop, so that the order in which a file
//   declares its blocks does not decide. Feedback is reversed for the
//   layout (`dir=back`), so that the forward path keeps its left-to-right
//   order, upright, plant included. A block whose outputs all feed back
//   (an observer) is flipped, inputs on the right and outputs on the left,
//   and sits on the return path, between the blocks it reads and the block
//   it feeds;
// - a wire's width is written beside an end where it runs straight out of
//   its port (its input's, or, for a feedback wire that turns round into
//   its input, its output's), turned off its line, so no wire strikes it;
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
