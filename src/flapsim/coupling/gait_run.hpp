// The bird's gait without air (scenario kind ibis-gait, paper section 4.1, figure 6): the wings
// follow the gait of table 1 with the body held (or partly freed), the feathers settle on their
// springs and dampers, and the run reports the joint torques, the mechanical power and the power
// the feathers dissipate. Gravity is optional; no aerodynamic load acts.
//
// Integration: RK4 with steps_per_period steps per period; the torques and rates are evaluated
// exactly at each new state (multibody::Integrator::evaluate). The period mean is eq. 7 of the
// point samples (control::PeriodAverage). Outputs: timeseries.csv (joint angles, torques and
// power of the right wing, wingtip and wrist relative to the shoulder, body position), VTK of the
// skeleton and feathers, wing_snapshots.json (last period).
#pragma once

#include <array>

#include "flapsim/bird/bird.hpp"
#include "flapsim/bird/gait.hpp"

namespace flapsim::io {
class Output;
class Progress;
}  // namespace flapsim::io

namespace flapsim::coupling {

struct GaitRunSpec {
  bird::BirdSpec bird;
  bird::GaitParams gait;
  bird::GaitRelations relations;
  double blend_time = bird::kGaitBlendTime;  ///< s
  int periods = 2;
  int steps_per_period = 400;
  int vtk_every = 10;  ///< steps between VTK frames (0: none)
  int snapshots = 8;   ///< wing snapshots over the last period
};

struct GaitRunResult {
  int coordinates = 0;             ///< multibody coordinates nq
  double P_mean_W = 0;             ///< joint power, mean over the last period (eq. 7)
  double P_dissipated_W = 0;       ///< by the feather dampers, same mean
  double feather_settle_rate = 0;  ///< rad/s, the feathers' rate left after settling
  std::array<double, bird::kWingJoints> tau_max_Nm{};  ///< right wing, last period
};

/// Throws RunError on a non-finite torque.
GaitRunResult run_gait(const GaitRunSpec& spec, io::Output& out, io::Progress& progress);

}  // namespace flapsim::coupling
