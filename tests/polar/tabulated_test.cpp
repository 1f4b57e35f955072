// Tabulated AS6092 polar: exact at the nodes, monotone cubic (C1, no overshoot) between them,
// linear in ln Re between tables, gaps interpolated across, and every use of the extension
// counted.
#include "flapsim/polar/tabulated.hpp"

#include <cmath>
#include <string>
#include <vector>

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

TabulatedPolar as6092() {
  return load_tabulated_polar(
      {kAirfoils + "as6092_Re100k_N9.pol", kAirfoils + "as6092_Re250k_N9.pol",
       kAirfoils + "as6092_Re140k_N9.pol", kAirfoils + "as6092_Re180k_N9.pol"});
}

TEST(TabulatedPolar, ReturnsTabulatedValuesAtNodes) {
  const TabulatedPolar p = as6092();
  ASSERT_EQ(p.tables().size(), 4u);
  EXPECT_EQ(p.re_min(), 1e5);
  EXPECT_EQ(p.re_max(), 2.5e5);
  for (const XfoilPolar& t : p.tables())
    for (std::size_t i = 0; i < t.alpha.size(); ++i) {
      const Coefficients c = p.at(t.alpha[i], t.re);
      // At a node the interpolation weight is exactly 0 or 1: only round-off of one fused
      // multiply-add separates the result from the table (1e-15 relative).
      EXPECT_NEAR(c.cl, t.cl[i], 1e-14) << t.file << " row " << t.line[i];
      EXPECT_NEAR(c.cd, t.cd[i], 1e-14) << t.file << " row " << t.line[i];
      EXPECT_NEAR(c.cm, t.cm[i], 1e-14) << t.file << " row " << t.line[i];
      EXPECT_FALSE(c.alpha_extended);
      EXPECT_FALSE(c.re_outside);
    }
  EXPECT_EQ(p.usage().extended(), 0);
  EXPECT_EQ(p.usage().re_below + p.usage().re_above, 0);
}

TEST(TabulatedPolar, MonotoneCubicBetweenAlphaNodes) {
  const TabulatedPolar p = as6092();
  for (const XfoilPolar& t : p.tables())
    for (std::size_t i = 0; i + 1 < t.alpha.size(); ++i)
      for (double f : {0.1, 0.25, 0.5, 0.75, 0.9}) {
        const double a = (1 - f) * t.alpha[i] + f * t.alpha[i + 1];
        const Coefficients c = p.at(a, t.re);
        // Shape preservation (Fritsch-Carlson): inside an interval the interpolant stays
        // between its two node values (to round-off), so no new extremum appears: at the
        // AS6092 jump near -3 deg a spline would overshoot, this does not.
        const auto between = [&](double v, const std::vector<double>& y) {
          return v >= std::min(y[i], y[i + 1]) - 1e-14 && v <= std::max(y[i], y[i + 1]) + 1e-14;
        };
        EXPECT_TRUE(between(c.cl, t.cl)) << t.file << " alpha " << a;
        EXPECT_TRUE(between(c.cd, t.cd)) << t.file << " alpha " << a;
        EXPECT_TRUE(between(c.cm, t.cm)) << t.file << " alpha " << a;
      }
  // A straight run of nodes is reproduced exactly: the harmonic-mean slope of two equal
  // secants is that secant, and the cubic through it is the line. Check on a synthetic table.
  XfoilPolar lin;
  lin.re = 1e5;
  for (int i = 0; i < 6; ++i) {
    lin.alpha.push_back((i - 2) * kDegToRad);
    lin.cl.push_back(0.1 + 0.11 * (i - 2));
    lin.cd.push_back(0.01);
    lin.cm.push_back(-0.05);
  }
  const TabulatedPolar pl({lin});
  const double a = 0.3 * kDegToRad;  // interval 2 of 5: interior slopes on both sides
  EXPECT_NEAR(pl.at(a, 1e5).cl, 0.1 + 0.11 * 0.3, 1e-13);
}

