// timeseries.csv: one header line of column names that carry their units (e.g. "t_s", "Fz_N",
// "pitch_deg"), then one row per step. Values are written with 12 significant digits; the file
// is flushed after each row so a run that stops early still leaves readable rows.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace flapsim::io {

class CsvWriter {
 public:
  /// Opens (truncates) path and writes the header. Throws RunError on I/O failure.
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  /// Continues a file written by an earlier run (resume): keeps its first `bytes` bytes (the
  /// header and `rows` rows, as bytes() and rows() said then), drops the rest and appends.
  /// Throws InputError (path) if the file is shorter or its header is not `columns`.
  CsvWriter(const std::string& path, std::vector<std::string> columns, std::size_t rows,
            std::size_t bytes);
  /// Appends one row; values.size() must equal the number of columns.
  void row(const std::vector<double>& values);
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  std::size_t bytes() const { return bytes_; }  ///< written so far, header included

 private:
  std::string path_;
  std::ofstream f_;
  std::vector<std::string> columns_;
  std::size_t rows_ = 0;
  std::size_t bytes_ = 0;
  std::string header() const;
};

}  // namespace flapsim::io
