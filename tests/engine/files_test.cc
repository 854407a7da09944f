// Reading untrusted files, writing files whole, running external programs
// without a shell, and the small parsers every input goes through
// (engine/files.h, engine/external.h, engine/integers.h,
// engine/signal_ref.h).
#include "blockflow/engine/files.h"
#include "blockflow/tests/engine/file_size_limit.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "blockflow/engine/external.h"
#include "blockflow/engine/integers.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/signal_ref.h"

namespace blockflow {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

using testing::FileSizeLimit;

TEST(ReadRegularFileTest, RefusesDirectoriesFifosAndDevicesByName) {
  TemporaryDirectory dir("blockflow_files_test");
  FileText d = ReadRegularFile(dir.path(), 1000);
  EXPECT_EQ(d.problem, FileText::Problem::kDirectory);
  EXPECT_NE(d.message.find("is a directory, not a file"), std::string::npos) << d.message;

  // A FIFO with no writer: opening it for reading would wait forever.
  const std::string fifo = dir.File("pipe");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  FileText f = ReadRegularFile(fifo, 1000);
  EXPECT_EQ(f.problem, FileText::Problem::kNotRegular);
  EXPECT_NE(f.message.find("is a FIFO, not a regular file"), std::string::npos) << f.message;

  FileText z = ReadRegularFile("/dev/zero", 1000);
  EXPECT_EQ(z.problem, FileText::Problem::kNotRegular);
  EXPECT_NE(z.message.find("a character device"), std::string::npos) << z.message;

  EXPECT_EQ(ReadRegularFile(dir.File("absent"), 1000).problem, FileText::Problem::kMissing);
}

TEST(ReadRegularFileTest, ReadsAFileWhole_AndRefusesOneBeyondTheLimit) {
  TemporaryDirectory dir("blockflow_files_test");
  Spit(dir.File("a"), "file_format: 1\n");
  FileText a = ReadRegularFile(dir.File("a"), 15);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.text, "file_format: 1\n");
  FileText big = ReadRegularFile(dir.File("a"), 14);
  EXPECT_EQ(big.problem, FileText::Problem::kTooLarge);
  EXPECT_TRUE(big.text.empty());
}

