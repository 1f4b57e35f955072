// Validation experiments of the vortex particle-mesh solver (issue 4), shared by the
// GoogleTests (tests/vpm) and the `flapsim validate` cases (src/flapsim/cases/vpm_cases.cpp).
// Each runs the solver on a flow with a closed-form or published reference and returns the
// measured numbers; the callers compare them with the tolerances. An optional observer sees
// the solver after every step (field output, time series).
#pragma once

#include <functional>
#include <vector>

#include "flapsim/vpm/options.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::vpm {

using StepObserver = std::function<void(VpmSolver&, const Diagnostics&)>;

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
  VpmOptions base;  ///< kernel, Green's function, regularisation ... (grid, u_inf set here)
};
struct RingResult {
  double speed_measured = 0, speed_reference = 0, rel_error = 0;  ///< m/s, m/s, -
  double circulation_rel_change = 0;  ///< |Gamma_end / Gamma_0 - 1|, meridional half-planes
  double impulse_rel_change = 0;      ///< |I_end - I_0| / |I_0|
  double energy_rel_change = 0;       ///< E_end / E_0 - 1
  double max_lcfl = 0;
  long steps = 0;
  double a_over_h = 0;
};
RingResult run_vortex_ring(const RingCase& c, const StepObserver& obs = {});

// ---- Lamb-Oseen column: viscous decay ---------------------------------------------------
struct DiffusionCase {
  int n = 48, nz = 8;  ///< nodes across x, y (unbounded) and along the periodic z
  double L = 2.0;      ///< m, box side in x and y
  double gamma = 1.0, sigma0 = 0.2, nu = 0.01;  ///< m^2/s, m, m^2/s
  double t_end = 1.0, dt = 0.02;                ///< s
  VpmOptions base;
};
struct DiffusionResult {
  double peak_measured = 0, peak_reference = 0, peak_rel_error = 0;  ///< 1/s, 1/s, -
  std::vector<double> radii;  ///< m, where the circulation is compared
  std::vector<double> circulation_measured, circulation_reference;  ///< m^2/s
  double circulation_max_rel_error = 0;  ///< max over radii of |Gm/Gr - 1|
  long steps = 0;
};
DiffusionResult run_diffusion(const DiffusionCase& c, const StepObserver& obs = {});

// ---- outflow: a ring blown out through the downstream end -------------------------------
struct OutflowCase {
  int n = 32;  ///< nodes across y and z (box 2 m); x is longer (see .cpp)
  double R = 0.5, a = 0.15, gamma = 1.0, U = 1.0;  ///< ring, free stream speed (-X)
  double zone = 1.0, rate = 20.0;                  ///< outflow zone length (m) and rate (1/s)
  double t_end = 4.0, dt = 0.05;
  VpmOptions base;
};
struct OutflowResult {
  double impulse_remaining = 0;  ///< |I_end| / |I_0|
  double energy_remaining = 0;   ///< E_end / E_0
  /// After the exit (|I| < 1% of I_0): the largest rise of |I| above its running minimum, and
  /// of E above its running minimum, relative to I_0 and E_0.
  double impulse_rise_after_exit = 0, energy_rise_after_exit = 0;
  double upstream_max_vorticity = 0;  ///< max|omega| outside the zone at the end / initial max
  long steps = 0;
};
OutflowResult run_outflow(const OutflowCase& c, const StepObserver& obs = {});

// ---- reprojection -------------------------------------------------------------------
struct ReprojectionResult {
  double div_before = 0, div_after = 0;  ///< max|div omega| / (max|omega| / h)
  double pollution = 0, residual = 0;  ///< max|omega - omega_ring| / max|omega_ring|, before/after
};
ReprojectionResult run_reprojection(int n, ReprojectionMethod method);

// ---- high Reynolds number ring ----------------------------------------------------------
struct HighReCase {
  int n = 48;
  double R = 0.3, a = 0.06, re = 2e5;  ///< m, m, Gamma/nu
  double nu = 1.48e-5;                 ///< m^2/s (air)
  double amp = 0.02;                   ///< relative amplitude of the core perturbation
  double turnovers = 20;               ///< duration in core turnover times 4 pi^2 a^2 / Gamma
  double dt = 0.0;                     ///< s; 0 = from lcfl 0.3 at the initial peak vorticity
  VpmOptions base;
};
struct HighReResult {
  double max_energy_rise = 0;      ///< max over t of E(t) / min_{s<=t} E(s) - 1
  double energy_change = 0;        ///< E_end / E_0 - 1
  double enstrophy_ratio = 0;      ///< Z_end / Z_0
  double max_vorticity_ratio = 0;  ///< max over t of max|omega| / initial
  double h = 0, gamma = 0, dt = 0;
  long steps = 0;
  bool finite = true;
};
HighReResult run_high_re_ring(const HighReCase& c, const StepObserver& obs = {});

}  // namespace flapsim::vpm
