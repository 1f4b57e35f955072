// A made-up but plausible open-loop model shared by the control tests: S (3 x 4, rows F_Z, F_X,
// M_Y in N, N, N m per rad; columns q0_sY, A_sY, A_sX, q0_sZ) of full rank with pitch coupling,
// magnitudes like figure 9's, and an equilibrium gait (rad).
#pragma once

#include "flapsim/core/types.hpp"

namespace control_test {

inline flapsim::MatX example_S() {
  flapsim::MatX S(3, 4);
  S << -20, -3, -15, 4,  //
      1.5, 2, 6, -1,     //
      -2, 0.5, -1, 3;
  return S;
}

inline flapsim::VecX example_q_eq() {
  flapsim::VecX q(4);
  q << 0.09, 0.087, 1.05, 0.52;
  return q;
}

}  // namespace control_test
