// HDF5 logs written by Hdf5Sink read back through the HDF5 C API (H5Dread,
// H5Aread), independently of the writer.
#include "blockflow/engine/logs/hdf5_sink.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>

#include "blockflow/engine/files.h"
#include "readback.h"

namespace blockflow {
namespace {

using testing::Entries;
using testing::FreshDirectory;
using testing::HardDoubles;
using testing::SameDoubles;
using testing::File;
using testing::ReadDataset;
using testing::ReadStringAttribute;

TEST(Hdf5SinkTest, EverySignalReadsBackBitForBitAcrossBlocks) {
  const std::string dir = FreshDirectory("h5_round_trip");
  const std::string path = dir + "/run.h5";
  const std::vector<double> hard = HardDoubles();
  LogMetadata meta;
  meta.diagram_name = "servo";
  meta.diagram_file = "servo.yaml";
  meta.diagram_yaml = "file_format: 1\nname: servo\n";
  meta.column_units = {{"plant.angles[0]", "rad"}};
  meta.column_labels = {{"plant.angles[1]", "pitch"}};
  // Not a whole number of blocks: the last, partial block is written at Finish.
  const size_t rows = 2 * Hdf5Sink::kBlockRows + 77;
  std::vector<double> times, angles, u;
  {
    Hdf5Sink sink(path, meta);
    sink.Begin({"plant.angles[0]", "plant.angles[1]", "plant.angles[2]", "ctrl.u[0]"});
    for (size_t r = 0; r < rows; ++r) {
      const double row[4] = {hard[r % hard.size()], static_cast<double>(r), hard[(r + 1) % hard.size()],
                             hard[(r * 7) % hard.size()]};
      times.push_back(r % 5 == 0 ? hard[r % hard.size()] : r * 1e-3);
      angles.insert(angles.end(), row, row + 3);
      u.push_back(row[3]);
      sink.Record(times.back(), row, 4);
    }
    sink.Finish("");
  }
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"run.h5"});
  File file(path);
  ASSERT_GE(file.id, 0);
  std::vector<hsize_t> dims;
  EXPECT_TRUE(SameDoubles(times, ReadDataset(file.id, "t", &dims)));
  EXPECT_EQ(dims, std::vector<hsize_t>{rows});
  EXPECT_TRUE(SameDoubles(angles, ReadDataset(file.id, "plant.angles", &dims)));
  EXPECT_EQ(dims, (std::vector<hsize_t>{rows, 3}));
  EXPECT_TRUE(SameDoubles(u, ReadDataset(file.id, "ctrl.u", &dims)));
  EXPECT_EQ(dims, (std::vector<hsize_t>{rows, 1}));
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "diagram_name"), "servo");
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "diagram_file"), "servo.yaml");
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "diagram_yaml"), "file_format: 1\nname: servo\n");
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "stopped"), "<absent>");
  EXPECT_EQ(ReadStringAttribute(file.id, "plant.angles", "name"), "plant.angles");
  EXPECT_EQ(ReadStringAttribute(file.id, "plant.angles", "unit"), "rad");
  EXPECT_EQ(ReadStringAttribute(file.id, "ctrl.u", "unit"), "<absent>");
  EXPECT_TRUE(H5Aexists_by_name(file.id, "plant.angles", "labels", H5P_DEFAULT) > 0);
  EXPECT_FALSE(H5Aexists_by_name(file.id, "ctrl.u", "labels", H5P_DEFAULT) > 0);
}

TEST(Hdf5SinkTest, DatasetsAreChunkedAndExtensible) {
  const std::string dir = FreshDirectory("h5_chunked");
  const std::string path = dir + "/run.h5";
  {
    Hdf5Sink sink(path, {});
    sink.Begin({"x.y[0]", "x.y[1]"});
    const double row[2] = {1, 2};
    sink.Record(0, row, 2);
    sink.Finish("");
  }
  File file(path);
  const hid_t set = H5Dopen2(file.id, "x.y", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  const hid_t props = H5Dget_create_plist(set);
  EXPECT_EQ(H5Pget_layout(props), H5D_CHUNKED);
  hsize_t chunk[2] = {0, 0};
  EXPECT_EQ(H5Pget_chunk(props, 2, chunk), 2);
  EXPECT_EQ(chunk[0], Hdf5Sink::kBlockRows);
  EXPECT_EQ(chunk[1], 2u);
  const hid_t space = H5Dget_space(set);
  hsize_t max_dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, nullptr, max_dims);
  EXPECT_EQ(max_dims[0], H5S_UNLIMITED);
  H5Sclose(space);
  H5Pclose(props);
  H5Dclose(set);
}