TEST(WriteFileAtomicallyTest, ReplacesTheFileWhole) {
  TemporaryDirectory dir("blockflow_files_test");
  const std::string path = dir.File("sub/summary.csv");
  WriteFileAtomically(path, "one\n");
  EXPECT_EQ(Slurp(path), "one\n");
  WriteFileAtomically(path, "two\n");
  EXPECT_EQ(Slurp(path), "two\n");
  // Nothing but the file is left beside it.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.File("sub"))) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomicallyTest, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  TemporaryDirectory dir("blockflow_files_test");
  const std::string path = dir.File("overlay.yaml");
  WriteFileAtomically(path, "good\n");
  {
    FileSizeLimit limit(64);  // the disk is full beyond 64 bytes
    try {
      WriteFileAtomically(path, std::string(1000, 'x'));
      FAIL() << "the write succeeded";
    } catch (const WriteError& e) {
      EXPECT_NE(std::string(e.what()).find("could not write " + path + ": "), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(Slurp(path), "good\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomicallyTest, ADeviceIsWrittenInPlaceAndAFullOneIsAnError) {
  EXPECT_NO_THROW(WriteFileAtomically("/dev/null", "anything"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  try {
    WriteFileAtomically("/dev/full", "anything");
    FAIL() << "wrote to /dev/full";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), "could not write /dev/full: No space left on device");
  }
  // The device is still a device: nothing was renamed over it.
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(RefuseToOverwriteInputTest, KnowsAFileByItsInodeWhateverItsPath) {
  TemporaryDirectory dir("blockflow_files_test");
  Spit(dir.File("diagram.yaml"), "file_format: 1\n");
  fs::create_symlink(dir.File("diagram.yaml"), dir.File("link.yaml"));
  EXPECT_THROW(RefuseToOverwriteInput(dir.File("link.yaml"), {dir.File("diagram.yaml")}), WriteError);
  EXPECT_THROW(RefuseToOverwriteInput(dir.path() + "/./diagram.yaml", {dir.File("diagram.yaml")}), WriteError);
  EXPECT_NO_THROW(RefuseToOverwriteInput(dir.File("out.csv"), {dir.File("diagram.yaml")}));
}

TEST(PathIsInsideTest, ResolvesDotsAndLinks) {
  TemporaryDirectory dir("blockflow_files_test");
  fs::create_directories(dir.File("tests/golden"));
  EXPECT_TRUE(PathIsInside(dir.File("tests/golden/a.csv"), dir.File("tests")));
  EXPECT_TRUE(PathIsInside(dir.File("tests"), dir.File("tests")));
  EXPECT_FALSE(PathIsInside(dir.File("tests/../elsewhere.csv"), dir.File("tests")));
  EXPECT_FALSE(PathIsInside(dir.File("tests2/a.csv"), dir.File("tests")));
  fs::create_directory_symlink("/etc", dir.File("tests/etc"));
  EXPECT_FALSE(PathIsInside(dir.File("tests/etc/passwd"), dir.File("tests")));
}

TEST(TemporaryDirectoryTest, IsRemovedWithWhatItHolds) {
  std::string path;
  {
    TemporaryDirectory dir("blockflow_files_test");
    path = dir.path();
    Spit(dir.File("x"), "x");
    EXPECT_TRUE(fs::is_directory(path));
  }
  EXPECT_FALSE(fs::exists(path));
}

// ---------------------------------------------------------------------------
// The streamed CSV.

TEST(CsvSinkTest, AFullDeviceIsAWriteErrorNotASilentLoss) {
  CsvSink sink("/dev/full");
  sink.Begin({"x.y[0]"});
  const double v = 1.0;
  sink.Record(0.0, &v, 1);
  try {
    sink.Finish("");
    FAIL() << "Finish succeeded on /dev/full";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), "could not write /dev/full: No space left on device");
  }
}

TEST(CsvSinkTest, TwoWritersOfOneFileAreRefused) {
  TemporaryDirectory dir("blockflow_files_test");
  const std::string path = dir.File("run.csv");
  Spit(path, "t\n0\n");
  CsvSink first(path);
  try {
    CsvSink second(path);
    FAIL() << "a second writer opened the file";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("another process is writing it"), std::string::npos) << e.what();
  }
}

TEST(CsvSinkTest, RowsReachTheFileWhole_EvenWhenTheDiskFills) {
  TemporaryDirectory dir("blockflow_files_test");
  const std::string path = dir.File("run.csv");
  {
    CsvSink sink(path);
    sink.Begin({"a.y[0]", "a.y[1]"});
    FileSizeLimit limit(200000);  // the disk fills after about 4,000 rows
    bool failed = false;
    for (int i = 0; i < 100000 && !failed; ++i) {
      const double row[2] = {1.0 / 3.0 + i, -2.0 / 7.0 * i};
      try {
        sink.Record(i * 1e-3, row, 2);
      } catch (const WriteError&) {
        failed = true;
      }
    }
    EXPECT_TRUE(failed);
  }
  const std::string text = Slurp(path);
  ASSERT_FALSE(text.empty());
  // The file ends at the end of a row, and every row has three numbers.
  EXPECT_EQ(text.back(), '\n');
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,a.y[0],a.y[1]");
  int rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
    ++rows;
  }
  EXPECT_GT(rows, 100);
}

// ---------------------------------------------------------------------------
// External programs and gnuplot's strings.

TEST(RunProgramTest, ArgumentsAreNeverParsedByAShell) {
  TemporaryDirectory dir("blockflow_files_test");
  const std::string marker = dir.File("marker");
  const std::string text = "a; touch " + marker + " $(touch " + marker + ") `touch " + marker + "`";
  const ProgramResult r = RunProgram({"printf", "%s", text}, dir.File("out"));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(Slurp(dir.File("out")), text);
  EXPECT_FALSE(fs::exists(marker));
}

TEST(RunProgramTest, AMissingProgramIsReportedNotRun) {
  EXPECT_FALSE(HaveProgram("blockflow-no-such-program"));
  EXPECT_TRUE(HaveProgram("sh"));
  const ProgramResult r = RunProgram({"blockflow-no-such-program"});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("blockflow-no-such-program"), std::string::npos) << r.error;
}

