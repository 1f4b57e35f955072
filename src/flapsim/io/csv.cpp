#include "flapsim/io/csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "flapsim/core/error.hpp"

namespace flapsim::io {

std::string CsvWriter::header() const {
  FLAPSIM_CHECK(!columns_.empty(), "CSV needs at least one column");
  std::string h;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    FLAPSIM_CHECK(columns_[i].find_first_of(",\"\n") == std::string::npos,
                  "CSV column name must not contain commas or quotes: " + columns_[i]);
    h += (i ? "," : "") + columns_[i];
  }
  return h + "\n";
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : path_(path), f_(path), columns_(std::move(columns)) {
  if (!f_) throw RunError(-1, "I/O", "cannot open " + path + " for writing");
  const std::string h = header();
  f_ << h;
  f_.flush();
  bytes_ = h.size();
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns, std::size_t rows,
                     std::size_t bytes)
    : path_(path), columns_(std::move(columns)), rows_(rows), bytes_(bytes) {
  namespace fs = std::filesystem;
  const std::string h = header();
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size < bytes || bytes < h.size())
    throw InputError(path, "cannot continue the time series: the file is missing or shorter (" +
                               std::to_string(ec ? 0 : size) + " bytes) than the checkpoint's " +
                               std::to_string(bytes) + " bytes");
  {
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    if (first + "\n" != h)
      throw InputError(path, "cannot continue the time series: its columns are not the run's");
  }
  fs::resize_file(path, bytes, ec);
  if (ec) throw RunError(-1, "I/O", "cannot truncate " + path + ": " + ec.message());
  f_.open(path, std::ios::app);
  if (!f_) throw RunError(-1, "I/O", "cannot open " + path + " for appending");
}

void CsvWriter::row(const std::vector<double>& values) {
  FLAPSIM_CHECK(values.size() == columns_.size(),
                path_ + ": row has " + std::to_string(values.size()) + " values for " +
                    std::to_string(columns_.size()) + " columns");
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.12g", values[i]);
    const std::size_t n = std::strlen(buf);
    f_ << (i ? "," : "") << buf;
    bytes_ += n + 1;  // the value and its comma or the newline
  }
  f_ << "\n";
  f_.flush();
  if (!f_) throw RunError(-1, "I/O", "failed writing " + path_);
  ++rows_;
}

}  // namespace flapsim::io
