#include "blockflow/engine/logs/mat_writer.h"

#include <cerrno>
#include <cstring>

#include "blockflow/engine/files.h"
#ifdef BLOCKFLOW_HAVE_HDF5
#include "blockflow/engine/logs/hdf5_support.h"
#endif

namespace blockflow {

namespace {

// matio reports through a log function: the last message is kept for the
// WriteError (calls hold LogLibraryMutex()).
std::string& LastMatioMessage() {
  static std::string message;
  return message;
}

void KeepMatioMessage(int level, char* message) {
  if (message) LastMatioMessage() = message;
}

void InstallMatioLog() {
  static bool installed = false;
  if (installed) return;
  Mat_LogInitFunc("blockflow", KeepMatioMessage);
  installed = true;
}

// The code point of the UTF-8 sequence at `i` (advancing `i`), or U+FFFD.
char32_t NextCodePoint(const std::string& s, size_t& i) {
  const unsigned char lead = static_cast<unsigned char>(s[i++]);
  if (lead < 0x80) return lead;
  int extra = 0;
  char32_t cp = 0;
  char32_t min = 0;
  if ((lead & 0xE0) == 0xC0) extra = 1, cp = lead & 0x1F, min = 0x80;
  else if ((lead & 0xF0) == 0xE0) extra = 2, cp = lead & 0x0F, min = 0x800;
  else if ((lead & 0xF8) == 0xF0) extra = 3, cp = lead & 0x07, min = 0x10000;
  else return 0xFFFD;
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0xFFFD;
  return cp;
}

}  // namespace

std::u16string Utf16FromUtf8(const std::string& utf8) {
  std::u16string out;
  for (size_t i = 0; i < utf8.size();) {
    const char32_t cp = NextCodePoint(utf8, i);
    if (cp < 0x10000) {
      out += static_cast<char16_t>(cp);
    } else {
      out += static_cast<char16_t>(0xD800 + ((cp - 0x10000) >> 10));
      out += static_cast<char16_t>(0xDC00 + ((cp - 0x10000) & 0x3FF));
    }
  }
  return out;
}

namespace {

// Whether `read` holds what `wrote` did: class, dimensions, fields, cells
// and the bytes of the data (text read back in another encoding is
// compared by its length).
bool SameVar(matvar_t* wrote, matvar_t* read) {
  if (!wrote || !read || wrote->class_type != read->class_type || wrote->rank != read->rank) return false;
  size_t n = 1;
  for (int k = 0; k < wrote->rank; ++k) {
    if (wrote->dims[k] != read->dims[k]) return false;
    n *= wrote->dims[k];
  }
  if (wrote->class_type == MAT_C_STRUCT) {
    const unsigned fields = Mat_VarGetNumberOfFields(wrote);
    if (fields != Mat_VarGetNumberOfFields(read)) return false;
    for (unsigned f = 0; f < fields; ++f)
      if (!SameVar(Mat_VarGetStructFieldByIndex(wrote, f, 0), Mat_VarGetStructFieldByIndex(read, f, 0))) return false;
    return true;
  }
  if (wrote->class_type == MAT_C_CELL) {
    for (size_t i = 0; i < n; ++i)
      if (!SameVar(Mat_VarGetCell(wrote, static_cast<int>(i)), Mat_VarGetCell(read, static_cast<int>(i))))
        return false;
    return true;
  }
  if (n == 0) return true;
  if (!read->data) return false;
  if (wrote->data_size != read->data_size) return wrote->class_type == MAT_C_CHAR;
  return std::memcmp(wrote->data, read->data, n * static_cast<size_t>(wrote->data_size)) == 0;
}

}  // namespace

MatWriter::MatWriter(const OutputFile& file, bool v73) : path_(file.path()), temp_(file.temp()), v73_(v73) {
#ifdef BLOCKFLOW_HAVE_HDF5
  PrepareHdf5();  // matio calls libhdf5 (v7.3, and Mat_LogInitFunc)
#endif
  InstallMatioLog();
  LastMatioMessage().clear();
  errno = 0;
  mat_ = Mat_CreateVer(file.temp().c_str(), "MATLAB file written by blockflow",
                       v73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
  if (!mat_) Fail("Mat_CreateVer");
}

MatWriter::~MatWriter() {
  if (mat_) Mat_Close(mat_);
}

void MatWriter::Fail(const std::string& what) {
  // The system's reason when there is one (a full disk); else matio's
  // message, its first line (the rest is libhdf5's error stack).
  std::string reason = "matio: " + what + " failed";
  const std::string message = LastMatioMessage().substr(0, LastMatioMessage().find('\n'));
  if (errno) reason += ": " + std::string(std::strerror(errno));
  else if (!message.empty()) reason += ": " + message;
  throw WriteError(path_, reason);
}

MatVar MatWriter::Doubles(const double* data, size_t rows, size_t cols) {
  size_t dims[2] = {rows, cols};
  return MatVar(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data),
                              MAT_F_DONT_COPY_DATA));
}

