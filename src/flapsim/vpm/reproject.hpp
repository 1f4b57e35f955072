// Reprojection of the vorticity onto a divergence-free field (paper section 2.2: "a
// reprojection operation is thus performed every few timesteps", 20 in the paper).
//
// omega <- curl_h(u), u = curl(psi), lap psi = -omega (PoissonSolver::velocity, unbounded /
// periodic as the grid). In the continuum this is the Helmholtz projection: curl curl psi =
// grad(div psi) - lap psi = omega - grad(phi) with lap phi = div omega. Discretely, curl_h is
// built from the D1 differences of stencil.hpp, which commute along different axes, so
// div_h(curl_h u) = 0 to round-off for any u: after reprojection max|div_h omega| is at
// round-off relative to max|omega|/h (tests/vpm/reproject_test.cpp). The price: the new omega
// also carries the O(h^4) error of curl_h and the O((eps)^m) smoothing of the regularised
// Green's function (both tiny for resolved vorticity, see docs/validation/vpm.md).
//
// (The alternative omega - grad_h(phi) with lap phi = div_h omega solved by
// PoissonSolver::scalar only reduces the divergence to the mismatch between the spectral
// Laplacian and div_h grad_h, O(1) near the grid scale: it is offered for comparison.)
#pragma once

#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/stencil.hpp"

namespace flapsim::vpm {

/// omega (1/s) <- curl_h(velocity(omega)). u_scratch is overwritten with the velocity of the
/// input omega (m/s, no free stream).
void reproject_curl(PoissonSolver& poisson, const Stencils& st, VectorField& omega,
                    VectorField& u_scratch);

/// omega <- omega - grad_h(phi), lap(phi) = div_h(omega) (PoissonSolver::scalar). phi and
/// div are scratch fields.
void reproject_gradient(PoissonSolver& poisson, const Stencils& st, VectorField& omega,
                        ScalarField& div, ScalarField& phi);

}  // namespace flapsim::vpm
