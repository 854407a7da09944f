#include "blockflow/engine/logs/mat_sink.h"

#include <matio.h>

#include <cstring>

#include "blockflow/engine/files.h"
#include "blockflow/engine/logs/mat_writer.h"
#include "blockflow/engine/logs/names.h"

namespace blockflow {

MatSink::MatSink(const std::string& path, Version version, LogMetadata meta)
    : file_(std::make_unique<OutputFile>(path)), version_(version), meta_(std::move(meta)) {}

void MatSink::Begin(const std::vector<std::string>& columns) {
  columns_ = columns;
  times_.clear();
  values_.clear();
}

void MatSink::Record(double t, const double* values, int n) {
  times_.push_back(t);
  values_.insert(values_.end(), values, values + n);
}

void MatSink::Finish(std::string_view failure) {
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  MatWriter writer(*file_, version_ == Version::kMat73);
  const size_t rows = times_.size();
  const size_t width = columns_.size();
  // The text first: the signals' numbers end the file, so that a write cut
  // short shows in the numbers MatWriter compares.
  std::vector<MatField> run;
  run.push_back({"name", MatWriter::Text(meta_.diagram_name)});
  run.push_back({"file", MatWriter::Text(meta_.diagram_file)});
  run.push_back({"yaml", MatWriter::Text(meta_.diagram_yaml)});
  run.push_back({"columns", MatWriter::Texts(columns_)});
  run.push_back({"stopped", MatWriter::Text(std::string(failure))});
  writer.WriteStruct("blockflow_run", std::move(run));
  MatlabNames names({"blockflow_run"});
  const std::vector<LoggedSignal> signals = GroupSignals(columns_);
  std::vector<std::vector<double>> blocks(signals.size());  // live until Close()
  for (size_t i = 0; i < signals.size(); ++i) {
    const LoggedSignal& s = signals[i];
    std::vector<double>& block = blocks[i];
    block.resize(rows * s.width);
    for (int j = 0; j < s.width; ++j)
      for (size_t r = 0; r < rows; ++r) block[j * rows + r] = values_[r * width + s.first + j];
    std::vector<MatField> fields;
    fields.push_back({"name", MatWriter::Text(s.name)});
    auto unit = meta_.column_units.find(columns_[s.first]);
    if (unit != meta_.column_units.end()) fields.push_back({"unit", MatWriter::Text(unit->second)});
    fields.push_back({"time", MatWriter::Doubles(times_.data(), rows, 1)});
    fields.push_back({"values", MatWriter::Doubles(block.data(), rows, s.width)});
    writer.WriteStruct(names.Unique(s.name), std::move(fields));
  }
  writer.Close();
  file_->Commit();
}

}  // namespace blockflow
