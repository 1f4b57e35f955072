// Options of the vortex particle-mesh solver (solver.hpp). SI units, frame D.
#pragma once

#include <array>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/kernels.hpp"
#include "flapsim/vpm/poisson.hpp"

namespace flapsim::vpm {

/// Regularisation of the under-resolved (high Reynolds number) flow; see
/// docs/vpm.md and the `high-re-ring` case (docs/VALIDATION.md) for what it costs.
enum class Regularisation {
  None,    ///< plain remeshed particle-mesh method (M4' remeshing is its only dissipation)
  Filter,  ///< every filter_interval steps, omega <- F omega on the grid, F the tensor product
           ///< of (1 - sigma/16 delta^4) per axis: transfer 1 - sigma sin^4(kh/2) per axis,
           ///< conserves int omega, leaves well-resolved scales (kh << 1) untouched to O((kh)^4)
};

/// Damping zone at the lower-X (downstream) end of the grid: each step the velocity there is
/// damped by f = exp(-dt rate r(d)), d = depth into the zone in [0, 1] (1 at the grid's first
/// node), r(d) = sin^2(pi d / 2) (smooth onset, full rate at the end), in vorticity form
/// omega <- curl(f u) = f omega + grad f x u: particle strengths are multiplied by f and the
/// closure grad f x u is added on the zone's nodes, so omega stays solenoidal.
struct OutflowOptions {
  bool enabled = false;
  double length = 0.0;  ///< m, zone length from the grid's lower X end
  double rate = 0.0;    ///< 1/s, damping rate at the end of the zone
};

/// How the vorticity is made solenoidal (reproject.hpp).
enum class ReprojectionMethod {
  Curl,      ///< omega <- curl_h(u[omega]): div_h omega = 0 to round-off
  Gradient,  ///< omega <- omega - grad_h phi, lap phi = div_h omega: gentler, not round-off
};

struct VpmOptions {
  Grid grid;  ///< nodes, spacing h (m) and origin (m, frame D)
  std::array<Boundary, 3> bc{Boundary::Unbounded, Boundary::Unbounded, Boundary::Unbounded};
  Vec3 u_inf = Vec3::Zero();    ///< m/s, free stream in D, e.g. (-U0, 0, 0)
  double nu = 0.0;              ///< m^2/s, kinematic viscosity (0: inviscid)
  Kernel kernel = Kernel::M4p;  ///< P2M / M2P / remeshing kernel
  // Poisson solver (poisson.hpp)
  GreenKernel green = GreenKernel::Hej6;
  double eps_over_h = 2.0;
  FftPlanner planner = FftPlanner::Estimate;  ///< Estimate: bit-identical across runs
  // Remeshing, reprojection
  int remesh_interval = 1;       ///< remesh every k steps (k >= 1)
  double drop_threshold = 1e-8;  ///< drop remeshed particles with |alpha| below this * max|alpha|
  bool reproject = true;
  ReprojectionMethod reprojection = ReprojectionMethod::Curl;
  int reproject_iterations = 2;  ///< defect corrections of the Curl method (reproject.hpp)
  int reproject_interval = 20;   ///< steps between reprojections (paper: 20)
  // Regularisation / subgrid model
  Regularisation regularisation = Regularisation::None;
  int filter_interval = 1;    ///< steps between filter applications
  double filter_sigma = 0.5;  ///< filter strength in [0, 1] (1 removes the grid-scale mode)
  OutflowOptions outflow;
  // Time step checks
  double lcfl_limit = 0.5;   ///< dt max|grad u| above this is reported (counted)
  double lcfl_blowup = 5.0;  ///< dt max|grad u| above this stops the run (RunError)
};

}  // namespace flapsim::vpm
