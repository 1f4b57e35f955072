#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "flapsim/io/csv.hpp"

using namespace flapsim::io;

TEST(Csv, HeaderCarriesUnitsAndRowsReadBack) {
  const auto p = (std::filesystem::temp_directory_path() / "flapsim_csv_test.csv").string();
  {
    CsvWriter w(p, {"t_s", "Fz_N", "pitch_deg"});
    w.row({0.0, -11.77, 2.5});
    w.row({0.0025, 1.0 / 3.0, -1e-12});
    EXPECT_EQ(w.rows(), 2u);
    EXPECT_THROW(w.row({1.0}), std::invalid_argument);  // wrong number of values
  }
  std::ifstream f(p);
  std::string l1, l2, l3;
  std::getline(f, l1);
  std::getline(f, l2);
  std::getline(f, l3);
  EXPECT_EQ(l1, "t_s,Fz_N,pitch_deg");
  EXPECT_EQ(l2, "0,-11.77,2.5");
  EXPECT_EQ(l3, "0.0025,0.333333333333,-1e-12");  // 12 significant digits
}

TEST(Csv, ColumnNamesWithCommasAreRejected) {
  const auto p = (std::filesystem::temp_directory_path() / "flapsim_csv_bad.csv").string();
  EXPECT_THROW(CsvWriter(p, {"a,b"}), std::invalid_argument);
}
