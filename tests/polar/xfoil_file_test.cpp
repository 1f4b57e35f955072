// Reading XFOIL polar files: the shipped AS6092 polars, and a set of malformed files each of
// which must give an InputError naming the file, the line and the problem.
#include "flapsim/polar/xfoil_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::polar {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kAirfoils = std::string(FLAPSIM_SOURCE_DIR) + "/data/airfoils/";
const std::string kData = std::string(FLAPSIM_SOURCE_DIR) + "/tests/polar/data/";

TEST(XfoilFile, ReadsShippedPolarWithItsGap) {
  const XfoilPolar p = read_xfoil_polar(kAirfoils + "as6092_Re100k_N9.pol");
  EXPECT_EQ(p.re, 1e5);
  EXPECT_EQ(p.ncrit, 9.0);
  EXPECT_EQ(p.mach, 0.0);
  EXPECT_EQ(p.airfoil, "AS6092 | Ananda-Selig | AIAA Paper 2018-0310");
  // -10..16 deg in 0.5 deg steps is 53 points; -7.0 did not converge (README): 52 rows.
  ASSERT_EQ(p.alpha.size(), 52u);
  EXPECT_DOUBLE_EQ(p.alpha.front(), -10.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(p.alpha.back(), 16.0 * kDegToRad);
  EXPECT_EQ(p.cl.front(), -0.3828);
  EXPECT_EQ(p.cd.front(), 0.12676);
  EXPECT_EQ(p.cm.front(), -0.0101);
  EXPECT_EQ(p.line.front(), 13);
  // The gap: -7.5 is followed by -6.5.
  std::size_t i = 0;
  while (p.alpha[i] < -7.4 * kDegToRad) ++i;
  EXPECT_DOUBLE_EQ(p.alpha[i - 1], -7.5 * kDegToRad);
  EXPECT_DOUBLE_EQ(p.alpha[i], -6.5 * kDegToRad);
}

TEST(XfoilFile, AllShippedPolarsRead) {
  for (const char* f : {"as6092_Re100k_N9.pol", "as6092_Re140k_N9.pol", "as6092_Re180k_N9.pol",
                        "as6092_Re250k_N9.pol"}) {
    const XfoilPolar p = read_xfoil_polar(kAirfoils + f);
    EXPECT_GE(p.alpha.size(), 52u) << f;
    EXPECT_GT(p.re, 0.99e5) << f;
  }
}

TEST(XfoilFile, DecreasingSweepIsStoredIncreasing) {
  const XfoilPolar p = read_xfoil_polar(kAirfoils + "raw/as6092_re250000_dn.pol");
  EXPECT_EQ(p.re, 2.5e5);
  ASSERT_GE(p.alpha.size(), 2u);
  for (std::size_t i = 1; i < p.alpha.size(); ++i) EXPECT_GT(p.alpha[i], p.alpha[i - 1]);
  EXPECT_DOUBLE_EQ(p.alpha.back(), 0.0);
  EXPECT_EQ(p.cl.back(), 0.5853);  // the alpha = 0 row, first in the file
}

TEST(XfoilFile, ReadsSevenColumnFormat) {
  const XfoilPolar p = read_xfoil_polar(kData + "good_7col.pol");
  ASSERT_EQ(p.alpha.size(), 3u);
  EXPECT_EQ(p.cl[2], 0.1);
  EXPECT_EQ(p.cm[0], -0.05);
}

TEST(XfoilFile, MissingFileIsInputError) {
  EXPECT_THAT([] { read_xfoil_polar(kData + "does_not_exist.pol"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("cannot open")));
}

struct Bad {
  const char* file;
  const char* where;    ///< "file:line" expected in the message
  const char* problem;  ///< part of the message
};

void PrintTo(const Bad& b, std::ostream* os) { *os << b.file; }

class MalformedPolar : public ::testing::TestWithParam<Bad> {};

TEST_P(MalformedPolar, GivesItsClearError) {
  const Bad b = GetParam();
  EXPECT_THAT([&] { read_xfoil_polar(kData + b.file); },
              ::testing::ThrowsMessage<InputError>(
                  AllOf(HasSubstr(std::string(b.where) + ":"), HasSubstr(b.problem))));
}

INSTANTIATE_TEST_SUITE_P(
    XfoilFile, MalformedPolar,
    ::testing::Values(Bad{"no_header.pol", "no_header.pol:1", "not an XFOIL polar"},
                      Bad{"bad_number.pol", "bad_number.pol:14",
                          "bad number '0.0x00' in column CL"},
                      Bad{"overflow.pol", "overflow.pol:14", "bad number '******'"},
                      Bad{"non_monotonic.pol", "non_monotonic.pol:15", "alpha is not monotonic"},
                      Bad{"repeated_alpha.pol", "repeated_alpha.pol:14", "repeats"},
                      Bad{"wrong_columns.pol", "wrong_columns.pol:14", "row has 6 columns"},
                      Bad{"empty_table.pol", "empty_table.pol:12", "empty table"},
                      Bad{"mixed_re.pol", "mixed_re.pol:16", "second polar header"},
                      Bad{"negative_cd.pol", "negative_cd.pol:13", "CD must be positive"},
                      Bad{"missing_cm.pol", "missing_cm.pol:11", "must name alpha, CL, CD and CM"},
                      Bad{"type2.pol", "type2.pol:6", "fixed-Reynolds-number"}),
    [](const auto& info) {
      std::string s = info.param.file;
      return s.substr(0, s.find('.'));
    });

}  // namespace
}  // namespace flapsim::polar
