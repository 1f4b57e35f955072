// VTK XML writers (format: "VTK User's Guide", XML file formats; appended raw binary data).
// Each data array is one block in the appended section: a UInt64 byte count followed by the
// values, little-endian (the byte_order attribute says so). `offset` attributes count bytes from
// the first byte after the '_' marker.
#include "flapsim/io/vtk.hpp"

#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flapsim/core/error.hpp"

namespace flapsim::io {

namespace {

struct Block {
  std::vector<char> bytes;
};

template <class T>
Block make_block(const std::vector<double>& v) {
  Block b;
  const std::uint64_t nbytes = v.size() * sizeof(T);
  b.bytes.resize(sizeof(std::uint64_t) + nbytes);
  std::memcpy(b.bytes.data(), &nbytes, sizeof nbytes);
  char* p = b.bytes.data() + sizeof nbytes;
  for (double x : v) {
    T t = static_cast<T>(x);
    std::memcpy(p, &t, sizeof t);
    p += sizeof t;
  }
  return b;
}

Block block(const std::vector<double>& v, Precision prec) {
  return prec == Precision::Float32 ? make_block<float>(v) : make_block<double>(v);
}

template <class T>
Block int_block(const std::vector<T>& v) {
  Block b;
  const std::uint64_t nbytes = v.size() * sizeof(T);
  b.bytes.resize(sizeof(std::uint64_t) + nbytes);
  std::memcpy(b.bytes.data(), &nbytes, sizeof nbytes);
  if (nbytes) std::memcpy(b.bytes.data() + sizeof nbytes, v.data(), nbytes);
  return b;
}

/// Shortest text that reads back to the same double (std::to_chars).
std::string num(double x) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string triple(const std::array<double, 3>& a) {
  return num(a[0]) + " " + num(a[1]) + " " + num(a[2]);
}

const char* type_name(Precision p) { return p == Precision::Float32 ? "Float32" : "Float64"; }

/// Collects blocks and hands out their offsets.
class Appended {
 public:
  std::uint64_t add(Block b) {
    std::uint64_t off = size_;
    size_ += b.bytes.size();
    blocks_.push_back(std::move(b));
    return off;
  }
  void write(std::ostream& os) const {
    os << "  <AppendedData encoding=\"raw\">\n   _";
    for (const auto& b : blocks_)
      os.write(b.bytes.data(), static_cast<std::streamsize>(b.bytes.size()));
    os << "\n  </AppendedData>\n";
  }

 private:
  std::vector<Block> blocks_;
  std::uint64_t size_ = 0;
};

void check_array(const DataArray& a, std::size_t count) {
  FLAPSIM_CHECK(a.components == 1 || a.components == 3,
                "VTK array '" + a.name + "' must have 1 or 3 components");
  FLAPSIM_CHECK(a.values.size() == count * static_cast<std::size_t>(a.components),
                "VTK array '" + a.name + "' has " + std::to_string(a.values.size()) +
                    " values, expected " + std::to_string(count * a.components));
}

void data_array_xml(std::ostream& os, const DataArray& a, Precision prec, std::uint64_t off) {
  os << "      <DataArray type=\"" << type_name(prec) << "\" Name=\"" << a.name
     << "\" NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\"" << off
     << "\"/>\n";
}

void write_file(const std::string& path, const std::string& xml_head, const Appended& app,
                const std::string& xml_tail) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw RunError(-1, "I/O", "cannot open " + path + " for writing");
  f << xml_head;
  app.write(f);
  f << xml_tail;
  if (!f) throw RunError(-1, "I/O", "failed writing " + path);
}

const char* header(const char* type) {
  static thread_local std::string s;
  s = std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + type +
      "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  return s.c_str();
}

}  // namespace

void write_vti(const std::string& path, const ImageData& img, Precision prec) {
  const std::size_t count = static_cast<std::size_t>(img.points[0]) * img.points[1] * img.points[2];
  FLAPSIM_CHECK(img.points[0] > 0 && img.points[1] > 0 && img.points[2] > 0,
                "ImageData needs positive point counts");
  Appended app;
  std::ostringstream os;
  os << header("ImageData");
  const std::string extent = "0 " + std::to_string(img.points[0] - 1) + " 0 " +
                             std::to_string(img.points[1] - 1) + " 0 " +
                             std::to_string(img.points[2] - 1);
  os << " <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << triple(img.origin)
     << "\" Spacing=\"" << triple(img.spacing) << "\">\n";
  os << "  <Piece Extent=\"" << extent << "\">\n   <PointData>\n";
  for (const auto& a : img.point_data) {
    check_array(a, count);
    data_array_xml(os, a, prec, app.add(block(a.values, prec)));
  }
  os << "   </PointData>\n   <CellData/>\n  </Piece>\n </ImageData>\n";
  write_file(path, os.str(), app, "</VTKFile>\n");
}

void write_vtp(const std::string& path, const PolyData& poly, Precision prec) {
  const std::size_t np = poly.points.size();
  Appended app;
  std::ostringstream os;
  os << header("PolyData");
  os << " <PolyData>\n  <Piece NumberOfPoints=\"" << np << "\" NumberOfVerts=\"0\" NumberOfLines=\""
     << poly.lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  os << "   <PointData>\n";
  for (const auto& a : poly.point_data) {
    check_array(a, np);
    data_array_xml(os, a, prec, app.add(block(a.values, prec)));
  }
  os << "   </PointData>\n   <Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * np);
  for (const auto& p : poly.points) xyz.insert(xyz.end(), p.begin(), p.end());
  os << "      <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"appended\" offset=\""
     << app.add(block(xyz, Precision::Float64)) << "\"/>\n   </Points>\n";
  std::vector<std::int64_t> conn, offs;
  for (const auto& l : poly.lines) {
    for (auto i : l) {
      FLAPSIM_CHECK(i >= 0 && static_cast<std::size_t>(i) < np, "polyline index out of range");
      conn.push_back(i);
    }
    offs.push_back(static_cast<std::int64_t>(conn.size()));
  }
  os << "   <Lines>\n"
     << "      <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\""
     << app.add(int_block(conn)) << "\"/>\n"
     << "      <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\""
     << app.add(int_block(offs)) << "\"/>\n   </Lines>\n";
  os << "  </Piece>\n </PolyData>\n";
  write_file(path, os.str(), app, "</VTKFile>\n");
}

Collection::Collection(std::string pvd_path) : path_(std::move(pvd_path)) { write(); }

Collection::Collection(std::string pvd_path, std::vector<Entry> entries)
    : path_(std::move(pvd_path)), entries_(std::move(entries)) {
  write();
}

void Collection::add(double time, const std::string& relative_file, int part) {
  entries_.push_back({time, part, relative_file});
  write();
}

void Collection::write() const {
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw RunError(-1, "I/O", "cannot open " + tmp + " for writing");
    f.precision(12);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n <Collection>\n";
    for (const auto& e : entries_)
      f << "  <DataSet timestep=\"" << e.time << "\" part=\"" << e.part << "\" file=\"" << e.file
        << "\"/>\n";
    f << " </Collection>\n</VTKFile>\n";
    if (!f) throw RunError(-1, "I/O", "failed writing " + tmp);
  }
  std::filesystem::rename(tmp, path_);  // atomic: a reader never sees a half-written index
}

}  // namespace flapsim::io
