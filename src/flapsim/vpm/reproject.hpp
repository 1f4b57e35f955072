// Reprojection of the vorticity onto a divergence-free field (paper section 2.2: "a
// reprojection operation is thus performed every few timesteps", 20 in the paper).
//
// omega <- curl_h(A), A a vector potential of omega: A_0 = u[omega] (PoissonSolver::velocity,
// u = curl psi, lap psi = -omega), then `iterations` defect corrections
// A <- A + u[omega - curl_h A]. In the continuum curl u[omega] is the Helmholtz projection of
// omega (curl curl psi = omega - grad phi, lap phi = div omega). Discretely, curl_h is built from
// the D1 differences of stencil.hpp, which commute along different axes, so div_h(curl_h A) = 0
// to round-off for ANY A: after reprojection max|div_h omega| is at round-off relative to
// max|omega|/h (tests/vpm/reproject_test.cpp). What the corrections are for: curl_h u[.] is not
// the identity on solenoidal fields, it damps a mode by s(k) = zeta(k eps) k_D1(k)/k (the
// regularised Green's function's smoothing times the D1 symbol; s = 0.68 at k h = 1 for Hej6,
// eps = 2h). After K corrections a solenoidal mode keeps 1 - (1 - s)^(K+1) of its amplitude
// (0.96 at k h = 1 for K = 2, 1 - 1e-7 at k h = 0.5), while grid-scale modes (s -> 0) are
// removed: a mild filter. Cost: K + 1 vector Poisson solves and curls.
//
// (reproject_gradient: omega - grad_h(phi) with lap phi = div_h omega solved by
// PoissonSolver::scalar touches only the divergent part but reduces it only by the mismatch
// between the spectral Laplacian and div_h grad_h, which is O(1) near the grid scale where the
// remeshing divergence lives: kept for comparison.)
#pragma once

#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/stencil.hpp"

namespace flapsim::vpm {

/// omega (1/s) <- curl_h(A) as above. A (m/s), r, ur are scratch fields (resized); A ends as
/// the vector potential.
void reproject_curl(PoissonSolver& poisson, const Stencils& st, VectorField& omega, int iterations,
                    VectorField& A, VectorField& r, VectorField& ur);

/// omega <- omega - grad_h(phi), lap(phi) = div_h(omega) (PoissonSolver::scalar). phi and
/// div are scratch fields.
void reproject_gradient(PoissonSolver& poisson, const Stencils& st, VectorField& omega,
                        ScalarField& div, ScalarField& phi);

}  // namespace flapsim::vpm
