// What a block writes to give itself a compiled form (docs/compiled.md).
//
// The code generator hands each block of the schedule a BlockCode for one
// call (an output port, or its derivatives). The block answers with one or
// more statements that call its kernel: a function in a self-contained
// header (blocks/kernels/), which the block's own Calc methods call as
// well, so that the interpreter and the compiled schedule run the same code
// and give the same numbers. The accessors give C++ expressions for what
// the kernel reads and writes, at the offsets the diagram fixed. A
// parameter (and a block's run constants) is an array of numbers in the
// file when the code generator inlines it, and otherwise read at run time,
// so that a sweep or a tuner changes it without compiling again
// (InlineTable, engine/codegen.h); the block writes the same call either
// way.
//
// Nothing from the diagram's text reaches the statements: the accessors
// write numbers only, and Int, Real and Bool format the block's own
// structure (its widths, its order). A block id appears in the generated
// file only in comments, written through CommentText (engine/codegen.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "blockflow/engine/diagram.h"

namespace blockflow {

class InlineTable;

class BlockCode {
 public:
  // `call` is the call's index in the schedule; `inlined`, what the file
  // holds as numbers (none when nullptr).
  BlockCode(const Diagram& diagram, int block, int call = -1, InlineTable* inlined = nullptr)
      : diagram_(diagram), block_(block), call_(call), inlined_(inlined) {}

  // Pointers (const double* or double*) into the frame.
  std::string input(int port) const;      // what drives input `port` (zeros when unconnected)
  std::string output(int port) const;     // output `port`
  std::string parameter(int index) const;
  std::string run_constants() const;
  std::string discrete_state() const;
  std::string mode() const;
  // The continuous state and its derivative (in a derivatives call).
  std::string state() const;
  std::string derivative() const;
  // The simulated time, a double.
  static std::string time() { return "t"; }

  // Literals: an int, a double written so that it reads back exactly
  // (hexadecimal floating point), a bool.
  static std::string Int(long long value);
  static std::string Real(double value);
  static std::string Bool(bool value) { return value ? "true" : "false"; }

  // The kernel header at `path` ("blocks/kernels/gain.h"), one of the
  // headers built into the engine (EmbeddedSource); its text is written
  // once at the top of the generated file, after the kernels it includes.
  // Throws std::logic_error when
  // the engine has no such header (a bug of the block).
  void UseKernel(std::string_view path);
  // Source text of the caller's own (a plugin's kernel), under a name that
  // identifies it; written once, like a kernel.
  void UseSource(std::string name, std::string text);
  // One statement (without the semicolon's newline).
  void Statement(std::string text) { statements_.push_back(std::move(text)); }
  // A statement that runs this call through the interpreter instead (the
  // block's Calc method, which may throw): for a kernel that finds what it
  // cannot compute (an input outside a function's domain) and leaves the
  // block to say so.
  std::string Interpret();
  bool interprets() const { return interprets_; }

  const std::vector<std::string>& statements() const { return statements_; }
  const std::vector<std::pair<std::string, std::string>>& sources() const { return sources_; }

 private:
  const Diagram& diagram_;
  int block_;
  int call_;
  InlineTable* inlined_;
  bool interprets_ = false;
  std::vector<std::string> statements_;
  std::vector<std::pair<std::string, std::string>> sources_;
};

// The text of a header built into the engine for generated code (the
// kernels of blocks/kernels/ and engine/compiled_abi.h), by its path in
// the source tree, without its #pragma once; empty when there is none.
std::string_view EmbeddedSource(std::string_view path);
// The kernels the kernel header at `path` includes (but kernel.h), whose
// text must come before its own.
std::vector<std::string_view> EmbeddedIncludes(std::string_view path);

}  // namespace blockflow
