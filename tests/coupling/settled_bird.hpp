// Common set-up of the coupling tests: the real ibis flapping figure 6's gait with its feathers
// settled at t = 0 and then held rigid (as CoupledBird starts; no flow), and its kinematics at
// any time.
#pragma once

#include <memory>
#include <string>

#include "flapsim/bird/bird.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "flapsim/polar/tabulated.hpp"

namespace flapsim::coupling::test {

/// Figure 6's independent gait parameters (rad, Hz).
inline bird::GaitParams figure6() {
  return {5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0};
}

/// The real ibis with feathers, figure 6's gait and the AS6092 polars on a tiny VPM grid of
/// h = 10 cm (speed, not accuracy): n0 nodes along X from X = -1.5 m, 21 x 19 across.
inline CouplingOptions tiny_options(int n0 = 21) {
  CouplingOptions o;
  o.bird.feathers = true;
  o.gait = figure6();
  o.dt = 0.25 / 40;  // U0 dt = 0.94 h
  o.mb_substeps = 10;
  o.line_points = 9;
  const std::string d = std::string(FLAPSIM_SOURCE_DIR) + "/data/airfoils/";
  o.polar = std::make_shared<polar::TabulatedPolar>(
      polar::load_tabulated_polar({d + "as6092_Re100k_N9.pol", d + "as6092_Re140k_N9.pol",
                                   d + "as6092_Re180k_N9.pol", d + "as6092_Re250k_N9.pol"}));
  o.vpm.grid.h = 0.1;  // also the lines' shedding spacing, core (eps_over_h h) and particle volume
  o.vpm.grid.origin = Vec3(-1.5, -1.0, -0.9);
  o.vpm.grid.n = {n0, 21, 19};
  o.vpm.outflow.enabled = true;
  o.vpm.outflow.length = 0.4;
  o.vpm.outflow.rate = 100;
  return o;
}

struct SettledBird {
  bird::Bird b;
  bird::Gait gait;
  multibody::PrescribedMotion motion;
  multibody::State s;
  multibody::Data d;
  VecX qdd;

  /// gait_t0 (s): the time from which the gait is valid (-1 s in CoupledBird).
  explicit SettledBird(const bird::GaitParams& p = figure6(), const bird::GaitRelations& rel = {},
                       double gait_t0 = 0.0)
      : b(bird::build_bird(bird::BirdSpec{})),
        gait(p, rel, bird::kGaitBlendTime, gait_t0),
        motion(bird::gait_motion(b, gait, gait)),
        s(b.model),
        d(b.model),
        qdd(VecX::Zero(b.model.nq)) {
    motion(0.0, s.q, s.qd, qdd);
    bird::settle_feathers(b, s);
  }
  SettledBird(const SettledBird&) = delete;  // motion refers to b and gait
  SettledBird& operator=(const SettledBird&) = delete;
  /// Wings to the gait at t (s), feathers kept; updates the kinematics d.
  void at(double t) {
    motion(t, s.q, s.qd, qdd);
    multibody::forward_kinematics(b.model, s.q, d);
  }
};

}  // namespace flapsim::coupling::test
