// The MAT and HDF5 writers of a ColumnTable (engine/logs/log_formats.h),
// each compiled when its library is found.
#pragma once

#include <string>

#include "blockflow/engine/logs/log_formats.h"

namespace blockflow {

// One column vector per column (named by MatlabNames), `status` (a cell
// of strings), `columns` (the original names, in order) and `stopped`.
void WriteMatTable(const ColumnTable& table, const std::string& path, bool v73);
// One 1-D dataset per column (named by Hdf5LinkName, with a `name`
// attribute), /status (strings), and a `stopped` attribute when stopped.
void WriteHdf5Table(const ColumnTable& table, const std::string& path);

}  // namespace blockflow
