// The wake seen by a lone lifting line in the validation cases of the immersed lifting line
// (elliptic-wing, ll-remap, impulsive-start and their -vpm variants; wing_run.hpp). The same
// rigid wing runs in either wake, so that the line can be checked against Prandtl's theory
// first and then in the full flow:
//   prescribed: the shed particles carried by the free stream only (the flat wake Prandtl's
//               theory assumes; liftingline/prescribed_wake.hpp);
//   vpm:        the VPM flow solver (vpm/solver.hpp): shed particles added to the flow, the
//               bound vorticity set every step, the line sampling the wake-only velocity.
//
// Why the interface lives here: the liftingline module may not include vpm (DESIGN.md module
// graph: the line hands particles to any flow solver and knows none), and the coupled bird
// (coupling/) drives its lines against the VPM solver directly, without a choice of wake. Only
// these validation cases switch wakes, so the switch sits above both modules, in validation/.
#pragma once

#include <memory>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/liftingline/sheet.hpp"

namespace flapsim::validation {

enum class WakeModel { Prescribed, Vpm };

/// VPM reprojection of the wake every `reproject_interval` steps:
///   Closed:    wake + the bound line that closes it (gradient method; VpmWingWake::step);
///   Particles: the solver's own, of the particle field although it is open (the trailing
///              vortices end where the bound line closes them);
///   Off:       none (div omega grows, int omega drifts).
enum class VpmReprojection { Closed, Particles, Off };

/// How the shed particles enter the VPM flow: as they are (each given volume h^3 by the
/// solver), or spread onto the nodes (one particle of volume h^3 per node).
enum class VpmShed { Particles, Nodes };

struct WingWakeSpec {
  WakeModel model = WakeModel::Prescribed;
  double vpm_length_spans = 3;  ///< VPM domain length behind the wing, spans (last 0.5 b: outflow)
  VpmReprojection vpm_reprojection = VpmReprojection::Closed;
  int vpm_reproject_interval = 20;  ///< steps (paper: 20)
  VpmShed vpm_shed = VpmShed::Particles;
};

/// The flow a lone line is immersed in: free stream + its free (shed) vorticity, frame D.
class WingWake {
 public:
  virtual ~WingWake() = default;
  /// Free stream + wake (not the bound vorticity) at the points, m/s.
  virtual std::vector<Vec3> sample(const std::vector<Vec3>& x) = 0;
  /// This step's shed particles and the line's bound vorticity (as particles).
  virtual void add(const std::vector<liftingline::VortexParticle>& shed,
                   const std::vector<liftingline::VortexParticle>& bound) = 0;
  virtual void step(double dt_s) = 0;
  virtual Vec3 total_vorticity() = 0;  ///< integral of the free vorticity, m^3/s
  virtual std::size_t particles() = 0;
  /// Linear impulse 1/2 int x cross omega dV (m^4/s) of the free vorticity, if the wake
  /// computes it (the VPM: vpm/diagnostics.hpp).
  virtual bool has_integrals() const { return false; }
  virtual Vec3 impulse() { return Vec3::Zero(); }
  /// Nodal vorticity (1/s) of the wake, flattened (VPM only; empty otherwise).
  virtual std::vector<double> vorticity_field() { return {}; }
};

/// The wake of a wing of span b_m at rest in a stream (-U, 0, 0), resolution h_m, particle
/// radius core_over_h h. The VPM domain spans x in [-vpm_length b, b/2], y in [-0.75 b, 0.75 b],
/// z in [-b/2, b/2] at spacing h, the last b/2 downstream an outflow zone.
std::unique_ptr<WingWake> make_wing_wake(const WingWakeSpec& spec, double b_m, double U_m_s,
                                         double h_m, double core_over_h);

}  // namespace flapsim::validation
