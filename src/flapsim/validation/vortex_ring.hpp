// Vortex rings of the VPM solver's validation (cases vortex-ring and high-re-ring): the run,
// the measured numbers and the verdict against the tolerances below (the defaults of the
// cases' check.* keys).
#pragma once

#include "flapsim/core/air.hpp"
#include "flapsim/validation/vpm_observer.hpp"
#include "flapsim/vpm/options.hpp"

namespace flapsim::validation {

// ---- vortex ring: translation speed vs Saffman ------------------------------------------
struct RingCase {
  int n = 64;  ///< nodes across the ring's diameter box (2 (R + 3a + 0.15 R))
  double R = 1.0, a = 0.2, gamma = 1.0;  ///< m, m, m^2/s
  double nu = 0.0;                       ///< m^2/s
  double dt = 0.08;                      ///< s
  double travel = 1.1;                   ///< distance travelled through the fluid, in units of R
  /// true: the domain frame moves with the ring (u_inf = -U_Saffman along the axis), so the
  /// box only holds the ring; false: the box is long enough for the travel.
  bool moving_frame = true;
  vpm::VpmOptions base;  ///< kernel, Green's function, regularisation ... (grid, u_inf set here)
  double speed_tolerance = 0.03;         ///< max |U / U_Saffman - 1|
  double conservation_tolerance = 0.01;  ///< max relative change of Gamma and of I
  long steps() const;                    ///< number of time steps of the run
};
struct RingResult {
  double speed_measured = 0, speed_reference = 0, rel_error = 0;  ///< m/s, m/s, -
  double circulation_rel_change = 0;  ///< |Gamma_end / Gamma_0 - 1|, meridional half-planes
  double impulse_rel_change = 0;      ///< |I_end - I_0| / |I_0|
  double energy_rel_change = 0;       ///< E_end / E_0 - 1
  double max_lcfl = 0;
  long steps = 0;
  double a_over_h = 0;
  bool passed = false;  ///< speed within speed_tolerance, Gamma and I within conservation_tolerance
};
RingResult run_vortex_ring(const RingCase& c, const StepObserver& obs = {});

// ---- high Reynolds number ring ----------------------------------------------------------
struct HighReCase {
  int n = 48;
  double R = 0.3, a = 0.06, re = 2e5;  ///< m, m, Gamma/nu
  double nu = kAirViscosity;           ///< m^2/s (air)
  double amp = 0.02;                   ///< relative amplitude of the core perturbation
  double turnovers = 20;               ///< duration in core turnover times 4 pi^2 a^2 / Gamma
  double dt = 0.0;                     ///< s; 0 = from lcfl 0.3 at the initial peak vorticity
  vpm::VpmOptions base;
  double energy_rise_tolerance = 0.005;  ///< max rise of E over its running minimum
};
struct HighReResult {
  double max_energy_rise = 0;      ///< max over t of E(t) / min_{s<=t} E(s) - 1
  double energy_change = 0;        ///< E_end / E_0 - 1
  double enstrophy_ratio = 0;      ///< Z_end / Z_0
  double max_vorticity_ratio = 0;  ///< max over t of max|omega| / initial
  double h = 0, gamma = 0, dt = 0;
  long steps = 0;
  bool finite = true;
  bool passed = false;  ///< finite, energy rise below the tolerance, E_end <= E_0
};
HighReResult run_high_re_ring(const HighReCase& c, const StepObserver& obs = {});

}  // namespace flapsim::validation
