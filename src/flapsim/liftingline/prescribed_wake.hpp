// A prescribed wake for validating the lifting line without the VPM: the shed particles are
// carried by the uniform free stream only (no roll-up, stretching or diffusion), which is the
// wake Prandtl's lifting-line theory assumes. Velocity by the regularised particle Biot-Savart
// sum of biot_savart.hpp (radius sigma), O(points x particles) per evaluation, parallel over
// points (deterministic: each point's sum runs in particle order).
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/liftingline/line.hpp"
#include "flapsim/liftingline/sheet.hpp"
#include "flapsim/liftingline/solve.hpp"

namespace flapsim::liftingline {

class PrescribedWake {
 public:
  /// u_inf: free stream, m/s, frame D; sigma: particle radius, m (> 0).
  PrescribedWake(const Vec3& u_inf, double sigma);

  void add(const std::vector<VortexParticle>& particles);
  /// Moves every particle by u_inf dt (s).
  void advance(double dt);
  /// u_inf + the particles' velocity at x (m/s).
  Vec3 velocity(const Vec3& x) const;
  /// velocity() at every point of a line.
  std::vector<Vec3> velocities(const LineGeometry& g) const;
  /// Sum of the particle strengths, m^3/s.
  Vec3 total_vorticity() const;
  const std::vector<VortexParticle>& particles() const { return p_; }

 private:
  Vec3 u_inf_;
  double sigma_;
  std::vector<VortexParticle> p_;
};

/// One step of the lines in a prescribed wake: samples the wake at the current points,
/// solve_step, adds the shed particles to the wake, end_step, then moves the wake by dt.
/// The caller sets every line's geometry for the step before calling.
StepReport prescribed_wake_step(std::vector<Line>& lines, PrescribedWake& wake, const LineParams& p,
                                double dt);

}  // namespace flapsim::liftingline
