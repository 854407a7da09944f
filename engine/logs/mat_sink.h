// MATLAB MAT files (docs/outputs.md), through libmatio: one struct per
// logged signal, as a Simulink user loads them, named by MatlabNames:
//
//   plant_angles.time    N x 1    the times of the rows
//   plant_angles.values  N x 3    a column per channel, "plant.angles[0..2]"
//   plant_angles.name    'plant.angles'
//   plant_angles.unit    'rad'    only when the metadata gives its units
//
// and one struct `blockflow_run` with the diagram's `name`, `file`, `yaml`
// text, the `columns` of the row (a cell of the CSV's column names) and
// `stopped`: '' after a run that ended, else why it stopped.
//
// A MAT file cannot be appended to, so the rows are kept in memory and the
// file is written at Finish, whole, as a temporary file renamed over the
// target (engine/logs/output_file.h): after a failed run the file holds
// every row up to the failure; after a failed write the old file is left.
// Memory grows with the run; an HDF5 log (hdf5_sink.h) does not.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/logs/output_file.h"

namespace blockflow {

class MatSink final : public LogSink {
 public:
  enum class Version { kMat5, kMat73 };
  // Throws WriteError when `path` cannot be written (made now, empty).
  MatSink(const std::string& path, Version version, LogMetadata meta);

  void Begin(const std::vector<std::string>& columns) override;
  void Record(double t, const double* values, int n) override;
  // Writes the file; throws WriteError.
  void Finish(std::string_view failure) override;

 private:
  std::unique_ptr<OutputFile> file_;
  Version version_;
  LogMetadata meta_;
  std::vector<std::string> columns_;
  std::vector<double> times_;
  std::vector<double> values_;  // row after row
};

}  // namespace blockflow
