#include "blockflow/engine/logs/hdf5_sink.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "blockflow/engine/files.h"
#include "blockflow/engine/logs/hdf5_support.h"

namespace blockflow {

static_assert(std::is_same_v<hid_t, int64_t>, "Hdf5Sink keeps hid_t as int64_t");

namespace {

// A chunked dataset of doubles with `width` columns (1-D when width is 0)
// and no rows yet, extensible in its rows. -1 on failure.
hid_t CreateExtensible(hid_t file, const std::string& name, hsize_t width) {
  const int rank = width == 0 ? 1 : 2;
  const hsize_t dims[2] = {0, width};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, width};
  const hsize_t chunk[2] = {Hdf5Sink::kBlockRows, std::max<hsize_t>(width, 1)};
  const hid_t space = H5Screate_simple(rank, dims, max_dims);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  hid_t set = -1;
  if (space >= 0 && props >= 0 && H5Pset_chunk(props, rank, chunk) >= 0)
    set = H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
  if (props >= 0) H5Pclose(props);
  if (space >= 0) H5Sclose(space);
  return set;
}

// Appends `rows` rows to `set` (of `width` columns, 1-D when 0), which
// holds `written` rows: from `memory`, a block of `block_rows` x
// `block_width` doubles, columns [first, first + width). False on failure.
bool AppendRows(hid_t set, hsize_t written, hsize_t rows, hsize_t width, const double* memory,
                hsize_t block_rows, hsize_t block_width, hsize_t first) {
  const int rank = width == 0 ? 1 : 2;
  const hsize_t extent[2] = {written + rows, width};
  if (H5Dset_extent(set, extent) < 0) return false;
  const hid_t file_space = H5Dget_space(set);
  if (file_space < 0) return false;
  const hsize_t file_start[2] = {written, 0};
  const hsize_t count[2] = {rows, width};
  const hsize_t memory_dims[2] = {block_rows, block_width};
  const hsize_t memory_start[2] = {0, first};
  const hid_t memory_space = H5Screate_simple(rank, memory_dims, nullptr);
  bool ok = memory_space >= 0 &&
            H5Sselect_hyperslab(file_space, H5S_SELECT_SET, file_start, nullptr, count, nullptr) >= 0 &&
            H5Sselect_hyperslab(memory_space, H5S_SELECT_SET, memory_start, nullptr, count, nullptr) >= 0 &&
            H5Dwrite(set, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, memory) >= 0;
  if (memory_space >= 0) H5Sclose(memory_space);
  H5Sclose(file_space);
  return ok;
}

}  // namespace

Hdf5Sink::Hdf5Sink(const std::string& path, LogMetadata meta)
    : file_(std::make_unique<OutputFile>(path)), meta_(std::move(meta)) {
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  PrepareHdf5();
  h5file_ = H5Fcreate(file_->temp().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (h5file_ < 0) ThrowHdf5Error(path, "H5Fcreate");
  if (!WriteStringAttribute(h5file_, "diagram_name", meta_.diagram_name) ||
      !WriteStringAttribute(h5file_, "diagram_file", meta_.diagram_file) ||
      !WriteStringAttribute(h5file_, "diagram_yaml", meta_.diagram_yaml)) {
    CloseAll();
    ThrowHdf5Error(path, "H5Awrite of the diagram's attributes");
  }
}

Hdf5Sink::~Hdf5Sink() {
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  CloseAll();
}

void Hdf5Sink::CloseAll() {
  for (hid_t& set : datasets_)
    if (set >= 0) H5Dclose(set), set = -1;
  if (time_set_ >= 0) H5Dclose(time_set_), time_set_ = -1;
  if (h5file_ >= 0) H5Fclose(h5file_), h5file_ = -1;
}

void Hdf5Sink::Begin(const std::vector<std::string>& columns) {
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  width_ = columns.size();
  signals_ = GroupSignals(columns);
  times_.assign(kBlockRows, 0.0);
  values_.assign(kBlockRows * std::max<size_t>(width_, 1), 0.0);
  time_set_ = CreateExtensible(h5file_, "t", 0);
  if (time_set_ < 0) ThrowHdf5Error(file_->path(), "H5Dcreate2 of /t");
  for (const LoggedSignal& s : signals_) {
    const std::string link = Hdf5LinkName(s.name);
    const hid_t set = CreateExtensible(h5file_, link, static_cast<hsize_t>(s.width));
    if (set < 0) ThrowHdf5Error(file_->path(), "H5Dcreate2 of /" + link);
    datasets_.push_back(set);
    std::vector<std::string> labels;
    bool labelled = false;
    for (int j = 0; j < s.width; ++j) {
      auto it = meta_.column_labels.find(columns[s.first + j]);
      labels.push_back(it == meta_.column_labels.end() ? "" : it->second);
      labelled = labelled || it != meta_.column_labels.end();
    }
    auto unit = meta_.column_units.find(columns[s.first]);
    if (!WriteStringAttribute(set, "name", s.name) ||
        (unit != meta_.column_units.end() && !WriteStringAttribute(set, "unit", unit->second)) ||
        (labelled && !WriteStringsAttribute(set, "labels", labels)))
      ThrowHdf5Error(file_->path(), "H5Awrite of the attributes of /" + link);
  }
}

void Hdf5Sink::Record(double t, const double* values, int n) {
  if (failed_) return;
  times_[buffered_] = t;
  std::memcpy(values_.data() + buffered_ * width_, values, sizeof(double) * std::min<size_t>(n, width_));
  if (++buffered_ == kBlockRows) Flush();
}

void Hdf5Sink::Flush() {
  if (buffered_ == 0) return;
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  bool ok = AppendRows(time_set_, written_, buffered_, 0, times_.data(), kBlockRows, 1, 0);
  const hsize_t block_width = std::max<size_t>(width_, 1);
  for (size_t i = 0; ok && i < signals_.size(); ++i)
    ok = AppendRows(datasets_[i], written_, buffered_, signals_[i].width, values_.data(), kBlockRows,
                    block_width, signals_[i].first);
  if (!ok) {
    failed_ = true;
    ThrowHdf5Error(file_->path(), "writing rows (H5Dset_extent, H5Dwrite)");
  }
  written_ += buffered_;
  buffered_ = 0;
}

void Hdf5Sink::Finish(std::string_view failure) {
  if (failed_) throw WriteError(file_->path(), "an earlier write failed");
  if (time_set_ < 0) Begin({});  // a run that failed before its first row: an empty /t
  Flush();
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  if (!failure.empty() && !WriteStringAttribute(h5file_, "stopped", std::string(failure)))
    ThrowHdf5Error(file_->path(), "H5Awrite of 'stopped'");
  if (H5Fflush(h5file_, H5F_SCOPE_GLOBAL) < 0) ThrowHdf5Error(file_->path(), "H5Fflush");
  for (hid_t& set : datasets_)
    if (H5Dclose(set) < 0) ThrowHdf5Error(file_->path(), "H5Dclose");
    else set = -1;
  if (H5Dclose(time_set_) < 0) ThrowHdf5Error(file_->path(), "H5Dclose of /t");
  time_set_ = -1;
  const hid_t file = h5file_;
  h5file_ = -1;
  if (H5Fclose(file) < 0) ThrowHdf5Error(file_->path(), "H5Fclose");
  file_->Commit();
}

}  // namespace blockflow
