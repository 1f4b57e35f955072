// A rigid wing's run, the driver of the lifting-line validation cases (wing_cases.hpp): a
// planar elliptic wing at a fixed incidence in a uniform stream, with the thin-airfoil polar,
// started impulsively and run until its wake is `spans` spans long, in the prescribed or the
// VPM wake (wing_wake.hpp).
//
// The wing is at rest in the domain frame D, the free stream is (-U, 0, 0); chord along -X
// tilted nose-up by the incidence; Z down, so lift is -F_z and drag -F_x.
// Resolution: h = b / n; sheet spacing h, Biot-Savart core and particle radius
// delta = core_over_h h, U dt = cfl h, cosine-spaced points (n/2 intervals). With `remap` the
// line is re-discretised every step (remapped_stations), the paper's appendix B.
#pragma once

#include <string>
#include <vector>

#include "flapsim/core/air.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/validation/wing_wake.hpp"

namespace flapsim::io {
class Output;
class Progress;
}  // namespace flapsim::io

namespace flapsim::validation {

struct WingSpec {
  std::string name;         ///< label of the run: its time series <name>.csv, its line <name>_line
  double aspect_ratio = 8;  ///< b^2 / S
  double span_m = 1;        ///< b
  double incidence_rad = 5 * kDegToRad;
  double speed_m_s = 10;         ///< U
  double density = kAirDensity;  ///< kg/m^3
  int n_per_span = 48;           ///< h = b / n
  double core_over_h = 2, cfl = 2;
  double spans = 5;  ///< run length: wake length in spans
  WingWakeSpec wake;
  bool remap = false;            ///< re-discretise the line every step (appendix B)
  bool keep_wake_field = false;  ///< keep the final VPM vorticity field (WingOutcome::omega)
};

struct WingOutcome {
  double cl = 0, cdi = 0;  ///< at the last step
  double gamma_err = 0;    ///< max |Gamma - elliptic| / Gamma0 over |2y/b| <= 0.9
  double cl_prandtl = 0, cdi_prandtl = 0, aspect_ratio = 8;
  std::vector<double> t, cl_t;  ///< C_L(t): t (s) at the start of each step
  Vec3 closure = Vec3::Zero();  ///< |bound + free vorticity| at the end, m^3/s
  double closure_scale = 0;     ///< |bound vorticity|, m^3/s
  std::vector<Vec3> probe_u;    ///< wake-induced velocity at the probe rake (free stream removed)
  /// VPM wake only: the lift from the wake's impulse (the vorticity the line handed over),
  ///   C_L,I = rho (dI_z/dt) / (q S)  (force on the body = -rho dI/dt, lift = -F_z),
  /// the slope fitted while the wake grows from 1 span to 0.25 b before the outflow zone.
  double cl_impulse = 0;
  bool has_integrals = false;
  Vec3 impulse = Vec3::Zero();  ///< final linear impulse of the wake, m^4/s
  std::vector<double> omega;    ///< final nodal vorticity of the wake (VPM), 1/s
  int max_iterations = 0;
  bool converged = true;
  long steps = 0, polar_extended = 0;
  std::size_t particles = 0;
  double wall_s = 0;
};

/// Prandtl's lifting-line result for an elliptic wing: C_L = 2 pi alpha / (1 + 2/AR).
double prandtl_cl(double incidence_rad, double aspect_ratio);

/// Runs the wing. Writes the time series out/<name>.csv (one row per step) and the line at the
/// last step (fields/<name>_line); reports progress under the run's name.
WingOutcome run_wing(const WingSpec& spec, io::Output& out, io::Progress& progress);

/// Stations (m) of step i for the re-distributed line: the count varies between n0 - 4 and
/// n0 + 4 and the cosine parameter is jittered by up to +-0.35 of a spacing (deterministic).
std::vector<double> remapped_stations(double b_m, int n0, long i);

}  // namespace flapsim::validation