MatVar MatWriter::Text(const std::string& utf8) {
  const std::u16string text = Utf16FromUtf8(utf8);
  size_t dims[2] = {text.empty() ? 0u : 1u, text.size()};
  // Copied (no MAT_F_DONT_COPY_DATA): the variable owns its characters.
  return MatVar(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims,
                              text.empty() ? nullptr : const_cast<char16_t*>(text.data()), 0));
}

MatVar MatWriter::Texts(const std::vector<std::string>& texts) {
  size_t dims[2] = {texts.size(), texts.empty() ? 0u : 1u};
  MatVar cell(Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  if (!cell) return cell;
  for (size_t i = 0; i < texts.size(); ++i) {
    MatVar text = Text(texts[i]);
    if (!text) return nullptr;
    Mat_VarSetCell(cell.get(), static_cast<int>(i), text.release());
  }
  return cell;
}

void MatWriter::WriteStruct(const std::string& name, std::vector<MatField> fields) {
  errno = 0;
  std::vector<const char*> names;
  for (const MatField& f : fields) {
    if (!f.var) Fail("Mat_VarCreate of field '" + f.name + "'");
    names.push_back(f.name.c_str());
  }
  size_t dims[2] = {1, 1};
  MatVar s(Mat_VarCreateStruct(name.c_str(), 2, dims, names.data(), static_cast<unsigned>(names.size())));
  if (!s) Fail("Mat_VarCreateStruct of '" + name + "'");
  for (MatField& f : fields) Mat_VarSetStructFieldByName(s.get(), f.name.c_str(), 0, f.var.release());
  if (Mat_VarWrite(mat_, s.get(), MAT_COMPRESSION_NONE) != 0) Fail("Mat_VarWrite of '" + name + "'");
  if (!v73_) written_.push_back(std::move(s));
}

void MatWriter::Write(const std::string& name, MatVar var) {
  if (!var) Fail("Mat_VarCreate of '" + name + "'");
  errno = 0;
  var->name = strdup(name.c_str());
  if (Mat_VarWrite(mat_, var.get(), MAT_COMPRESSION_NONE) != 0) Fail("Mat_VarWrite of '" + name + "'");
  if (!v73_) written_.push_back(std::move(var));
}

void MatWriter::Close() {
  mat_t* mat = mat_;
  mat_ = nullptr;
  if (Mat_Close(mat) != 0) Fail("Mat_Close");
  if (!v73_) Verify(temp_);
}

void MatWriter::Verify(const std::string& temp) {
  mat_t* mat = Mat_Open(temp.c_str(), MAT_ACC_RDONLY);
  if (!mat) Fail("reading the file back (Mat_Open)");
  for (const MatVar& wrote : written_) {
    MatVar read(Mat_VarRead(mat, wrote->name));
    if (!SameVar(wrote.get(), read.get())) {
      Mat_Close(mat);
      throw WriteError(path_, "matio: the file read back differs from what was written in '" + std::string(wrote->name) +
                                  "' (a full disk?)");
    }
  }
  Mat_Close(mat);
}

}  // namespace blockflow
