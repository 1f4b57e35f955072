// VTK writers: the files are read back here (XML header, appended offsets, byte counts, values),
// the way ParaView's readers parse them.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "flapsim/io/output.hpp"
#include "flapsim/io/vtk.hpp"

using namespace flapsim::io;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct ArrayInfo {
  std::string name, type;
  int components = 1;
  std::uint64_t offset = 0;
};

/// Parses the DataArray tags (in file order) of a VTK XML file with appended data.
std::vector<ArrayInfo> arrays(const std::string& xml) {
  std::vector<ArrayInfo> out;
  std::regex tag(
      R"re(<DataArray type="(\w+)" Name="([^"]+)"(?: NumberOfComponents="(\d)")? format="appended" offset="(\d+)"/>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator();
       ++it) {
    ArrayInfo a;
    a.type = (*it)[1];
    a.name = (*it)[2];
    a.components = (*it)[3].matched ? std::stoi((*it)[3]) : 1;
    a.offset = std::stoull((*it)[4]);
    out.push_back(a);
  }
  return out;
}

/// Start of the appended block (the byte after '_').
std::size_t appended_start(const std::string& file) {
  const auto p = file.find("<AppendedData encoding=\"raw\">");
  EXPECT_NE(p, std::string::npos);
  const auto u = file.find('_', p);
  return u + 1;
}

template <class T>
std::vector<double> read_block(const std::string& file, std::size_t base, const ArrayInfo& a,
                               std::uint64_t* nbytes_out) {
  std::uint64_t nbytes;
  std::memcpy(&nbytes, file.data() + base + a.offset, sizeof nbytes);
  *nbytes_out = nbytes;
  std::vector<double> v(nbytes / sizeof(T));
  for (std::size_t i = 0; i < v.size(); ++i) {
    T t;
    std::memcpy(&t, file.data() + base + a.offset + 8 + i * sizeof(T), sizeof(T));
    v[i] = static_cast<double>(t);
  }
  return v;
}

fs::path tmpdir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("flapsim_io_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Vti, HeaderOffsetsByteCountsAndValuesReadBack) {
  for (Precision prec : {Precision::Float32, Precision::Float64}) {
    ImageData img;
    img.origin = {-1.0, 0.5, 2.0};
    img.spacing = {0.1, 0.1, 0.1};
    img.points = {4, 3, 2};
    const std::size_t n = 24;
    DataArray s{"omega_mag", 1, {}}, v{"omega", 3, {}};
    for (std::size_t i = 0; i < n; ++i) s.values.push_back(0.25 * i);
    for (std::size_t i = 0; i < 3 * n; ++i) v.values.push_back(-1.5 + 0.125 * i);
    img.point_data = {s, v};
    const fs::path p = tmpdir("vti") / "f.vti";
    write_vti(p.string(), img, prec);
    const std::string file = slurp(p.string());

    EXPECT_NE(
        file.find(
            R"(<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" header_type="UInt64">)"),
        std::string::npos);
    EXPECT_NE(file.find(R"(WholeExtent="0 3 0 2 0 1" Origin="-1 0.5 2" Spacing="0.1 0.1 0.1")"),
              std::string::npos);
    auto as = arrays(file);
    ASSERT_EQ(as.size(), 2u);
    EXPECT_EQ(as[0].name, "omega_mag");
    EXPECT_EQ(as[1].components, 3);
    const std::size_t base = appended_start(file);
    const std::size_t word = prec == Precision::Float32 ? 4 : 8;
    std::uint64_t nb0 = 0, nb1 = 0;
    auto r0 = prec == Precision::Float32 ? read_block<float>(file, base, as[0], &nb0)
                                         : read_block<double>(file, base, as[0], &nb0);
    auto r1 = prec == Precision::Float32 ? read_block<float>(file, base, as[1], &nb1)
                                         : read_block<double>(file, base, as[1], &nb1);
    EXPECT_EQ(as[0].type, prec == Precision::Float32 ? "Float32" : "Float64");
    EXPECT_EQ(nb0, n * word);
    EXPECT_EQ(nb1, 3 * n * word);
    EXPECT_EQ(as[0].offset, 0u);
    EXPECT_EQ(as[1].offset, 8 + nb0);  // blocks are contiguous: count header + data
    // Values chosen exactly representable in float32, so equality is exact.
    EXPECT_EQ(r0, s.values);
    EXPECT_EQ(r1, v.values);
    // The appended section ends right after the last block.
    EXPECT_EQ(file.substr(base + as[1].offset + 8 + nb1), "\n  </AppendedData>\n</VTKFile>\n");
  }
}

TEST(Vti, InconsistentArraySizeIsRejected) {
  ImageData img;
  img.points = {2, 2, 2};
  img.point_data = {DataArray{"bad", 3, std::vector<double>(7, 0.0)}};
  EXPECT_THROW(write_vti((tmpdir("vti_bad") / "f.vti").string(), img), std::invalid_argument);
}

TEST(Vtp, PointsLinesAndPointDataReadBack) {
  PolyData pd;
  pd.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 1}, {0, 1, 1}};
  pd.lines = {{0, 1, 2}, {3, 4}};
  pd.point_data = {DataArray{"gamma", 1, {1, 2, 3, 4, 5}}};
  const fs::path p = tmpdir("vtp") / "l.vtp";
  write_vtp(p.string(), pd);
  const std::string file = slurp(p.string());
  EXPECT_NE(file.find(R"(NumberOfPoints="5" NumberOfVerts="0" NumberOfLines="2")"),
            std::string::npos);
  auto as = arrays(file);
  ASSERT_EQ(as.size(), 4u);  // gamma, Points, connectivity, offsets
  EXPECT_EQ(as[1].name, "Points");
  EXPECT_EQ(as[2].type, "Int64");
  const std::size_t base = appended_start(file);
  std::uint64_t nb;
  EXPECT_EQ(read_block<double>(file, base, as[0], &nb), (std::vector<double>{1, 2, 3, 4, 5}));
  auto pts = read_block<double>(file, base, as[1], &nb);
  EXPECT_EQ(nb, 5u * 3 * 8);
  EXPECT_EQ(pts[6], 1.0);  // point 2 = (1, 1, 0)
  EXPECT_EQ(pts[7], 1.0);
  auto conn = read_block<std::int64_t>(file, base, as[2], &nb);
  EXPECT_EQ(conn, (std::vector<double>{0, 1, 2, 3, 4}));
  auto offs = read_block<std::int64_t>(file, base, as[3], &nb);
  EXPECT_EQ(offs, (std::vector<double>{3, 5}));
}

TEST(Pvd, CollectionIndexesFilesOverTime) {
  const fs::path d = tmpdir("pvd");
  Output out(d.string());
  ImageData img;
  img.points = {2, 2, 2};
  img.point_data = {DataArray{"s", 1, std::vector<double>(8, 1.0)}};
  out.field("omega", 0, 0.0, img);
  out.field("omega", 10, 0.025, img);
  const std::string pvd = slurp((d / "fields" / "omega.pvd").string());
  EXPECT_NE(pvd.find(R"(<DataSet timestep="0" part="0" file="omega_000000.vti"/>)"),
            std::string::npos);
  EXPECT_NE(pvd.find(R"(<DataSet timestep="0.025" part="0" file="omega_000010.vti"/>)"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(d / "fields" / "omega_000010.vti"));
}
