// The code generator of compiled diagrams (docs/compiled.md): a diagram's
// schedule written as one C++ file.
//
// The file holds engine/compiled_abi.h's frame, the kernels its blocks use
// and the entry points; blockflow_compiled_rhs is one right-hand-side
// evaluation, the calls of RhsSchedule in order, each a block's kernel
// call (Block::EmitOutput, EmitDerivatives) or, for a block without a
// compiled form, a call back into the interpreter. Every offset and width
// is a literal; parameters and run constants are read from the frame.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "blockflow/engine/diagram.h"

namespace blockflow {

// One call of a schedule: output `port` of `block`, or its derivatives
// (port -1).
struct ScheduledCall {
  int block = -1;
  int port = -1;
};

// What one solver evaluation computes, in order: Diagram::rhs_outputs(),
// each continuous-state block's derivatives right after the last of those
// outputs that it reads or owns (so that one pass computes a block's
// outputs and derivatives together). The simulator and the generator both
// follow it.
std::vector<ScheduledCall> RhsSchedule(const Diagram& diagram);

struct GeneratedCode {
  std::string source;         // the C++ file, without the key's entry point
  int compiled_calls = 0;     // calls with a compiled form
  int interpreted_calls = 0;  // calls back into the interpreter
};

// The file for `diagram`'s schedule `rhs`. Block ids and types appear in
// its comments only (CommentText).
GeneratedCode GenerateCode(const Diagram& diagram, const std::vector<ScheduledCall>& rhs);

// `text` made safe to stand in a // comment of generated code: printable
// ASCII stays, except '%' and '\' (a backslash at a line's end would
// continue the comment onto the next line); every other byte (a line
// break, a control character, a byte of UTF-8) is written %HH.
std::string CommentText(std::string_view text);

// `text` as a C++ string literal that reads back as exactly that text:
// printable ASCII as itself except '"', '\' and '?' (escaped), every other
// byte as a three-digit octal escape (which, unlike \x, ends after three
// digits, so that a following digit is not swallowed).
std::string CppStringLiteral(std::string_view text);

}  // namespace blockflow
