// Case outflow (VPM solver, outflow zone): a vortex ring carried by the free stream through
// the downstream end of the box. It must leave (less than 1% of its impulse remains), nothing
// may grow after it left, and nothing may be reflected upstream.
#pragma once

#include <cmath>

#include "flapsim/validation/vpm_observer.hpp"
#include "flapsim/vpm/options.hpp"

namespace flapsim::validation {

struct OutflowCase {
  int n = 32;  ///< nodes across y and z (box 2 m); x is longer (see .cpp)
  double R = 0.5, a = 0.15, gamma = 1.0, U = 1.0;  ///< ring, free stream speed (-X)
  double zone = 1.0, rate = 20.0;                  ///< outflow zone length (m) and rate (1/s)
  double t_end = 4.0, dt = 0.05;
  vpm::VpmOptions base;
  // Acceptance: at most 1% of the impulse left; after the exit (|I| < 1% I_0) |I| rises above
  // its running minimum by less than half the exit threshold and E by less than 1e-4 E_0; what
  // is left upstream of the zone is below 1% of the initial peak vorticity.
  double impulse_remaining_max = 0.01, impulse_rise_max = 0.005, energy_rise_max = 1e-4,
         upstream_vorticity_max = 0.01;
  long steps() const { return std::lround(t_end / dt); }
};
struct OutflowResult {
  double impulse_remaining = 0;  ///< |I_end| / |I_0|
  double energy_remaining = 0;   ///< E_end / E_0
  /// After the exit (|I| < 1% of I_0): the largest rise of |I| above its running minimum, and
  /// of E above its running minimum, relative to I_0 and E_0.
  double impulse_rise_after_exit = 0, energy_rise_after_exit = 0;
  double upstream_max_vorticity = 0;  ///< max|omega| outside the zone at the end / initial max
  long steps = 0;
  bool passed = false;  ///< every number within its bound above
};
OutflowResult run_outflow(const OutflowCase& c, const StepObserver& obs = {});

}  // namespace flapsim::validation
