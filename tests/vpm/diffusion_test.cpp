// Viscous diffusion (issue 4 acceptance): a Lamb-Oseen column, periodic along its axis, decays
// as omega_max = Gamma/(pi (sigma0^2 + 4 nu t)); peak and circulation profile within 1%.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/vpm/validation.hpp"

using namespace flapsim::vpm;

TEST(Diffusion, LambOseenColumnDecaysAsTheClosedForm) {
  DiffusionCase c;  // sigma^2 doubles over the run (4 nu t_end = sigma0^2)
  const DiffusionResult r = run_diffusion(c);
  // 1% (issue 4); the peak halves over the run, so a 1% error is 2% of the change.
  EXPECT_LT(std::fabs(r.peak_rel_error), 0.01) << r.peak_measured << " vs " << r.peak_reference;
  EXPECT_LT(r.circulation_max_rel_error, 0.01);
  // The decay really happened (the test could not pass on a frozen column):
  EXPECT_LT(r.peak_measured, 0.55 * c.gamma / (M_PI * c.sigma0 * c.sigma0));
}
