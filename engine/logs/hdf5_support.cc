#include "blockflow/engine/logs/hdf5_support.h"

#include "blockflow/engine/files.h"

namespace blockflow {

namespace {

herr_t KeepInnermost(unsigned n, const H5E_error2_t* error, void* data) {
  if (error && error->desc) *static_cast<std::string*>(data) = error->desc;
  return 0;
}

// A low-level failure's description holds the system's reason,
// "..., errno = 28, error message = 'No space left on device', ...": that
// reason alone, else the whole description.
std::string Reason(const std::string& desc) {
  const std::string key = "error message = '";
  const size_t start = desc.find(key);
  if (start == std::string::npos) return desc;
  const size_t end = desc.find('\'', start + key.size());
  return desc.substr(start + key.size(), end == std::string::npos ? std::string::npos : end - start - key.size());
}

// A variable-length UTF-8 string type; -1 on failure.
hid_t StringType() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (type < 0) return type;
  if (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0) {
    H5Tclose(type);
    return -1;
  }
  return type;
}

std::vector<const char*> Pointers(const std::vector<std::string>& values) {
  std::vector<const char*> p;
  for (const std::string& v : values) p.push_back(v.c_str());
  return p;
}

}  // namespace

void PrepareHdf5() {
  static bool done = false;
  if (done) return;
  H5dont_atexit();  // fails, harmlessly, when the library is already in use
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  done = true;
}

void ThrowHdf5Error(const std::string& path, const std::string& call) {
  std::string innermost;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, KeepInnermost, &innermost);
  H5Eclear2(H5E_DEFAULT);
  throw WriteError(path, "HDF5: " + call + " failed" + (innermost.empty() ? "" : ": " + Reason(innermost)));
}

bool WriteStringAttribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = StringType();
  const hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = -1;
  bool ok = type >= 0 && space >= 0;
  if (ok) attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  ok = ok && attr >= 0 && H5Awrite(attr, type, &text) >= 0;
  if (attr >= 0) ok = H5Aclose(attr) >= 0 && ok;
  if (space >= 0) H5Sclose(space);
  if (type >= 0) H5Tclose(type);
  return ok;
}

bool WriteStringsAttribute(hid_t object, const char* name, const std::vector<std::string>& values) {
  const hid_t type = StringType();
  const hsize_t dims[1] = {values.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t attr = -1;
  bool ok = type >= 0 && space >= 0;
  if (ok) attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<const char*> texts = Pointers(values);
  ok = ok && attr >= 0 && H5Awrite(attr, type, texts.data()) >= 0;
  if (attr >= 0) ok = H5Aclose(attr) >= 0 && ok;
  if (space >= 0) H5Sclose(space);
  if (type >= 0) H5Tclose(type);
  return ok;
}

bool WriteStringsDataset(hid_t file, const char* name, const std::vector<std::string>& values) {
  const hid_t type = StringType();
  const hsize_t dims[1] = {values.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t set = -1;
  bool ok = type >= 0 && space >= 0;
  if (ok) set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<const char*> texts = Pointers(values);
  ok = ok && set >= 0 && (values.empty() || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()) >= 0);
  if (set >= 0) ok = H5Dclose(set) >= 0 && ok;
  if (space >= 0) H5Sclose(space);
  if (type >= 0) H5Tclose(type);
  return ok;
}

}  // namespace blockflow
