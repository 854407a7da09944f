// Writing MAT variables through libmatio, each call checked (an internal
// header of engine/logs: it includes <matio.h>, which is not installed with
// blockflow's headers). Callers hold LogLibraryMutex().
#pragma once

#include <matio.h>

#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/logs/output_file.h"

namespace blockflow {

struct MatVarDeleter {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatVar = std::unique_ptr<matvar_t, MatVarDeleter>;

struct MatField {
  std::string name;
  MatVar var;
};

// Writes variables into the temporary file of an OutputFile; every failure
// is a WriteError naming the target, with matio's own message. libmatio
// does not report a failed write of a v5 file (a full disk gives a short
// file and no error), so Close() reads a v5 file back and compares every
// variable with what was written: the data a variable points at must live
// until Close().
class MatWriter {
 public:
  MatWriter(const OutputFile& file, bool v73);
  // Closes the file if Close() was not called (after a failure).
  ~MatWriter();
  MatWriter(const MatWriter&) = delete;
  MatWriter& operator=(const MatWriter&) = delete;

  // A rows x cols matrix of doubles, column after column, that points at
  // `data` (not copied: it must live until the variable is written).
  static MatVar Doubles(const double* data, size_t rows, size_t cols);
  // A char row vector holding `utf8` as UTF-16, as MATLAB keeps text (a
  // byte that is not UTF-8 becomes U+FFFD); '' (0 x 0) when empty.
  static MatVar Text(const std::string& utf8);
  // A column cell of char row vectors.
  static MatVar Texts(const std::vector<std::string>& texts);

  // A 1 x 1 struct `name` with these fields, in order.
  void WriteStruct(const std::string& name, std::vector<MatField> fields);
  // A variable, under `name`.
  void Write(const std::string& name, MatVar var);
  // Closes the file (checked); the OutputFile is then ready to commit.
  void Close();

 private:
  void Fail(const std::string& what);
  // Reads the closed file back; throws WriteError when a variable differs.
  void Verify(const std::string& temp);
  std::string path_;
  std::string temp_;
  bool v73_;
  mat_t* mat_ = nullptr;
  std::vector<MatVar> written_;  // kept for Verify (v5)
};

// `utf8` as UTF-16 code units; a byte that is not UTF-8 becomes U+FFFD.
std::u16string Utf16FromUtf8(const std::string& utf8);

}  // namespace blockflow
