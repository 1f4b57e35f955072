// Case diffusion (VPM solver, viscous diffusion): a Lamb-Oseen column, periodic along its axis,
// decays as omega_max = Gamma / (pi (sigma0^2 + 4 nu t)); its peak vorticity and its
// circulation inside 0.5, 1 and 2 core radii are compared with the closed form.
#pragma once

#include <cmath>
#include <vector>

#include "flapsim/validation/vpm_observer.hpp"
#include "flapsim/vpm/options.hpp"

namespace flapsim::validation {

struct DiffusionCase {
  int n = 48, nz = 8;  ///< nodes across x, y (unbounded) and along the periodic z
  double L = 2.0;      ///< m, box side in x and y
  double gamma = 1.0, sigma0 = 0.2, nu = 0.01;  ///< m^2/s, m, m^2/s
  double t_end = 1.0, dt = 0.02;                ///< s
  vpm::VpmOptions base;
  double tolerance = 0.01;  ///< max relative error of the peak and of the circulations
  long steps() const { return std::lround(t_end / dt); }
};
struct DiffusionResult {
  double peak_measured = 0, peak_reference = 0, peak_rel_error = 0;  ///< 1/s, 1/s, -
  std::vector<double> radii;  ///< m, where the circulation is compared
  std::vector<double> circulation_measured, circulation_reference;  ///< m^2/s
  double circulation_max_rel_error = 0;  ///< max over radii of |Gm/Gr - 1|
  long steps = 0;
  bool passed = false;  ///< peak and circulations within the tolerance
};
DiffusionResult run_diffusion(const DiffusionCase& c, const StepObserver& obs = {});

}  // namespace flapsim::validation
