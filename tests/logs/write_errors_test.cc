// A write that fails in the middle of a log (a file-size limit, as a full
// disk would) is a WriteError, and leaves neither a target nor a temporary
// file.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/logs/log_formats.h"
#include "readback.h"

namespace blockflow {
namespace {

// Limits the size of the files this process writes while it lives.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &old_); }

 private:
  rlimit old_{};
};

// Writes `rows` rows of 20 columns through a sink of `format` under a
// 1 MiB limit; the WriteError's message, or "" when none came.
std::string WriteUnderLimit(const std::string& path, const std::string& format, int rows) {
  std::vector<std::string> columns;
  for (int c = 0; c < 20; ++c) columns.push_back("x.y[" + std::to_string(c) + "]");
  std::vector<double> row(20, 0.5);
  FileSizeLimit limit(1024 * 1024);
  try {
    std::unique_ptr<LogSink> sink = MakeLogSink(path, format, {});
    sink->Begin(columns);
    for (int r = 0; r < rows; ++r) sink->Record(r, row.data(), 20);
    sink->Finish("");
  } catch (const WriteError& e) {
    return e.what();
  }
  return "";
}

TEST(LogWriteErrorsTest, Hdf5WriteErrorsAreWriteErrors) {
  const std::string dir = testing::FreshDirectory("h5_write_error");
  const std::string message = WriteUnderLimit(dir + "/run.h5", "h5", 20000);
  EXPECT_NE(message.find("could not write " + dir + "/run.h5: HDF5"), std::string::npos) << message;
  EXPECT_TRUE(testing::Entries(dir).empty());
}

TEST(LogWriteErrorsTest, MatWriteErrorsAreWriteErrors) {
  for (const std::string format : {"mat73", "mat5"}) {
    const std::string dir = testing::FreshDirectory("mat_write_error_" + format);
    const std::string message = WriteUnderLimit(dir + "/run.mat", format, 20000);
    EXPECT_NE(message.find("could not write " + dir + "/run.mat: matio"), std::string::npos) << message;
    EXPECT_TRUE(testing::Entries(dir).empty()) << format;
  }
}

TEST(LogWriteErrorsTest, TheSameRowsUnderTheLimitAreWritten) {
  // The limit is not what fails the tests above: a small log fits (an HDF5
  // chunk of 1024 rows x 20 columns is 160 KiB).
  const std::string dir = testing::FreshDirectory("small_under_limit");
  EXPECT_EQ(WriteUnderLimit(dir + "/run.h5", "h5", 10), "");
  EXPECT_EQ(WriteUnderLimit(dir + "/run.mat", "mat5", 10), "");
  EXPECT_EQ(testing::Entries(dir).size(), 2u);
}

TEST(LogWriteErrorsTest, TheCommandLineSaysTheWriteFailedAndExits1) {
  // The limit and the ignored SIGXFSZ are inherited by the program.
  const std::string dir = testing::FreshDirectory("cli_write_error");
  const std::string diagram = std::string(BLOCKFLOW_SOURCE_DIR) + "/diagrams/fig3_smc_leso.yaml";
  for (const std::string format : {"h5", "mat73", "mat5"}) {
    const std::string out = dir + "/run." + (format == "h5" ? "h5" : "mat");
    ProgramResult r;
    {
      FileSizeLimit limit(512 * 1024);
      r = RunProgram({BLOCKFLOW_CLI, "run", diagram, "--out", out, "--format", format, "--t-end", "200"});
    }
    EXPECT_EQ(r.exit_code, 1) << format << ": " << r.error;
    EXPECT_NE(r.error.find("error: could not write " + out + ": "), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find(" -> " + out), std::string::npos) << r.error;  // no "ran ... -> FILE"
    EXPECT_TRUE(testing::Entries(dir).empty()) << format;
  }
}

}  // namespace
}  // namespace blockflow
