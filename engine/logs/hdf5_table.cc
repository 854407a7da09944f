#include "blockflow/engine/logs/hdf5_support.h"
#include "blockflow/engine/logs/names.h"
#include "blockflow/engine/logs/output_file.h"
#include "blockflow/engine/logs/table_writers.h"

namespace blockflow {

namespace {

// A 1-D dataset of doubles; false on failure.
bool WriteColumn(hid_t file, const std::string& link, const std::string& name, const std::vector<double>& values) {
  const hsize_t dims[1] = {values.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t set = -1;
  if (space >= 0) set = H5Dcreate2(file, link.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool ok = set >= 0 &&
            (values.empty() || H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0) &&
            WriteStringAttribute(set, "name", name);
  if (set >= 0) ok = H5Dclose(set) >= 0 && ok;
  if (space >= 0) H5Sclose(space);
  return ok;
}

}  // namespace

void WriteHdf5Table(const ColumnTable& table, const std::string& path) {
  OutputFile out(path);
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  PrepareHdf5();
  const hid_t file = H5Fcreate(out.temp().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) ThrowHdf5Error(path, "H5Fcreate");
  auto fail = [&](const std::string& call) {
    H5Fclose(file);
    ThrowHdf5Error(path, call);
  };
  for (size_t i = 0; i < table.names.size(); ++i) {
    // "status" is the table's own dataset: a column of that name is escaped.
    const std::string link = table.names[i] == "status" ? "%73tatus" : Hdf5LinkName(table.names[i]);
    if (!WriteColumn(file, link, table.names[i], table.columns[i])) fail("writing /" + link);
  }
  if (!WriteStringsDataset(file, "status", table.status)) fail("writing /status");
  if (!WriteStringsAttribute(file, "columns", table.names)) fail("writing the attribute 'columns'");
  if (!table.stopped.empty() && !WriteStringAttribute(file, "stopped", table.stopped))
    fail("writing the attribute 'stopped'");
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail("H5Fflush");
  if (H5Fclose(file) < 0) ThrowHdf5Error(path, "H5Fclose");
  out.Commit();
}

}  // namespace blockflow
