// Choosing a log format (engine/logs/log_formats.h).
#include "blockflow/engine/logs/log_formats.h"

#include <gtest/gtest.h>

#include "blockflow/engine/diagnostics.h"

namespace blockflow {
namespace {

TEST(LogFormatsTest, TheExtensionChoosesTheFormat) {
  EXPECT_EQ(ResolveLogFormat("out/run.csv", ""), "csv");
  EXPECT_EQ(ResolveLogFormat("-", ""), "csv");
  EXPECT_EQ(ResolveLogFormat("run.mat", ""), "mat73");
  EXPECT_EQ(ResolveLogFormat("run.MAT", ""), "mat73");
  EXPECT_EQ(ResolveLogFormat("run.h5", ""), "h5");
  EXPECT_EQ(ResolveLogFormat("run.hdf5", ""), "h5");
}

TEST(LogFormatsTest, AGivenFormatWinsOverTheExtension) {
  EXPECT_EQ(ResolveLogFormat("run.mat", "mat5"), "mat5");
  EXPECT_EQ(ResolveLogFormat("run.log", "mat"), "mat73");
  EXPECT_EQ(ResolveLogFormat("run.data", "h5"), "h5");
  EXPECT_EQ(ResolveLogFormat("run.txt", "csv"), "csv");
}

TEST(LogFormatsTest, AnUnknownExtensionIsBadInputNamingTheFormats) {
  try {
    ResolveLogFormat("run.xlsx", "");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.Has(ErrorKind::kBadValue));
    const std::string m = e.what();
    EXPECT_NE(m.find("'.xlsx'"), std::string::npos) << m;
    EXPECT_NE(m.find("csv, mat, mat73, mat5, h5"), std::string::npos) << m;
  }
  EXPECT_THROW(ResolveLogFormat("diagram.yaml", ""), InputError);
}

TEST(LogFormatsTest, ANameWithoutAnExtensionIsCsv) {
  EXPECT_EQ(ResolveLogFormat("/dev/full", ""), "csv");
  EXPECT_EQ(ResolveLogFormat("out/run", ""), "csv");
}

TEST(LogFormatsTest, AnUnknownFormatIsBadInputNamingIt) {
  try {
    ResolveLogFormat("run.csv", "parquet");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.Has(ErrorKind::kBadValue));
    EXPECT_NE(std::string(e.what()).find("unknown log format 'parquet'"), std::string::npos) << e.what();
  }
}

TEST(LogFormatsTest, MatAndHdf5LogsCannotGoToStandardOutput) {
  EXPECT_THROW(MakeLogSink("-", "h5", {}), InputError);
  EXPECT_THROW(MakeLogSink("-", "mat5", {}), InputError);
}

}  // namespace
}  // namespace blockflow