TEST(Hdf5SinkTest, AFailedRunKeepsEveryRowAndTheStoppedAttribute) {
  const std::string dir = FreshDirectory("h5_failed");
  const std::string path = dir + "/run.h5";
  {
    Hdf5Sink sink(path, {});
    sink.Begin({"x.y[0]"});
    for (int r = 0; r < 1500; ++r) {
      const double v = r * 2.0;
      sink.Record(r * 0.5, &v, 1);
    }
    sink.Finish("simulation failed at t = 750 s in block 'x': output 'y[0]' is NaN");
  }
  File file(path);
  ASSERT_GE(file.id, 0);
  const std::vector<double> t = ReadDataset(file.id, "t");
  const std::vector<double> y = ReadDataset(file.id, "x.y");
  ASSERT_EQ(t.size(), 1500u);
  ASSERT_EQ(y.size(), 1500u);
  EXPECT_EQ(t.back(), 749.5);
  EXPECT_EQ(y.back(), 2998.0);
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "stopped"),
            "simulation failed at t = 750 s in block 'x': output 'y[0]' is NaN");
}

TEST(Hdf5SinkTest, HostileSignalNamesAreEscapedAndKeptInTheNameAttribute) {
  const std::string dir = FreshDirectory("h5_hostile");
  const std::string path = dir + "/run.h5";
  {
    Hdf5Sink sink(path, {});
    sink.Begin({"roll/ctrl.u[0]", "t", ".", "a%2Fb[0]"});
    const double row[4] = {1, 2, 3, 4};
    sink.Record(0, row, 4);
    sink.Finish("");
  }
  File file(path);
  ASSERT_GE(file.id, 0);
  EXPECT_TRUE(SameDoubles({1}, ReadDataset(file.id, "roll%2Fctrl.u")));
  EXPECT_TRUE(SameDoubles({2}, ReadDataset(file.id, "%74")));
  EXPECT_TRUE(SameDoubles({3}, ReadDataset(file.id, "%2E")));
  EXPECT_TRUE(SameDoubles({4}, ReadDataset(file.id, "a%252Fb")));
  EXPECT_EQ(ReadStringAttribute(file.id, "roll%2Fctrl.u", "name"), "roll/ctrl.u");
  EXPECT_EQ(ReadStringAttribute(file.id, "%74", "name"), "t");
}

TEST(Hdf5SinkTest, ADirectoryNamedAsTheFileIsAWriteError) {
  const std::string dir = FreshDirectory("h5_directory");
  std::filesystem::create_directory(dir + "/run.h5");
  EXPECT_THROW(Hdf5Sink(dir + "/run.h5", {}), WriteError);
  EXPECT_THROW(Hdf5Sink(dir + "/absent/run.h5", {}), WriteError);
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"run.h5"});
}

TEST(Hdf5SinkTest, ASinkDestroyedUnfinishedLeavesTheOldFileAndNoTemporary) {
  const std::string dir = FreshDirectory("h5_unfinished");
  const std::string path = dir + "/run.h5";
  WriteFileAtomically(path, "old");
  {
    Hdf5Sink sink(path, {});
    sink.Begin({"x.y[0]"});
    for (int r = 0; r < 3000; ++r) {
      const double v = r;
      sink.Record(r, &v, 1);
    }
  }
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"run.h5"});
  EXPECT_EQ(ReadRegularFile(path, 100).text, "old");
}

TEST(Hdf5SinkTest, ARunThatFailsBeforeItsFirstRowGivesAValidEmptyFile) {
  const std::string dir = FreshDirectory("h5_no_begin");
  {
    Hdf5Sink sink(dir + "/run.h5", {});
    sink.Finish("simulation failed at t = 0 s in block 'x': output 'y[0]' is NaN");
  }
  File file(dir + "/run.h5");
  ASSERT_GE(file.id, 0);
  std::vector<hsize_t> dims;
  EXPECT_TRUE(ReadDataset(file.id, "t", &dims).empty());
  EXPECT_EQ(dims, std::vector<hsize_t>{0});
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "stopped"),
            "simulation failed at t = 0 s in block 'x': output 'y[0]' is NaN");
}

TEST(Hdf5SinkTest, WriteLogFileSavesRowsKeptInMemoryWithTheirFailure) {
  const std::string dir = FreshDirectory("h5_from_memory");
  MemorySink rows;
  rows.Begin({"x.y[0]", "x.y[1]"});
  for (int r = 0; r < 3; ++r) {
    const double v[2] = {r * 1.0, -0.0};
    rows.Record(r * 0.25, v, 2);
  }
  rows.Finish("interrupted by SIGINT at t = 0.5 s");
  WriteLogFile(rows, dir + "/run.h5", "", {});
  File file(dir + "/run.h5");
  ASSERT_GE(file.id, 0);
  EXPECT_TRUE(SameDoubles({0, 0.25, 0.5}, ReadDataset(file.id, "t")));
  EXPECT_TRUE(SameDoubles({0, -0.0, 1, -0.0, 2, -0.0}, ReadDataset(file.id, "x.y")));
  EXPECT_EQ(ReadStringAttribute(file.id, "/", "stopped"), "interrupted by SIGINT at t = 0.5 s");
}

}  // namespace
}  // namespace blockflow
