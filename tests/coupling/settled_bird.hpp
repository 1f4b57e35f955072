// Common set-up of the coupling tests: the real ibis flapping figure 6's gait with its feathers
// settled at t = 0 and then held rigid (as CoupledBird starts; no flow), and its kinematics at
// any time.
#pragma once

#include "flapsim/bird/bird.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::coupling::test {

/// Figure 6's independent gait parameters (rad, Hz).
inline bird::GaitParams figure6() {
  return {5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0};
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
