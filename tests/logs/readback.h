// Reading log files back for the tests, through the libraries' own read
// calls (matio's Mat_VarRead, HDF5's H5Dread), independently of the
// writers, and comparing doubles bit for bit.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>
#include <matio.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace blockflow::testing {

// The values every round trip must keep exactly.
inline std::vector<double> HardDoubles() {
  return {0.0,
          -0.0,
          1e308,
          -1e308,
          std::numeric_limits<double>::denorm_min(),
          -2.2250738585072009e-308,  // the largest denormal
          std::numeric_limits<double>::quiet_NaN(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          1.0 / 3.0,
          0.1,
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::min(),
          -123456789.01234567};
}

// Bit for bit (NaN == NaN of the same bits, -0.0 != 0.0).
inline bool SameBits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

inline ::testing::AssertionResult SameDoubles(const std::vector<double>& want, const std::vector<double>& got) {
  if (want.size() != got.size())
    return ::testing::AssertionFailure() << "sizes " << want.size() << " and " << got.size();
  for (size_t i = 0; i < want.size(); ++i)
    if (!SameBits(want[i], got[i]))
      return ::testing::AssertionFailure() << "element " << i << ": wrote " << want[i] << ", read " << got[i];
  return ::testing::AssertionSuccess();
}

// The names of a directory's entries.
inline std::vector<std::string> Entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// The directories FreshDirectory made, removed when the test program ends.
struct MadeDirectories {
  std::vector<std::filesystem::path> paths;
  ~MadeDirectories() {
    std::error_code ec;
    for (const auto& p : paths) std::filesystem::remove_all(p, ec);
  }
};
inline MadeDirectories made_directories;

// A fresh empty directory under the temporary directory, of this process
// (ctest runs the tests in parallel, each in a process of its own).
inline std::string FreshDirectory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("blockflow_logs_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  made_directories.paths.push_back(dir);
  return dir.string();
}

// matio
struct MatFile {
  explicit MatFile(const std::string& path) : mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) {}
  ~MatFile() {
    if (mat) Mat_Close(mat);
  }
  mat_t* mat;
};

struct Var {
  explicit Var(matvar_t* v) : var(v) {}
  ~Var() {
    if (var) Mat_VarFree(var);
  }
  matvar_t* var;
};

// A double matrix's elements (column after column) and its dimensions.
inline std::vector<double> Doubles(const matvar_t* v, size_t* rows = nullptr, size_t* cols = nullptr) {
  EXPECT_EQ(v->class_type, MAT_C_DOUBLE);
  EXPECT_EQ(v->rank, 2);
  if (rows) *rows = v->dims[0];
  if (cols) *cols = v->dims[1];
  const size_t n = v->dims[0] * v->dims[1];
  const double* p = static_cast<const double*>(v->data);
  return n ? std::vector<double>(p, p + n) : std::vector<double>();
}

// A char array's text (ASCII, as the tests write it).
inline std::string Text(const matvar_t* v) {
  EXPECT_EQ(v->class_type, MAT_C_CHAR);
  const size_t n = v->dims[0] * v->dims[1];
  std::string s;
  for (size_t i = 0; i < n; ++i) {
    if (v->data_size == 1) s += static_cast<const char*>(v->data)[i];
    else s += static_cast<char>(static_cast<const uint16_t*>(v->data)[i]);
  }
  return s;
}

inline const matvar_t* Field(const matvar_t* s, const char* name) {
  const matvar_t* f = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(s), name, 0);
  EXPECT_NE(f, nullptr) << "no field " << name;
  return f;
}

// HDF5
struct File {
  explicit File(const std::string& path) : id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
  hid_t id;
};

// A dataset's doubles, row after row, and its dimensions.
inline std::vector<double> ReadDataset(hid_t file, const std::string& name, std::vector<hsize_t>* dims = nullptr) {
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << "no dataset " << name;
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> d(rank);
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t k : d) n *= k;
  std::vector<double> values(n);
  if (n) {
    EXPECT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  }
  if (dims) *dims = d;
  H5Sclose(space);
  H5Dclose(set);
  return values;
}

// A variable-length string attribute of `object` ("/" or a dataset), or
// "<absent>".
inline std::string ReadStringAttribute(hid_t file, const std::string& object, const std::string& name) {
  if (H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "<absent>";
  const hid_t attr = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* text = nullptr;
  std::string value = "<unreadable>";
  if (H5Aread(attr, type, &text) >= 0 && text) value = text;
  if (text) H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attr);
  return value;
}

}  // namespace blockflow::testing