TEST(TabulatedPolar, SlopeIsContinuousAtNodes) {
  // C1: the one-sided slopes at every interior node agree (the Newton circulation solve of the
  // lifting line needs a continuous dC_L/dalpha; the linear table had a jump at every node).
  const TabulatedPolar p = as6092();
  const XfoilPolar& t = p.tables()[1];  // 1.4e5
  const double e = 1e-7;                // rad; one-sided differences, error O(e C'')
  for (std::size_t i = 1; i + 1 < t.alpha.size(); ++i) {
    const double a = t.alpha[i];
    const double left = (p.at(a, t.re).cl - p.at(a - e, t.re).cl) / e;
    const double right = (p.at(a + e, t.re).cl - p.at(a, t.re).cl) / e;
    const double secant = std::abs(t.cl[i + 1] - t.cl[i - 1]) / (t.alpha[i + 1] - t.alpha[i - 1]);
    // |C''| <= ~6 |secant| / h on these tables (h = 0.5 deg): difference error < 1e-3 x slope.
    EXPECT_NEAR(left, right, 1e-3 * std::max(1.0, 10 * secant)) << "node " << a * kRadToDeg;
  }
  // Zero slope at the table ends, so that the extension's blend (which starts with zero
  // slope) joins it C1 as well.
  const double a1 = t.alpha.back();
  EXPECT_NEAR((p.at(a1, t.re).cl - p.at(a1 - e, t.re).cl) / e, 0.0, 1e-3);
  EXPECT_NEAR((p.at(a1 + e, t.re).cl - p.at(a1, t.re).cl) / e, 0.0, 1e-3);
}

TEST(TabulatedPolar, ContinuousInAlphaAndRe) {
  const TabulatedPolar p = as6092();
  // Three times the largest secant slope of any table bounds |dC/dalpha| (per rad) of the
  // monotone cubic (Fritsch-Carlson node slopes are at most 3 x the adjacent secants, and the
  // Hermite cubic's slope inside an interval is bounded by its end slopes and 1.5 x the
  // secant), so it bounds the change over a small step.
  double smax = 0;
  for (const XfoilPolar& t : p.tables())
    for (std::size_t i = 0; i + 1 < t.alpha.size(); ++i)
      for (const auto* v : {&t.cl, &t.cd, &t.cm})
        smax = std::max(smax, 3 * std::abs((*v)[i + 1] - (*v)[i]) / (t.alpha[i + 1] - t.alpha[i]));
  const double da = 1e-3 * kDegToRad;
  for (double re : {1e5, 1.2e5, 1.8e5, 2.2e5}) {
    Coefficients prev = p.at(-10 * kDegToRad, re);
    for (double a = -10 * kDegToRad + da; a <= 16 * kDegToRad; a += da) {
      const Coefficients c = p.at(a, re);
      // Lipschitz bound with a factor 1.01 for round-off; a jump anywhere would exceed it.
      ASSERT_LE(std::abs(c.cl - prev.cl), 1.01 * smax * da) << "Re " << re << " alpha " << a;
      ASSERT_LE(std::abs(c.cd - prev.cd), 1.01 * smax * da);
      ASSERT_LE(std::abs(c.cm - prev.cm), 1.01 * smax * da);
      prev = c;
    }
  }
  // Continuous in Re across a tabulated Re (1.4e5): both sides approach the table value.
  const double a = 3 * kDegToRad;
  const Coefficients at = p.at(a, 1.4e5);
  EXPECT_NEAR(p.at(a, 1.4e5 * (1 - 1e-9)).cl, at.cl, 1e-8);
  EXPECT_NEAR(p.at(a, 1.4e5 * (1 + 1e-9)).cl, at.cl, 1e-8);
}

