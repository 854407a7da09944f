#include "blockflow/engine/logs/mat_writer.h"
#include "blockflow/engine/logs/names.h"
#include "blockflow/engine/logs/table_writers.h"

namespace blockflow {

void WriteMatTable(const ColumnTable& table, const std::string& path, bool v73) {
  OutputFile file(path);
  std::lock_guard<std::mutex> lock(LogLibraryMutex());
  MatWriter writer(file, v73);
  // The text first, the numbers at the end (engine/logs/mat_writer.h).
  writer.Write("status", MatWriter::Texts(table.status));
  writer.Write("columns", MatWriter::Texts(table.names));
  writer.Write("stopped", MatWriter::Text(table.stopped));
  MatlabNames names({"status", "columns", "stopped"});
  for (size_t i = 0; i < table.names.size(); ++i)
    writer.Write(names.Unique(table.names[i]),
                 MatWriter::Doubles(table.columns[i].data(), table.columns[i].size(), 1));
  writer.Close();
  file.Commit();
}

}  // namespace blockflow
