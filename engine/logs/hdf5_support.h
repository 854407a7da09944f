// What the HDF5 writers share (an internal header of engine/logs: it
// includes <hdf5.h>, which is not installed with blockflow's headers).
// Callers hold LogLibraryMutex().
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace blockflow {

// Turns off libhdf5's printing of its error stack (once per process): the
// errors become WriteErrors.
void QuietHdf5();

// Throws WriteError(path, "HDF5: CALL failed: <the innermost message>").
[[noreturn]] void ThrowHdf5Error(const std::string& path, const std::string& call);

// A scalar attribute holding `value` as a variable-length UTF-8 string.
// Returns false on failure.
bool WriteStringAttribute(hid_t object, const char* name, const std::string& value);
// A 1-D attribute of variable-length UTF-8 strings.
bool WriteStringsAttribute(hid_t object, const char* name, const std::vector<std::string>& values);
// A 1-D dataset of variable-length UTF-8 strings; false on failure.
bool WriteStringsDataset(hid_t file, const char* name, const std::vector<std::string>& values);

}  // namespace blockflow
