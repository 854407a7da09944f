// Text from a diagram reaches generated code only through CommentText and
// CppStringLiteral (engine/codegen.h); hostile block ids compile and run.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <memory>

#include "blockflow/blocks/continuous/transfer_function.h"
#include "blockflow/blocks/sources/step.h"
#include "blockflow/engine/codegen.h"
#include "blockflow/engine/compiled.h"
#include "blockflow/engine/diagram_builder.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {
namespace {

using namespace std::string_literals;

// Ids no loader would accept, but the C++ API and a plugin's type names can
// hold: line breaks (which would end a // comment), a backslash at the end
// (which would continue it onto the next line), a comment's end, a
// preprocessor line, quotes, NUL, tabs, UTF-8 and a right-to-left override.
const std::vector<std::string> kHostile = {
    "a\nb",          "line\r\n#error injected", "ends with \\", "x\\\n#error continued",
    "*/ #error boom", "\"quoted\" 'single'",   "nul\0inside"s,  "tab\there",
    "\xe2\x80\xae" "rtl", "caf\xc3\xa9",       "%41 percent",   "trigraph ??/",
    "",
};

TEST(CommentTextTest, KeepsPrintableAsciiAndEncodesTheRest) {
  EXPECT_EQ(CommentText("tf_1 (transfer_function)"), "tf_1 (transfer_function)");
  EXPECT_EQ(CommentText("a\nb"), "a%0Ab");
  EXPECT_EQ(CommentText("back\\slash"), "back%5Cslash");
  EXPECT_EQ(CommentText("50%"), "50%25");
  EXPECT_EQ(CommentText("nul\0x"s), "nul%00x");
  EXPECT_EQ(CommentText("caf\xc3\xa9"), "caf%C3%A9");
  for (const std::string& id : kHostile) {
    const std::string c = CommentText(id);
    for (unsigned char ch : c) {
      EXPECT_TRUE(ch >= 0x20 && ch < 0x7f && ch != '\\') << "'" << c << "' from a hostile id";
    }
  }
}

TEST(CppStringLiteralTest, ACompiledLiteralReadsBackAsTheText) {
  // Each hostile text as a literal, compiled, loaded and read back.
  TemporaryDirectory dir("blockflow_literal_test");
  std::string source = "extern \"C\" const char* text(int i, int* n) {\n  static const struct { const char* s; int n; } t[] = {\n";
  for (const std::string& s : kHostile)
    source += "    {" + CppStringLiteral(s) + ", " + std::to_string(s.size()) + "},\n";
  source += "  };\n  *n = t[i].n;\n  return t[i].s;\n}\n";
  WriteFileAtomically(dir.File("t.cc"), source);
  const std::string lib = dir.File("t.so");
  const ProgramResult r =
      RunProgram({CompilerSettings::Default().compiler, "-shared", "-fPIC", "-o", lib, dir.File("t.cc")});
  ASSERT_TRUE(r.ok()) << r.error << "\n" << source;
  void* handle = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr);
  auto text = reinterpret_cast<const char* (*)(int, int*)>(::dlsym(handle, "text"));
  ASSERT_NE(text, nullptr);
  for (size_t i = 0; i < kHostile.size(); ++i) {
    int n = -1;
    const char* s = text(static_cast<int>(i), &n);
    EXPECT_EQ(std::string(s, n), kHostile[i]) << CppStringLiteral(kHostile[i]);
  }
  EXPECT_EQ(CppStringLiteral("a?\"\\\x01" "7"), "\"a\\?\\\"\\\\\\0017\"");  // \001 then '7', not \0017
}

TEST(CompiledEscapingTest, HostileBlockIdsCompileAndRunAsInterpreted) {
  // A chain of lags named by the hostile ids: their comments must not break
  // the generated file, or the compile fails and the run falls back.
  DiagramBuilder b;
  b.AddBlock(std::make_unique<Step>("src", std::vector<double>{0.1}, std::vector<double>{0.0},
                                    std::vector<double>{1.0}));
  std::string previous = "src";
  for (size_t i = 0; i < kHostile.size(); ++i) {
    const std::string name = kHostile[i] + "#" + std::to_string(i);  // distinct
    b.AddBlock(std::make_unique<TransferFunction>(name, std::vector<double>{1.0},
                                                  std::vector<double>{0.1 * static_cast<double>(i + 1), 1.0}));
    b.Connect(previous, "y", name, "u");
    previous = name;
  }
  auto d = b.Build();
  const std::string source = GenerateCode(*d, RhsSchedule(*d)).source;
  // No id starts a line, or continues a comment onto the next.
  EXPECT_EQ(source.find("\n#error"), std::string::npos);
  EXPECT_EQ(source.find("\\\n"), std::string::npos);

  TemporaryDirectory dir("blockflow_escaping_cache");
  CompilerSettings settings = CompilerSettings::Default();
  settings.cache_dir = dir.File("cache");
  std::vector<std::string> warnings;
  CompiledWarningHandler previous_handler =
      SetCompiledWarningHandler([&](const std::string& w) { warnings.push_back(w); });
  std::shared_ptr<const CompiledDiagram> compiled = GetCompiledDiagram(*d, settings);
  SetCompiledWarningHandler(previous_handler);
  ASSERT_NE(compiled, nullptr) << (warnings.empty() ? "" : warnings[0]);
  EXPECT_TRUE(warnings.empty());

  std::vector<double> logs[2];
  for (int mode = 0; mode < 2; ++mode) {
    SimulationOptions options;
    options.t_end = 1.0;
    options.log_dt = 0.01;
    Simulator sim(*d, options);
    sim.UseCompiled(mode == 1 ? compiled : nullptr);
    MemorySink sink;
    sim.SetLog({{d->num_blocks() - 1, 0}}, &sink);
    sim.Run();
    logs[mode] = sink.values();
  }
  EXPECT_EQ(logs[0], logs[1]);
}

}  // namespace
}  // namespace blockflow
