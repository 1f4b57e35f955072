// VTK XML writers that ParaView opens directly.
//
// - ImageData (.vti): a uniform grid (origin, spacing, point counts) with point-data arrays,
//   scalars (1 component) or vectors (3), stored raw-binary in an appended block, float32 or
//   float64. Array layout: x fastest, index = i + nx*(j + ny*k); vectors interleaved (xyz).
// - PolyData (.vtp): points, optional polylines (each a list of point indices), point-data
//   arrays (1 or 3 components), appended binary, float64 points.
// - Collection (.pvd): an index of files over time, rewritten after each added entry so a run
//   that stops early still leaves a valid collection.
// Byte counts in the appended block are UInt64 headers (header_type="UInt64").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace flapsim::io {

enum class Precision { Float32, Float64 };

struct DataArray {
  std::string name;
  int components = 1;          ///< 1 (scalar) or 3 (vector)
  std::vector<double> values;  ///< size = components * count, interleaved
};

struct ImageData {
  std::array<double, 3> origin{0, 0, 0};   ///< m, position of point (0,0,0)
  std::array<double, 3> spacing{1, 1, 1};  ///< m
  std::array<int, 3> points{1, 1, 1};      ///< point counts per axis
  std::vector<DataArray> point_data;
};

struct PolyData {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::int64_t>> lines;  ///< polylines as point indices
  std::vector<DataArray> point_data;
};

/// Writes a .vti file; throws RunError (quantity "I/O") on failure, std::invalid_argument on
/// inconsistent array sizes.
void write_vti(const std::string& path, const ImageData& img, Precision prec = Precision::Float32);
/// Writes a .vtp file (point data stored in float64 unless prec says float32).
void write_vtp(const std::string& path, const PolyData& poly, Precision prec = Precision::Float64);

/// A .pvd collection: add(time, file relative to the .pvd's folder) rewrites the index.
class Collection {
 public:
  struct Entry {
    double time;
    int part;
    std::string file;
  };
  explicit Collection(std::string pvd_path);
  /// A collection that continues with these entries (resume; the index is rewritten).
  Collection(std::string pvd_path, std::vector<Entry> entries);
  void add(double time, const std::string& relative_file, int part = 0);
  const std::string& path() const { return path_; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace flapsim::io
