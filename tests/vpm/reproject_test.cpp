// Reprojection (paper section 2.2, every 20 steps; case reprojection): afterwards max|div omega|
// is at round-off relative to max|omega|/h, the gradient part added to a ring is removed and
// the ring kept. The bounds are the case's (validation/reprojection.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/validation/reprojection.hpp"
#include "flapsim/vpm/reproject.hpp"
#include "flapsim/vpm/solver.hpp"

using namespace flapsim;
using namespace flapsim::vpm;
using namespace flapsim::validation;

TEST(Reprojection, DivergenceDropsToRoundOff) {
  const ReprojectionCase c;  // n = 40, curl method
  const ReprojectionResult r = run_reprojection(c);
  EXPECT_GT(r.div_before, 0.05);  // the pollution is strongly divergent
  // Round-off: div_h curl_h = 0 exactly in exact arithmetic; in doubles each node sums ~60
  // products of order max|omega|/h.
  EXPECT_LT(r.div_after, c.div_tolerance) << "before " << r.div_before;
}

TEST(Reprojection, RemovesTheGradientPartAndKeepsTheRing) {
  const ReprojectionCase c;
  const ReprojectionResult r = run_reprojection(c);
  // The pollution is 21% of max|omega|; after projection what remains (measured 1.8%, i.e.
  // 8% of the pollution) is the discretisation error of a ring at a/h = 3.1 (curl_h's O((kh)^4)
  // and the regularised Green's function's smoothing after two defect corrections) plus what
  // the discrete Biot-Savart leaves of the gradient part.
  EXPECT_GT(r.pollution, 0.2);
  EXPECT_LT(r.residual, c.residual_tolerance * r.pollution) << "before " << r.pollution;
  EXPECT_TRUE(r.passed);
}

TEST(Reprojection, GradientVariantLeavesGridScaleDivergence) {
  // The comparison variant does not reach round-off: documents why Curl is the default.
  const PollutedRing c = polluted_ring(40);
  VpmOptions o = c.options;
  o.reprojection = ReprojectionMethod::Gradient;
  VpmSolver s(o);
  s.add_vorticity_field(c.polluted);
  const double before = s.diagnostics().max_div_vorticity;
  s.reproject_now();
  const double after = s.diagnostics().max_div_vorticity;
  EXPECT_LT(after, 0.5 * before);  // it does reduce the (smooth) divergence ...
  EXPECT_GT(after / (s.diagnostics().max_vorticity / o.grid.h), 1e-8);  // ... but not to round-off
}
