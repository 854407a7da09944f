// HDF5 logs (docs/outputs.md), through libhdf5's C API:
//
//   /t                 N        the times of the rows
//   /plant.angles      N x 3    one dataset per logged signal, a column per
//                               channel; attributes `name` (the signal's
//                               name), `unit` when the metadata gives one,
//                               `labels` when the diagram names channels
//   attributes of /:   diagram_name, diagram_file, diagram_yaml, and
//                      `stopped` (why) when the run stopped early
//
// Dataset names are Hdf5LinkName (engine/logs/names.h) of the signals'.
// Every dataset is chunked (kBlockRows rows a chunk) and extended as the
// rows come: rows are gathered in a block of fixed size and written a
// block at a time (H5Dset_extent, a hyperslab), so that memory stays flat
// however long the run, and Record allocates nothing.
//
// The file is written as a temporary file beside the target and renamed
// over it at Finish, after H5Fflush and H5Fclose (engine/logs/output_file.h):
// a failed run leaves a valid file with every row up to the failure and
// the `stopped` attribute; a failed write (every call is checked) is a
// WriteError, and the old file is left.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/logs/names.h"
#include "blockflow/engine/logs/output_file.h"

namespace blockflow {

class Hdf5Sink final : public LogSink {
 public:
  static constexpr size_t kBlockRows = 1024;

  // Creates the file (the temporary one). Throws WriteError.
  Hdf5Sink(const std::string& path, LogMetadata meta);
  ~Hdf5Sink() override;
  Hdf5Sink(const Hdf5Sink&) = delete;
  Hdf5Sink& operator=(const Hdf5Sink&) = delete;

  void Begin(const std::vector<std::string>& columns) override;
  void Record(double t, const double* values, int n) override;
  void Finish(std::string_view failure) override;

 private:
  void Flush();
  void CloseAll();

  std::unique_ptr<OutputFile> file_;
  LogMetadata meta_;
  int64_t h5file_ = -1;  // hid_t
  int64_t time_set_ = -1;
  std::vector<int64_t> datasets_;
  std::vector<LoggedSignal> signals_;
  size_t width_ = 0;
  std::vector<double> times_;   // kBlockRows
  std::vector<double> values_;  // kBlockRows x width_, row after row
  size_t buffered_ = 0;         // rows in the block
  uint64_t written_ = 0;        // rows in the file
  bool failed_ = false;
};

}  // namespace blockflow
