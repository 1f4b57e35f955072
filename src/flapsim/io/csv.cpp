#include "flapsim/io/csv.hpp"

#include <cmath>
#include <cstdio>

#include "flapsim/core/error.hpp"

namespace flapsim::io {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : path_(path), f_(path), columns_(std::move(columns)) {
  if (!f_) throw RunError(-1, "I/O", "cannot open " + path + " for writing");
  FLAPSIM_CHECK(!columns_.empty(), "CSV needs at least one column");
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    FLAPSIM_CHECK(columns_[i].find_first_of(",\"\n") == std::string::npos,
                  "CSV column name must not contain commas or quotes: " + columns_[i]);
    f_ << (i ? "," : "") << columns_[i];
  }
  f_ << "\n";
  f_.flush();
}

void CsvWriter::row(const std::vector<double>& values) {
  FLAPSIM_CHECK(values.size() == columns_.size(),
                path_ + ": row has " + std::to_string(values.size()) + " values for " +
                    std::to_string(columns_.size()) + " columns");
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.12g", values[i]);
    f_ << (i ? "," : "") << buf;
  }
  f_ << "\n";
  f_.flush();
  if (!f_) throw RunError(-1, "I/O", "failed writing " + path_);
  ++rows_;
}

}  // namespace flapsim::io
