// The validation cases of the immersed lifting line, each a few rigid-wing runs (wing_run.hpp)
// and the verdict on them:
//   elliptic wing    C_L, C_Di and Gamma(y) against Prandtl's lifting-line theory at two
//                    resolutions (errors within tolerance at the finer one, and decreasing);
//   line remap       the line re-discretised every step gives the forces and the wake of the
//                    fixed line (paper, appendix B);
//   impulsive start  the lift build-up is monotonic and above the 2-D Wagner function, the
//                    steady lift Prandtl's.
// The tolerances come from the case's scenario keys (tolerance.*); the one fixed criterion is
// the closure of the prescribed wake's vorticity, exact up to rounding (kClosureTolerance).
#pragma once

#include <string>
#include <vector>

#include "flapsim/validation/wing_run.hpp"

namespace flapsim::validation {

/// Prescribed wake: |bound + shed vorticity| <= kClosureTolerance |bound vorticity| (+1e-14).
inline constexpr double kClosureTolerance = 1e-10;

/// Whether the run's vorticity integrates to zero within kClosureTolerance.
bool vorticity_closes(const WingOutcome& o);

// ---- elliptic wing ------------------------------------------------------------------------------
struct EllipticWingCase {
  WingSpec wing;                      ///< all but name, aspect ratio and n_per_span
  std::vector<double> aspect_ratios;  ///< each wing runs at every resolution
  std::vector<int> n_per_span;        ///< increasing; the tolerances apply to the last
  double tol_cl = 0, tol_cdi = 0;     ///< relative, vs Prandtl
  double tol_gamma = 0;               ///< max |Gamma - elliptic| / Gamma0 for |2y/b| <= 0.9
};

struct EllipticWingRun {
  std::string label;  ///< elliptic_wing_label(aspect ratio, n)
  bool finest = false;
  bool refined = false;    ///< a coarser run of the same wing precedes it
  bool converging = true;  ///< refined: both errors below the coarser run's
  WingOutcome outcome;
};

struct EllipticWingResult {
  std::vector<EllipticWingRun> runs;  ///< wing by wing, coarse to fine
  bool passed = false;
};

/// "AR<aspect ratio>_n<n>", the aspect ratio in its shortest exact decimal form ("AR6.5_n48").
std::string elliptic_wing_label(double aspect_ratio, int n_per_span);

/// Every wing at every resolution. The labels must differ (the caller rejects equal aspect
/// ratios or resolutions as bad input).
EllipticWingResult run_elliptic_wing(const EllipticWingCase& c, io::Output& out,
                                     io::Progress& progress);

// ---- line remap (appendix B) ----------------------------------------------------------------
struct LineRemapCase {
  WingSpec wing;              ///< the fixed line; the remapped one differs only by `remap`
  double tol_force = 0;       ///< relative C_L and C_Di difference
  double tol_wake = 0;        ///< wake-probe velocity difference / its maximum; VPM: impulse too
  double tol_wake_field = 0;  ///< VPM: L2 nodal vorticity difference / the fixed wake's
};

struct LineRemapResult {
  WingOutcome fixed, remapped;  ///< runs "fixed" and "remapped"
  double cl_rel_diff = 0, cdi_rel_diff = 0;
  double cl_history_max_rel_diff = 0;  ///< max over the run after the first 5 steps, / |C_L|
  double wake_probe_max_rel_diff = 0;  ///< probe rake b/2 behind the wing
  bool has_wake_field = false;         ///< VPM: the two following are set
  double wake_impulse_rel_diff = 0, wake_vorticity_l2_rel_diff = 0;
  bool passed = false;
};

LineRemapResult run_line_remap(const LineRemapCase& c, io::Output& out, io::Progress& progress);

// ---- impulsive start ----------------------------------------------------------------------------
/// 2-D Wagner function, R.T. Jones's approximation; s = 2 U t / c (semi-chords travelled).
double wagner(double s);

struct ImpulsiveStartCase {
  WingSpec wing;
  double s_min = 4;   ///< from this s = 2Ut/c the lift must be at or above Wagner's
  double tol_cl = 0;  ///< steady C_L vs Prandtl, relative
};

struct LiftBuildUp {
  double s = 0, phi = 0, wagner = 0;  ///< s = 2Ut/c, C_L(t)/C_L(end), the 2-D Wagner function
};

struct ImpulsiveStartResult {
  WingOutcome run;                   ///< run "impulsive"
  std::vector<LiftBuildUp> curve;    ///< every 4th step
  std::vector<LiftBuildUp> samples;  ///< at s = 1, 2, 5, 10, 20, 40 (interpolated)
  bool monotonic = true, above_wagner = true;
  double max_below_wagner = 0;  ///< for s >= s_min
  bool passed = false;
};

ImpulsiveStartResult run_impulsive_start(const ImpulsiveStartCase& c, io::Output& out,
                                         io::Progress& progress);

}  // namespace flapsim::validation