TEST(TabulatedPolar, LinearInLogRe) {
  const TabulatedPolar p = as6092();
  const XfoilPolar& lo = p.tables()[2];  // 1.8e5
  const XfoilPolar& hi = p.tables()[3];  // 2.5e5
  ASSERT_EQ(lo.alpha.size(), hi.alpha.size());
  const double re = std::sqrt(lo.re * hi.re);  // ln Re halfway
  for (std::size_t i = 0; i < lo.alpha.size(); ++i) {
    const Coefficients c = p.at(lo.alpha[i], re);
    EXPECT_NEAR(c.cl, 0.5 * (lo.cl[i] + hi.cl[i]), 1e-12);
    EXPECT_NEAR(c.cd, 0.5 * (lo.cd[i] + hi.cd[i]), 1e-12);
  }
}

TEST(TabulatedPolar, GapIsInterpolatedAcross) {
  const TabulatedPolar p = as6092();
  // Re 1e5, alpha = -7.0 did not converge; neighbours -7.5 (-0.3331) and -6.5 (-0.3133): one
  // wider interval, whose interpolant stays between them.
  const Coefficients c = p.at(-7.0 * kDegToRad, 1e5);
  EXPECT_GE(c.cl, -0.3331);
  EXPECT_LE(c.cl, -0.3133);
  EXPECT_GE(c.cd, 0.09105);
  EXPECT_LE(c.cd, 0.10241);
  EXPECT_FALSE(c.alpha_extended);
}

TEST(TabulatedPolar, UsesTableAcrossNegativeStall) {
  const TabulatedPolar p = as6092();
  // Between -2.5 deg (CL -0.0028) and -2.0 deg (0.2112) at Re 1e5: the jump of the lower-surface
  // separation. A fitted slope (5.15/rad about alpha_L0 = -7.04 deg) would give 0.43 here; the
  // table's interpolant stays inside the jump.
  const Coefficients c = p.at(-2.25 * kDegToRad, 1e5);
  EXPECT_GT(c.cl, -0.0028);
  EXPECT_LT(c.cl, 0.2112);
}

TEST(TabulatedPolar, ExtensionIsCountedAndContinuous) {
  const TabulatedPolar p = as6092();
  const XfoilPolar& t = p.tables()[0];
  // Just past the last node: counted, and equal to the edge value to first order.
  const Coefficients e = p.at(16 * kDegToRad + 1e-9, 1e5);
  EXPECT_TRUE(e.alpha_extended);
  EXPECT_NEAR(e.cl, t.cl.back(), 1e-9);
  EXPECT_NEAR(e.cd, t.cd.back(), 1e-9);
  // Past the blend width (10 deg): pure flat plate, C_L = 2 sin a cos a, C_D = CD0 + 2 sin^2 a.
  const double a = 40 * kDegToRad;
  const Coefficients f = p.at(a, 1e5);
  const double cd0 = *std::min_element(t.cd.begin(), t.cd.end());
  EXPECT_NEAR(f.cl, 2 * std::sin(a) * std::cos(a), 1e-12);
  EXPECT_NEAR(f.cd, cd0 + 2 * std::sin(a) * std::sin(a), 1e-12);
  const Coefficients b = p.at(-30 * kDegToRad, 1.8e5);
  EXPECT_TRUE(b.alpha_extended);
  EXPECT_LT(b.cl, -0.5);  // flat plate at -30 deg: 2 sin cos = -0.87
  const PolarUsage u = p.usage();
  EXPECT_EQ(u.lookups, 3);
  EXPECT_EQ(u.alpha_above, 2);
  EXPECT_EQ(u.alpha_below, 1);
  // Reynolds number outside 1e5..2.5e5: edge table, counted.
  const Coefficients lo = p.at(2 * kDegToRad, 5e4);
  EXPECT_TRUE(lo.re_outside);
  EXPECT_EQ(lo.cl, p.at(2 * kDegToRad, 1e5).cl);
  EXPECT_TRUE(p.at(2 * kDegToRad, 4e5).re_outside);
  EXPECT_EQ(p.usage().re_below, 1);
  EXPECT_EQ(p.usage().re_above, 1);
  p.at(2 * kDegToRad, 2e5);
  EXPECT_EQ(p.usage().re_below + p.usage().re_above, 2);
  const_cast<TabulatedPolar&>(p).reset_usage();
  EXPECT_EQ(p.usage().lookups, 0);
}

