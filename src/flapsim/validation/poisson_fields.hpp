// Closed-form fields for validating the Poisson solver (vpm/poisson.hpp): the references of the
// convergence study (poisson_convergence.hpp) behind the poisson-blob / poisson-column cases,
// of the solver's tests and of its benchmark.
//
// Both are built from C-infinity, compactly supported sources around the smooth step
//   S(x) = 0 (x <= 0), 1 (x >= 1), 1 / (1 + exp(c (1/x - 1/(1-x)))) in between (c = sharpness),
// with potentials that are exactly harmonic outside the support, so the unbounded solution is
// known in closed form everywhere (derivatives of S by Taylor arithmetic, exact to round-off).
//
// SphereVortex ("poisson-blob"): Phi(r) = A(r)/r with A(r) = 2 S((r + R)/(2R)) - 1, odd in r
// and equal to 1 for r >= R, so Phi is C-infinity, Phi = 1/r for r >= R, and f = lap Phi = A''/r
// is C-infinity with support r < R (a smooth bump filling the ball). With a unit axis a and
// amplitude W [m^3/s]:
//   omega = W grad f x a,  psi = -W grad Phi x a,  u = curl psi = W (a f - (a.grad) grad Phi),
// a divergence-free ring-like vorticity around a (lap psi = -omega), supported in
// |x - centre| < R, whose far field is the dipole -W (a.grad) grad(1/r).
//
// BumpBlob: the same potential used componentwise, psi = -Phi W for a constant vector W
// [m^3/s]: omega = f W (compact, not solenoidal), u = curl psi = W x grad Phi. The solver does
// not assume div(omega) = 0, so this is the vector form of the scalar bump test (as FLUPS's).
//
// PerturbedColumn ("poisson-column", periodic along z with period Lz): a straight column with
// circulation Gamma = gamma (2 S((1 + rho^2/Rc^2)/2) - 1), plus an azimuthal-vorticity perturbation
// built from Phi1 = P(rho) cos(k z), P = S((rho - R0)/(Rc - R0)) K0(k rho), k = 2 pi mode / Lz
// (harmonic outside Rc):
//   omega = omega_z(rho) e_z + amp grad(lap Phi1) x e_z,  u = u_theta e_theta + amp (-(d/dz) grad
//   Phi1 + e_z lap Phi1).
// Its solution exercises both the zero mode (2-D log kernel) and a K0 mode of the solver.
#pragma once

#include <functional>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/grid.hpp"

namespace flapsim::validation {

/// The smooth step S and its first three derivatives at x: {S, S', S'', S'''}.
std::array<double, 4> smooth_step(double x, double sharp = 1.0);

struct SphereVortex {
  Vec3 centre = Vec3::Zero();  // m, frame D
  double R = 0.98;             // m, support radius
  Vec3 axis = Vec3::UnitZ();   // unit vector a
  double W = 1.0;              // m^3/s amplitude
  double sharpness = 2.0;      // c of the smooth step

  Vec3 omega(const Vec3& x) const;     // 1/s
  Vec3 psi(const Vec3& x) const;       // m^2/s, lap psi = -omega
  Vec3 velocity(const Vec3& x) const;  // m/s, curl psi
  double f(const Vec3& x) const;       // scalar source lap Phi [1/m^3] (W not applied)
  double phi(const Vec3& x) const;     // scalar potential Phi [1/m] (W not applied)
};

struct BumpBlob {
  Vec3 centre = Vec3::Zero();  // m, frame D
  double R = 0.98;             // m, support radius
  Vec3 W{1.0, -0.5, 0.25};     // m^3/s amplitude vector
  double sharpness = 2.0;      // c of the smooth step

  Vec3 omega(const Vec3& x) const;     // 1/s
  Vec3 psi(const Vec3& x) const;       // m^2/s
  Vec3 velocity(const Vec3& x) const;  // m/s
};

struct PerturbedColumn {
  double x0 = 0.0, y0 = 0.0;  // m, axis position (frame D), parallel to z
  double Rc = 0.95;           // m, core (support) radius
  double R0 = 0.2;            // m, inner radius of the perturbation (P = 0 inside)
  double gamma = 1.0;         // m^2/s, circulation
  double amp = 0.05;          // m^3/s, amplitude of the perturbation potential
  int mode = 1;               // number of perturbation wavelengths per period
  double Lz = 2.0;            // m, period along z
  double sharpness = 1.0;     // c of the smooth step

  Vec3 omega(const Vec3& x) const;
  Vec3 velocity(const Vec3& x) const;
};

/// Sample a vector function of position [frame D] at every node of the grid.
void sample(const vpm::Grid& grid, const std::function<Vec3(const Vec3&)>& fn,
            vpm::VectorField& out);
void sample(const vpm::Grid& grid, const std::function<double(const Vec3&)>& fn,
            vpm::ScalarField& out);

/// Errors of a computed field against a reference on the same grid, relative to the reference:
/// max_rel = max|a - b| / max|b| (|.| the vector norm), l2_rel = ||a - b||_2 / ||b||_2.
struct FieldError {
  double max_rel = 0.0;
  double l2_rel = 0.0;
};
FieldError field_error(const vpm::VectorField& computed, const vpm::VectorField& reference);
FieldError field_error(const vpm::ScalarField& computed, const vpm::ScalarField& reference);

}  // namespace flapsim::validation
