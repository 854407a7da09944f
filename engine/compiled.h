// Compiled diagrams (docs/compiled.md): a diagram's schedule as a shared
// library, made by the C++ compiler the engine was built with and kept in
// a cache, so that a second run of the same diagram does not compile.
//
// The library's key is a digest of its source (which fixes every offset,
// width and block kernel of the schedule, and holds the kernels' text),
// the compiler and its flags, and the engine's version and compiled ABI:
// anything that could change the library's code changes it. The source
// holds the values of the parameters it inlines (GenerateCode), so the
// same diagram structure with the same values of those gives the same key
// whatever the values of the parameters read at run time.
// The cache is $BLOCKFLOW_CACHE_DIR, or $XDG_CACHE_HOME/blockflow, or
// ~/.cache/blockflow; a library is compiled to a file of its own there and
// renamed into place, so that processes compiling the same diagram at once
// never see a partial file. A library found there is loaded only when its
// ABI version and key are the ones expected.
//
// Nothing here may make a run wrong or stop it: when no compiler runs,
// the compiler fails, the cache cannot be written or a cached library is
// unusable, the caller gets no library and one line of warning, and runs
// the diagram through the interpreter.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/codegen.h"
#include "blockflow/engine/compiled_abi.h"
#include "blockflow/engine/diagram.h"

namespace blockflow {

using CompiledRhs = void (*)(const BlockflowFrame*, double, const double*, double*);
using CompiledOde4 = long (*)(const BlockflowFrame*, double, double, long, double*, double*,
                              bool (*)(void*, double, const double*), void*, int*);

// A loaded library; never unloaded (a simulator may still call into it).
struct CompiledDiagram {
  std::string key;
  std::string path;
  CompiledRhs rhs = nullptr;
  CompiledOde4 ode4 = nullptr;  // ode4's steps (OdeSystem::CompiledSteps)
  int compiled_calls = 0;
  int interpreted_calls = 0;
  InlinedValues inlined;       // what it holds as numbers: usable while a context Matches them
  bool from_cache = false;     // loaded without compiling
  double compile_seconds = 0;  // when compiled now
};

// How libraries are made; the defaults come from the build and the
// environment ($BLOCKFLOW_CXX names another compiler).
struct CompilerSettings {
  std::string compiler;
  std::vector<std::string> flags;
  std::string cache_dir;
  static CompilerSettings Default();
};

// The compiled form of `diagram`'s right-hand-side schedule (RhsSchedule),
// from this process's memory, from the cache or compiled now; nullptr after
// a warning (SetCompiledWarningHandler) when it cannot be had. With
// `values`, it inlines the parameters that context does not hold tunable, with
// the values it holds (GenerateCode); without, it reads every parameter at
// run time. Thread-safe; a source is compiled at most once per process,
// and a failure is warned about once.
std::shared_ptr<const CompiledDiagram> GetCompiledDiagram(const Diagram& diagram,
                                                          const CompilerSettings& settings = CompilerSettings::Default(),
                                                          const Context* values = nullptr);

// A library that failed to compile or load: why.
class CompileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `blockflow compile`: writes the library for `diagram` to `library` (and
// its source to `source` when not empty); it reads every parameter at run
// time, so that one library serves any values. Throws CompileError, or
// WriteError when a file cannot be written.
CompiledDiagram CompileDiagramTo(const Diagram& diagram, const std::string& library,
                                 const std::string& source, const CompilerSettings& settings = CompilerSettings::Default());

// Loads the library at `path` for `diagram` (`blockflow run
// --compiled-library`): refused with a CompileError when it is not a
// library, was made for another ABI or for another diagram structure.
std::shared_ptr<const CompiledDiagram> LoadCompiledDiagram(const Diagram& diagram,
                                                           const std::string& path,
                                                           const CompilerSettings& settings = CompilerSettings::Default());

// Where the one-line warnings go (standard error by default, as
// "blockflow: warning: ..."); the previous handler is returned.
using CompiledWarningHandler = std::function<void(const std::string&)>;
CompiledWarningHandler SetCompiledWarningHandler(CompiledWarningHandler handler);

// The key of a source under `settings` (32 hexadecimal digits).
std::string CompiledKey(const std::string& source, const CompilerSettings& settings);

}  // namespace blockflow
