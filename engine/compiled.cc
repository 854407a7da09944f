#include "blockflow/engine/compiled.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <mutex>
#include <random>

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"

#ifndef BLOCKFLOW_CXX_COMPILER
#define BLOCKFLOW_CXX_COMPILER "c++"
#endif
#ifndef BLOCKFLOW_VERSION
#define BLOCKFLOW_VERSION "0"
#endif

namespace blockflow {

namespace {

std::mutex warning_mutex;
CompiledWarningHandler& WarningHandler() {
  static CompiledWarningHandler handler = [](const std::string& line) {
    std::cerr << "blockflow: warning: " << line << "\n";
  };
  return handler;
}
void Warn(const std::string& line) {
  std::lock_guard lock(warning_mutex);
  if (WarningHandler()) WarningHandler()(line);
}

std::string EnvOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

// FNV-1a, 64 bits, from a given basis.
uint64_t Fnv(std::string_view text, uint64_t h) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// The first lines of a compiler's complaint, on one line.
std::string FirstLines(const std::string& text, size_t max_chars = 300) {
  std::string out;
  for (char c : text) {
    if (out.size() >= max_chars) return out + " ...";
    out += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The source with its key's entry point.
std::string KeyedSource(const std::string& source, const std::string& key) {
  return source + "\nBLOCKFLOW_EXPORT const char* blockflow_compiled_key() { return \"" + key + "\"; }\n";
}

// A diagram's generated code, its key, and the text compiled (the code with
// its key's entry point).
struct KeyedCode {
  GeneratedCode code;
  std::string key;
  std::string text;
};
KeyedCode Generate(const Diagram& diagram, const CompilerSettings& settings, const Context* values = nullptr) {
  KeyedCode k{GenerateCode(diagram, RhsSchedule(diagram), values), "", ""};
  k.key = CompiledKey(k.code.source, settings);
  k.text = KeyedSource(k.code.source, k.key);
  return k;
}

// A name no other process or thread picks: pid, counter and randomness.
std::string UniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  char text[64];
  std::snprintf(text, sizeof text, ".%ld.%u.%08x", static_cast<long>(::getpid()), counter++, rd());
  return text;
}

// Compiles `source` into the library `output`. Throws CompileError.
double Compile(const std::string& source, const std::string& output, const CompilerSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  TemporaryDirectory dir("blockflow_compile");
  const std::string cc = dir.File("diagram.cc");
  WriteFileAtomically(cc, source);
  std::vector<std::string> argv = {settings.compiler};
  argv.insert(argv.end(), settings.flags.begin(), settings.flags.end());
  argv.insert(argv.end(), {"-o", output, cc});
  const ProgramResult r = RunProgram(argv);
  if (!r.ok()) {
    std::remove(output.c_str());
    if (r.exit_code < 0)
      throw CompileError("the compiler " + settings.compiler + " could not be run: " + FirstLines(r.error));
    throw CompileError("the compiler " + settings.compiler + " failed (exit " + std::to_string(r.exit_code) +
                       "): " + FirstLines(r.error));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Compiles `text` into a file of its own beside `library` and renames it
// over `library` when it is whole (only its owner may write it, whatever
// the umask: Untrusted). Returns the compiler's time. Throws CompileError,
// or WriteError when the rename fails.
double CompileInPlace(const std::string& text, const std::string& library, const CompilerSettings& settings) {
  const std::string temp = library + UniqueSuffix() + ".tmp";
  const double seconds = Compile(text, temp, settings);
  ::chmod(temp.c_str(), 0755);
  if (::rename(temp.c_str(), library.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp.c_str());
    throw WriteError(library, why);
  }
  return seconds;
}

// Loads `path` into `d` and checks its entry points. Throws CompileError.
void Load(const std::string& path, const std::string& key, CompiledDiagram& d) {
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = ::dlerror();
    throw CompileError("'" + path + "' is not a loadable library: " + FirstLines(e ? e : "dlopen failed"));
  }
  auto fail = [&](const std::string& why) {
    ::dlclose(handle);
    throw CompileError("'" + path + "' " + why);
  };
  auto abi = reinterpret_cast<int (*)()>(::dlsym(handle, "blockflow_compiled_abi"));
  auto key_of = reinterpret_cast<const char* (*)()>(::dlsym(handle, "blockflow_compiled_key"));
  auto rhs = reinterpret_cast<CompiledRhs>(::dlsym(handle, "blockflow_compiled_rhs"));
  auto ode4 = reinterpret_cast<CompiledOde4>(::dlsym(handle, "blockflow_compiled_ode4"));
  if (!abi || !key_of || !rhs) fail("is not a compiled diagram (it lacks blockflow_compiled_abi, _key or _rhs)");
  if (abi() != BLOCKFLOW_COMPILED_ABI)
    fail("was compiled for ABI version " + std::to_string(abi()) + ", not " +
         std::to_string(BLOCKFLOW_COMPILED_ABI));
  if (!ode4) fail("is not a compiled diagram of ABI version " + std::to_string(BLOCKFLOW_COMPILED_ABI) +
                  " (it lacks blockflow_compiled_ode4)");
  const char* k = key_of();
  if (!k || std::strlen(k) != key.size() || key != k)
    fail("was compiled from another diagram structure (key " + CommentText(k ? std::string(k).substr(0, 40) : "") +
         ", expected " + key + ")");
  // Never unloaded: simulators hold its functions.
  d.rhs = rhs;
  d.ode4 = ode4;
}

bool MakeDirectories(const std::string& dir) {
  std::string partial;
  for (size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || (dir[i] == '/' && i > 0)) {
      partial = dir.substr(0, i);
      if (::mkdir(partial.c_str(), 0700) != 0 && errno != EEXIST) return false;
    }
  }
  struct stat st;
  return ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

struct Memo {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const CompiledDiagram>> done;  // nullptr: failed
};
Memo& TheMemo() {
  static Memo memo;
  return memo;
}

std::shared_ptr<CompiledDiagram> Describe(const GeneratedCode& code, const std::string& key,
                                          const std::string& path) {
  auto d = std::make_shared<CompiledDiagram>();
  d->key = key;
  d->path = path;
  d->compiled_calls = code.compiled_calls;
  d->interpreted_calls = code.interpreted_calls;
  d->inlined = code.inlined;
  return d;
}

// A cache directory, or a library in it, that another user could have
// written is not trusted: loading a library runs its code. Empty when
// `path` is the user's own and only the user may write it.
std::string Untrusted(const std::string& path, const char* what) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return "";
  if (st.st_uid != ::geteuid())
    return std::string("the ") + what + " '" + path + "' belongs to another user";
  if (st.st_mode & (S_IWGRP | S_IWOTH))
    return std::string("the ") + what + " '" + path + "' may be written by other users";
  return "";
}

// From the cache, or compiled into it. Throws CompileError or WriteError.
std::shared_ptr<const CompiledDiagram> FromCache(const KeyedCode& k, const CompilerSettings& settings) {
  const std::string& key = k.key;
  if (settings.cache_dir.empty()) throw CompileError("no cache directory (set BLOCKFLOW_CACHE_DIR or HOME)");
  if (!MakeDirectories(settings.cache_dir))
    throw CompileError("the cache directory '" + settings.cache_dir + "' cannot be made: " + std::strerror(errno));
  if (std::string why = Untrusted(settings.cache_dir, "cache directory"); !why.empty()) throw CompileError(why);
  const std::string library = settings.cache_dir + "/" + key + ".so";
  auto d = Describe(k.code, key, library);
  if (::access(library.c_str(), F_OK) == 0) {
    try {
      if (std::string why = Untrusted(library, "library"); !why.empty()) throw CompileError(why);
      Load(library, key, *d);
      d->from_cache = true;
      return d;
    } catch (const CompileError& e) {
      Warn(std::string("ignoring the cached library: ") + e.what() + "; compiling it again");
      std::remove(library.c_str());
    }
  }
  if (::access(settings.cache_dir.c_str(), W_OK) != 0)
    throw CompileError("the cache directory '" + settings.cache_dir + "' is not writable");
  d->compile_seconds = CompileInPlace(k.text, library, settings);
  WriteFileAtomically(settings.cache_dir + "/" + key + ".cc", k.text);
  Load(library, key, *d);
  return d;
}

}  // namespace

CompilerSettings CompilerSettings::Default() {
  CompilerSettings s;
  s.compiler = EnvOr("BLOCKFLOW_CXX", BLOCKFLOW_CXX_COMPILER);
  // The engine's own floating point: no contraction into fused
  // multiply-adds, no reassociation, so that a kernel gives the numbers it
  // gives in the interpreter.
  s.flags = {"-std=c++20", "-O2", "-fPIC", "-shared", "-fvisibility=hidden", "-ffp-contract=off", "-w"};
  std::string xdg = EnvOr("XDG_CACHE_HOME", "");
  std::string home = EnvOr("HOME", "");
  s.cache_dir = EnvOr("BLOCKFLOW_CACHE_DIR",
                      !xdg.empty() ? xdg + "/blockflow" : !home.empty() ? home + "/.cache/blockflow" : "");
  return s;
}

std::string CompiledKey(const std::string& source, const CompilerSettings& settings) {
  std::string salt = std::string("blockflow ") + BLOCKFLOW_VERSION + " abi " + std::to_string(BLOCKFLOW_COMPILED_ABI) +
                     "\n" + settings.compiler;
  for (const std::string& f : settings.flags) salt += " " + f;
  salt += "\n";
  const uint64_t a = Fnv(source, Fnv(salt, 0xcbf29ce484222325ULL));
  const uint64_t b = Fnv(source, Fnv(salt, 0x84222325cbf29ce4ULL ^ 0x9e3779b97f4a7c15ULL));
  char text[40];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return text;
}

std::shared_ptr<const CompiledDiagram> GetCompiledDiagram(const Diagram& diagram,
                                                          const CompilerSettings& settings, const Context* values) {
  const KeyedCode k = Generate(diagram, settings, values);
  const std::string memo_key = k.key + "\n" + settings.cache_dir;
  Memo& memo = TheMemo();
  // One lock for the whole: threads of one sweep wait for the one compile.
  std::lock_guard lock(memo.mutex);
  if (auto it = memo.done.find(memo_key); it != memo.done.end()) return it->second;
  std::shared_ptr<const CompiledDiagram> result;
  try {
    result = FromCache(k, settings);
  } catch (const std::exception& e) {
    Warn(std::string("cannot compile the diagram, so it runs interpreted: ") + e.what());
  }
  memo.done[memo_key] = result;
  return result;
}

CompiledDiagram CompileDiagramTo(const Diagram& diagram, const std::string& library,
                                 const std::string& source, const CompilerSettings& settings) {
  const KeyedCode k = Generate(diagram, settings);
  PrepareOutputFile(library, {});
  CompiledDiagram d = *Describe(k.code, k.key, library);
  d.compile_seconds = CompileInPlace(k.text, library, settings);
  if (!source.empty()) WriteFileAtomically(source, k.text);
  return d;
}

std::shared_ptr<const CompiledDiagram> LoadCompiledDiagram(const Diagram& diagram,
                                                           const std::string& path,
                                                           const CompilerSettings& settings) {
  const KeyedCode k = Generate(diagram, settings);
  auto d = Describe(k.code, k.key, path);
  // dlopen looks a name without a slash up on the library path.
  const std::string where = path.find('/') == std::string::npos ? "./" + path : path;
  Load(where, k.key, *d);
  d->from_cache = true;
  return d;
}

CompiledWarningHandler SetCompiledWarningHandler(CompiledWarningHandler handler) {
  std::lock_guard lock(warning_mutex);
  CompiledWarningHandler old = std::move(WarningHandler());
  WarningHandler() = std::move(handler);
  return old;
}

}  // namespace blockflow
