// The frozen-wake assembly against a wake that really is frozen: omega(x, t) = f(x + U0 t, y, z)
// (a pattern carried by the free stream -U0 along X without change).
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/wake/frozen_wake.hpp"

namespace fv = flapsim::vpm;
namespace fw = flapsim::wake;

namespace {

fv::Grid grid() {
  fv::Grid g;
  g.h = 0.05;
  g.n = {60, 12, 10};
  g.origin = flapsim::Vec3(-2.0, -0.3, -0.25);
  return g;
}

flapsim::Vec3 pattern(double x, double y, double z) {
  return {std::sin(3 * x) * std::cos(2 * y), std::cos(1.5 * x + z), x * x * 0.1 + y * z};
}

fv::VectorField frozen_field(const fv::Grid& g, double u0, double t) {
  fv::VectorField w = fv::make_vector_field(g);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const flapsim::Vec3 x = g.node(i, j, k);
        const flapsim::Vec3 f = pattern(x[0] + u0 * t, x[1], x[2]);
        for (int c = 0; c < 3; ++c) w.c[c][g.index(i, j, k)] = f[c];
      }
  return w;
}

// Largest difference over the nodes the snapshots reach (x in [x_lo, x_hi]).
double max_error(const fv::Grid& g, const fv::VectorField& a, const fv::VectorField& b, double x_lo,
                 double x_hi) {
  double e = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const double x = g.node(i, j, k)[0];
        if (x < x_lo || x > x_hi) continue;
        for (int c = 0; c < 3; ++c)
          e = std::max(e, std::abs(a.c[c][g.index(i, j, k)] - b.c[c][g.index(i, j, k)]));
      }
  return e;
}

}  // namespace

TEST(FrozenWake, ReproducesAFrozenWakeExactlyWhenTheShiftIsWholeSpacings) {
  // U0 dt = h: every snapshot lands on nodes, so the assembly copies values (round-off).
  const fv::Grid g = grid();
  const double u0 = 15.0, dt = g.h / u0, x_slab = 0.5;
  fw::FrozenWake fz(g, x_slab, g.h, u0);
  const int steps = 30;
  for (int s = 0; s <= steps; ++s) fz.add_snapshot(s * dt, frozen_field(g, u0, s * dt));
  const double t = steps * dt;
  const fv::VectorField got = fz.assemble(t);
  // Reached: x in [x_slab - u0 t, x_slab + h].
  EXPECT_LT(max_error(g, got, frozen_field(g, u0, t), x_slab - u0 * t, x_slab + g.h), 1e-14);
  EXPECT_EQ(fz.snapshots(), std::size_t(steps + 1));
}

TEST(FrozenWake, FractionalShiftsAreSecondOrderAndUnreachedNodesAreZero) {
  // U0 dt = 0.7 h: linear interpolation in X, error <= h^2/8 max|d2f/dx2| = h^2/8 * 9 for the
  // pattern's sin(3x) (textbook bound for linear interpolation).
  const fv::Grid g = grid();
  const double u0 = 10.0, dt = 0.7 * g.h / u0, x_slab = 0.5, width = 2 * g.h;
  fw::FrozenWake fz(g, x_slab, width, u0);
  const int steps = 40;
  for (int s = 0; s <= steps; ++s) fz.add_snapshot(s * dt, frozen_field(g, u0, s * dt));
  const double t = steps * dt;
  const fv::VectorField got = fz.assemble(t);
  const double bound = g.h * g.h / 8 * 9;
  EXPECT_LT(max_error(g, got, frozen_field(g, u0, t), x_slab - u0 * t + width, x_slab), bound);
  // Far downstream of everything shed: zero.
  EXPECT_EQ(got.c[0][g.index(0, 3, 3)], 0.0);
  EXPECT_THROW(fz.assemble(t - dt), std::invalid_argument);
}
