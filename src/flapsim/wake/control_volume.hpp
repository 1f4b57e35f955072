// Control-volume force on the bodies (lifting lines) inside a box, from the flow alone:
// Noca's "impulse equation" as the paper writes it in appendix D (eq. 17), N = 3:
//   F / rho = -1/(N-1) d/dt int_V x x omega dV + int_V u x omega dV + oint_S n . gamma_imp dS
//   gamma_imp = -1/(N-1) u (x x omega) + 1/(N-1) omega (x x u)                        [eq. 17]
// (n . (a b) = (n . a) b). For a control surface fixed in the frame of the velocities, the
// du/dt surface terms of Noca's equation cancel: the one from the pressure (eliminated with
// oint n p = -1/(N-1) oint x x (n x grad p)) against the one from d/dt int u dV = 1/(N-1) d/dt
// [int x x omega - oint x x (n x u)]; this is why the paper may drop them (checked by the test
// of a free ring leaving the box, which feels no force). Viscous surface terms are left out, as
// in the paper (negligible at Re ~ 1e5). The surface term of the momentum flux,
// oint n . (u^2/2 I - u u), is written as the volume integral int u x omega (equal when the
// box holds no solid surface: a lifting line has none).
// Everything in the domain frame D, in which the box is fixed; u includes the free stream.
// x is measured from a reference point x_ref (the formula with all terms does not depend on it).
// Quadrature: trapezoidal rule on the grid nodes of the box (volume) and of its six faces.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/grid.hpp"

namespace flapsim::wake {

/// An axis-aligned box (m, frame D); it is snapped outwards to whole grid nodes.
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
};

/// The instantaneous terms of eq. 17 (all per unit density).
struct ImpulseTerms {
  Vec3 impulse = Vec3::Zero();  ///< 1/(N-1) int_V x x omega dV (m^4/s)
  Vec3 lamb = Vec3::Zero();     ///< int_V u x omega dV (m^4/s^2)
  Vec3 surface = Vec3::Zero();  ///< oint_S n . gamma_imp dS (m^4/s^2)
};

/// A quadrature node of the control surface: grid node, outward unit normal, trapezoid weight
/// (m^2) on its face, position relative to x_ref (m).
struct SurfaceNode {
  std::size_t node = 0;
  Vec3 n = Vec3::Zero();
  double w = 0;
  Vec3 x = Vec3::Zero();
};

/// The control-volume force over a run: push the flow after every step; the force at a sample
/// is formed with the central difference of the impulse (second order), so it is available for
/// the previous sample once a sample has a successor.
class ControlVolumeForce {
 public:
  /// grid: the VPM grid; box: the control volume (must lie at least one node inside the grid);
  /// x_ref_D: origin of x (m); rho: fluid density (kg/m^3).
  ControlVolumeForce(const vpm::Grid& grid, const Box& box, const Vec3& x_ref_D, double rho);

  /// Adds the flow at time t_s: omega (1/s) and u (m/s, frame D, free stream included).
  void push(double t_s, const vpm::VectorField& omega, const vpm::VectorField& u_D);

  struct Result {
    double t = 0;                      ///< s: time of the sample the force is for
    Vec3 force = Vec3::Zero();         ///< N, frame D: eq. 17 times rho, on what the box holds
    ImpulseTerms terms;                ///< at t
    Vec3 d_impulse_dt = Vec3::Zero();  ///< m^4/s^2
  };
  /// True once the force of a sample can be formed (three samples pushed).
  bool ready() const { return n_ >= 3; }
  /// The force at the middle of the last three samples.
  Result result() const;

  /// The index box actually used (node indices, inclusive) and its physical corners.
  const std::array<int, 3>& lo_index() const { return lo_; }
  const std::array<int, 3>& hi_index() const { return hi_; }
  Box snapped_box() const;

  /// The ring of the last three samples (sample k in slot k mod 3) and the number pushed:
  /// restore(history()) on a force of the same grid and box continues exactly (checkpoints).
  struct Sample {
    double t;
    ImpulseTerms terms;
  };
  struct History {
    std::array<Sample, 3> s;
    int n = 0;
  };
  History history() const { return {{s_[0], s_[1], s_[2]}, n_}; }
  void restore(const History& h) {
    for (int i = 0; i < 3; ++i) s_[i] = h.s[i];
    n_ = h.n;
  }

 private:
  vpm::Grid grid_;
  std::array<int, 3> lo_{}, hi_{};
  Vec3 x_ref_;
  double rho_;
  std::vector<SurfaceNode> surface_;
  Sample s_[3];
  int n_ = 0;
};

/// The volume and surface terms at one instant (no time derivative), for tests and reports.
ImpulseTerms impulse_terms(const vpm::Grid& grid, const Box& box, const Vec3& x_ref_D,
                           const vpm::VectorField& omega, const vpm::VectorField& u_D);

}  // namespace flapsim::wake