TEST(TabulatedPolar, HoldEdgeExtensionKeepsTheEdgeCoefficientsAndIsCounted) {
  FlatPlateExtension ext;
  ext.model = ExtensionModel::kHoldEdge;
  const std::vector<std::string> files{kAirfoils + "as6092_Re100k_N9.pol",
                                       kAirfoils + "as6092_Re250k_N9.pol"};
  const TabulatedPolar p = load_tabulated_polar(files, ext);
  const TabulatedPolar fp = load_tabulated_polar(files);
  const XfoilPolar& t = p.tables()[0];
  // At Re 1e5 exactly the first table: beyond its ends the edge rows, at any distance.
  for (double a : {16.5, 25.0, 40.0, 89.0}) {
    const Coefficients c = p.at(a * kDegToRad, 1e5);
    EXPECT_TRUE(c.alpha_extended);
    EXPECT_EQ(c.cl, t.cl.back()) << a;
    EXPECT_EQ(c.cd, t.cd.back()) << a;
    EXPECT_EQ(c.cm, t.cm.back()) << a;
  }
  const Coefficients b = p.at(-35 * kDegToRad, 1e5);
  EXPECT_EQ(b.cl, t.cl.front());
  EXPECT_EQ(b.cd, t.cd.front());
  // Inside the table both models agree exactly (the extension is not used).
  for (double a : {-9.5, -3.0, 0.0, 7.25, 15.9}) {
    const Coefficients h = p.at(a * kDegToRad, 1.6e5), f = fp.at(a * kDegToRad, 1.6e5);
    EXPECT_FALSE(h.alpha_extended);
    EXPECT_EQ(h.cl, f.cl);
    EXPECT_EQ(h.cd, f.cd);
    EXPECT_EQ(h.cm, f.cm);
  }
  // Counted as the flat-plate extension is: 4 above, 1 below, 10 lookups.
  EXPECT_EQ(p.usage().alpha_above, 4);
  EXPECT_EQ(p.usage().alpha_below, 1);
  EXPECT_EQ(p.usage().lookups, 10);
  EXPECT_THAT(p.describe(), HasSubstr("hold-edge"));
  EXPECT_THAT(fp.describe(), HasSubstr("flat-plate"));
}

TEST(ExtensionModel, NamesRoundTripAndUnknownIsAnInputError) {
  for (ExtensionModel m : {ExtensionModel::kFlatPlate, ExtensionModel::kHoldEdge})
    EXPECT_EQ(parse_extension_model(extension_model_name(m), "x"), m);
  EXPECT_THROW(parse_extension_model("clamp", "polar.extension"), InputError);
}

TEST(TabulatedPolar, MixedSetsAreInputErrors) {
  EXPECT_THAT(
      [] {
        load_tabulated_polar({kData + "good_7col.pol", kData + "same_re_copy.pol"});
      },
      ::testing::ThrowsMessage<InputError>(AllOf(HasSubstr("same Reynolds number"),
                                                 HasSubstr("good_7col.pol"),
                                                 HasSubstr("same_re_copy.pol"))));
  EXPECT_THAT(
      [] {
        load_tabulated_polar({kData + "good_7col.pol", kData + "ncrit5_re2e5.pol"});
      },
      ::testing::ThrowsMessage<InputError>(
          AllOf(HasSubstr("Ncrit"), HasSubstr("ncrit5_re2e5.pol"))));
}

}  // namespace
}  // namespace flapsim::polar
