// Viscous diffusion (case diffusion): a Lamb-Oseen column, periodic along its axis, decays as
// omega_max = Gamma/(pi (sigma0^2 + 4 nu t)); peak and circulation profile within the case's
// tolerance (validation/diffusion.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/validation/diffusion.hpp"

using namespace flapsim::validation;

TEST(Diffusion, LambOseenColumnDecaysAsTheClosedForm) {
  DiffusionCase c;  // sigma^2 doubles over the run (4 nu t_end = sigma0^2)
  const DiffusionResult r = run_diffusion(c);
  // The peak halves over the run, so the relative error is twice as large on the change.
  EXPECT_LT(std::fabs(r.peak_rel_error), c.tolerance)
      << r.peak_measured << " vs " << r.peak_reference;
  EXPECT_LT(r.circulation_max_rel_error, c.tolerance);
  EXPECT_TRUE(r.passed);
  // The decay really happened (the test could not pass on a frozen column):
  EXPECT_LT(r.peak_measured, 0.55 * c.gamma / (M_PI * c.sigma0 * c.sigma0));
}
