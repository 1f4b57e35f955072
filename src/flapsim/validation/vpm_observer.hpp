// What the VPM validation drivers report after every step, and the observer that records it
// into a run's output folder.
#pragma once

#include <functional>

#include "flapsim/vpm/solver.hpp"

namespace flapsim::io {
class Output;
class Progress;
}  // namespace flapsim::io

namespace flapsim::validation {

/// Called by a driver with the solver after the initial condition and after every step.
using StepObserver = std::function<void(vpm::VpmSolver&, const vpm::Diagnostics&)>;

/// Records a run: one row of timeseries.csv per call (step, t, kinetic energy, enstrophy,
/// linear impulse, total and peak vorticity, peak divergence of the vorticity, particles,
/// LCFL, dropped strength, CFL violations; units in the column names), the progress line
/// (total_steps 0: unknown), and every field_interval steps (0: never) a VTK image
/// fields/flow_<step>.vti on the grid nodes with the point data
///   vorticity            (3 components, 1/s, frame D)
///   vorticity_magnitude  (1/s)
///   velocity             (3 components, m/s, frame D): the wake's velocity plus the free stream
///   q_criterion          (1/s^2, Q = (|Omega|^2 - |S|^2)/2 of the velocity gradient).
StepObserver vpm_recorder(io::Output& out, io::Progress& progress, long field_interval,
                          long total_steps);

}  // namespace flapsim::validation