TEST(GnuplotStringTest, QuotesDoubleAndEscapesWhatGnuplotWouldRun) {
  EXPECT_EQ(GnuplotString("plain"), R"("plain")");
  EXPECT_EQ(GnuplotString(R"(it's "q" a\b)"), R"("it's \"q\" a\\b")");
  EXPECT_EQ(GnuplotString("a\nb\rc\td"), R"("a b c d")");
  EXPECT_EQ(GnuplotString("`id` $(id) @macro"), R"("\140id\140 $(id) @macro")");
}

// gnuplot itself reads every hostile text back as text and runs nothing.
TEST(GnuplotStringTest, GnuplotPrintsHostileTextAndRunsNothing) {
  if (!HaveProgram("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  TemporaryDirectory dir("blockflow_files_test");
  const std::string m = dir.File("m");
  const std::vector<std::string> texts = {
      "`touch " + m + "1`", "$(touch " + m + "2)", "system(\"touch " + m + "3\")",
      "'; system('touch " + m + "4'); '", "\"\n!touch " + m + "5\n", "@ARG0 \\`touch " + m + "6`",
      R"('''a' '''' \U+0041 \140 \" end)"};
  std::string script;
  for (const std::string& t : texts) script += "print " + GnuplotString(t) + "\n";
  Spit(dir.File("s.gp"), script);
  const ProgramResult r = RunProgram({"gnuplot", dir.File("s.gp")});
  ASSERT_TRUE(r.ok()) << r.error;
  std::string expected;
  for (std::string t : texts) {
    for (char& c : t)
      if (c == '\n') c = ' ';
    expected += t + "\n";
  }
  EXPECT_EQ(r.error, expected);  // gnuplot prints to stderr
  for (int i = 1; i <= 6; ++i) EXPECT_FALSE(fs::exists(m + std::to_string(i))) << i;
}

// ---------------------------------------------------------------------------
// Whole numbers and signal names.

TEST(IntegersTest, ExactIntegerChecksTheRangeBeforeConverting) {
  EXPECT_EQ(ExactInteger(3.0, 0, 10), 3);
  EXPECT_FALSE(ExactInteger(2.5, 0, 10));
  EXPECT_FALSE(ExactInteger(-1.0, 0, 10));
  EXPECT_FALSE(ExactInteger(1e300, 0, 4294967295LL));
  EXPECT_FALSE(ExactInteger(4294967297.0, 0, 4294967295LL));
  EXPECT_EQ(ExactInteger(4294967295.0, 0, 4294967295LL), 4294967295LL);
  EXPECT_FALSE(ExactInteger(9.3e18, 0, 9223372036854775807LL));
  EXPECT_FALSE(ExactInteger(std::nan(""), 0, 10));
}

TEST(IntegersTest, ParseIntegerTakesDigitsOnly) {
  EXPECT_EQ(ParseInteger("42", 0, 100), 42);
  EXPECT_EQ(ParseInteger("-3", -5, 5), -3);
  for (const char* bad : {"1e3", "2x", "5junk", "", " 3", "+3", "3 ", "0x10", "101"})
    EXPECT_FALSE(ParseInteger(bad, -100, 100)) << bad;
}

TEST(SignalRefTest, ParsesPortsAndIndices) {
  std::optional<SignalRef> a = ParseSignalRef("plant.angles[2]");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->block, "plant");
  EXPECT_EQ(a->port, "angles");
  EXPECT_EQ(a->index, 2);
  std::optional<SignalRef> b = ParseSignalRef("roll/ctrl.u");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->block, "roll/ctrl");
  EXPECT_EQ(b->index, -1);
  EXPECT_EQ(b->ToString(), "roll/ctrl.u");
}

TEST(SignalRefTest, RefusesWhatTheOldParsersLetThrough) {
  for (const char* bad : {"x.y[abc]", "p.k[-1]", "x.y[1", "x.y]", "x.y[]", "x.y[1][2]", "xy", ".y", "x.",
                          "x.y[99999999999]", "x .y", "x.y[+1]"}) {
    std::string why;
    EXPECT_FALSE(ParseSignalRef(bad, &why)) << bad;
    EXPECT_NE(why.find(std::string("'") + bad + "'"), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace blockflow
