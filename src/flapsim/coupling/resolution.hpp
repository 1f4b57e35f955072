// The resolution and the domain of a coupled run, and how they set every part of the model.
//
// One grid spacing h is the resolution of the whole coupled model: the VPM grid spacing, the
// lifting line's shedding spacing (panels of about h), its Biot-Savart core and the flow's
// smoothing (core_over_h x h), and the volume of a shed particle (h^3). apply() sets the flow
// grid's h and smoothing; CoupledBird gives the lines the grid's (step.hpp), so they cannot
// disagree.
//
// The flow step dt: the CFL number U0 dt / h = cfl, with dt rounded down to divide the flapping
// period T into a whole number spp of steps (period means then cover whole steps). The multibody
// integrates each flow step in mb_substeps RK4 substeps of at most mb_dt_max.
//
// The domain (frame D, m; the body's origin at 0): `front` ahead of it, |Y| <= half_width,
// |Z| <= half_height, and behind it the bird's own extent (`bird_behind`: the lifting lines of
// the ibis reach X = -0.33 m in the default gait), wake_periods x U0 T of wake, then the outflow
// zone that removes the wake leaving the domain (vpm/options.hpp).
#pragma once

#include <vector>

#include "flapsim/coupling/step.hpp"
#include "flapsim/wake/control_volume.hpp"

namespace flapsim::coupling {

struct Resolution {
  double h = 0.05;             ///< m, grid spacing
  double cfl = 1.0;            ///< U0 dt / h (before rounding dt to divide T)
  double core_over_h = 2.0;    ///< line core and flow smoothing / h
  int line_points = 20;        ///< lifting-line points per wing
  double mb_dt_max = 6.25e-4;  ///< s, largest multibody RK4 substep
};

struct Domain {
  double front = 0.3;           ///< m, grid ahead of the body
  double half_width = 0.9;      ///< m, |Y|
  double half_height = 0.75;    ///< m, |Z|
  double bird_behind = 0.3;     ///< m, the bird's extent behind the body origin
  double wake_periods = 1.0;    ///< periods of wake kept behind the bird
  double outflow_length = 0.5;  ///< m, outflow zone at the back
};

/// Flow steps per flapping period for the CFL of r (T = 1/f s, U0 m/s).
long steps_per_period(double T, double U0, const Resolution& r);

/// d with |Y| and |Z| widened, if needed, so that the grid of spacing h (m) holds each box (m,
/// frame D) with a node to spare beyond its outward-snapped faces (what the control volume
/// needs, control_volume.hpp). At the default h = 5 cm the default boxes fit and nothing
/// changes; on coarse grids the grid grows by whole cells instead of refusing the box.
Domain holding_boxes(const Domain& d, const std::vector<wake::Box>& boxes, double h);

/// model with the grid, dt, substeps, line points and line spacing/core/particle volume of r
/// and d (see above). Throws InputError if r or d is out of range.
CouplingOptions apply(const CouplingOptions& model, const Resolution& r, const Domain& d);

}  // namespace flapsim::coupling
