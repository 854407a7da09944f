// What the HDF5 writers share (an internal header of engine/logs: it
// includes <hdf5.h>, which is not installed with blockflow's headers).
// Callers hold LogLibraryMutex().
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace blockflow {

// Called before any other call into libhdf5 (once per process): turns off
// its printing of the error stack (the errors become WriteErrors), and its
// clean-up at exit (H5dont_atexit), which in HDF5 1.10 crashes the process
// when a file's H5Fclose failed (a full disk): a file that could not be
// written is abandoned, and every other one is closed by its writer.
void PrepareHdf5();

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
