// The code generator of compiled diagrams (docs/compiled.md): a diagram's
// schedule written as one C++ file.
//
// The file holds engine/compiled_abi.h's frame, the kernels its blocks use
// and the entry points; blockflow_compiled_rhs is one right-hand-side
// evaluation, the calls of RhsSchedule in order, each a block's kernel
// call (Block::EmitOutput, EmitDerivatives) or, for a block without a
// compiled form, a call back into the interpreter. Every offset and width
// is a literal. A parameter is a number in the code too (inlined) unless
// the run may change it; the others, and the run constants derived from
// them, are read from the frame (docs/compiled.md#inlined-parameters).
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <utility>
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
// each continuous-state block's derivatives after the last of those
// outputs that it reads or owns, at the end of that output's block's run
// of outputs (the block's own first), so that a block's outputs and
// derivatives come together, for one call of the interpreter. The
// simulator and the generator both follow it.
std::vector<ScheduledCall> RhsSchedule(const Diagram& diagram);

class Context;

// The values a generated file holds as numbers: ranges of the context's
// parameter buffer (Context::parameter_buffer) and run-constant buffer. A
// run may use the library only while the context holds the same values,
// bit for bit (Matches), which the simulator checks when a run starts.
struct InlinedValues {
  struct Range {
    bool run_constants = false;  // of the run-constant buffer, else of the parameter buffer
    int offset = 0;
    std::vector<double> values;
  };
  std::vector<Range> ranges;
  int parameters = 0;          // parameters inlined
  int runtime_parameters = 0;  // parameters the code reads from the frame

  bool Matches(const Context& context) const;
};

struct GeneratedCode {
  std::string source;         // the C++ file, without the key's entry point
  int compiled_calls = 0;     // calls with a compiled form
  int interpreted_calls = 0;  // calls back into the interpreter
  InlinedValues inlined;
};

// The file for `diagram`'s schedule `rhs`. Block ids and types appear in
// its comments only (CommentText). With `values`, each parameter that the
// calls read and that `values` does not hold tunable (Context::parameter_tunable:
// a sweep's axes, a tuned gain, a --set value) is written as the number
// `values` holds, and so are the run constants of a block all of whose
// parameters are; without, every parameter and run constant is read from
// the frame, and the library serves any values.
GeneratedCode GenerateCode(const Diagram& diagram, const std::vector<ScheduledCall>& rhs,
                           const Context* values = nullptr);

// What GenerateCode inlines, for the BlockCode of each call: the accessors'
// expression for a parameter or for run constants is the name of a static
// array of the file when their values are inlined, and an output's is a
// local array of its part's function when only compiled calls of that
// part read it (KeepLocal).
class InlineTable {
 public:
  InlineTable(const Diagram& diagram, const Context* values) : diagram_(diagram), values_(values) {}
  // The array for block `block`'s parameter `param`, or its run constants;
  // empty when they are read from the frame.
  std::string Parameter(int block, int param);
  std::string RunConstants(int block);
  // The output at `offset` of the output buffer lives in "L<offset>", a
  // local array of the part's function, and is not written to the frame.
  void KeepLocal(int offset) { local_.insert(offset); }
  std::string Local(int offset) const {
    return local_.count(offset) ? "L" + std::to_string(offset) : std::string();
  }
  // The arrays' definitions, for the top of the file.
  const std::string& definitions() const { return definitions_; }
  const InlinedValues& inlined() const { return inlined_; }

 private:
  std::string Array(bool run_constants, int offset, const double* values, int n);
  bool AllInlined(int block) const;

  const Diagram& diagram_;
  const Context* values_;
  std::string definitions_;
  InlinedValues inlined_;
  std::vector<char> parameter_seen_;         // by the block's param_begin + param: counted
  std::set<std::pair<bool, int>> defined_;  // the arrays written: (run constants, offset)
  std::set<int> local_;                     // KeepLocal's offsets
};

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
