// MJCF text of samples::two_arm_tree's 18 coordinates for MuJoCo (tests and benchmark): slides
// X Y Z and hinges Z Y X on the base; shoulder hinges Y X Z, elbow Z, wrist Y Z (MuJoCo composes
// the joints of one body as successive local rotations, like the engine's frame chains);
// explicit inertials, no geoms (no collision work), gravity +Z.
#pragma once

#include <sstream>
#include <string>

#include "flapsim/multibody/samples.hpp"

namespace flapsim::multibody::samples {

inline std::string two_arm_mjcf() {
  const double len[3] = {0.134, 0.162, 0.084}, mass[3] = {0.02, 0.02, 0.01}, r = 0.008;
  auto diag = [](const Mat3& I) {
    std::ostringstream o;
    o.precision(17);
    o << I(0, 0) << " " << I(1, 1) << " " << I(2, 2);
    return o.str();
  };
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"two-arm\"><option gravity=\"0 0 9.81\" timestep=\"0.0001\"/>"
    << "<worldbody><body name=\"base\">"
    << "<joint type=\"slide\" axis=\"1 0 0\"/><joint type=\"slide\" axis=\"0 1 0\"/>"
    << "<joint type=\"slide\" axis=\"0 0 1\"/><joint axis=\"0 0 1\"/><joint axis=\"0 1 0\"/>"
    << "<joint axis=\"1 0 0\"/><inertial pos=\"0 0 0\" mass=\"1.1\" diaginertia=\""
    << diag(samples::ellipsoid_inertia(1.1, 0.15, 0.06, 0.06)) << "\"/>";
  for (int s = 0; s < 2; ++s) {
    const double y = s == 0 ? 1.0 : -1.0;
    x << "<body pos=\"0.02 " << 0.05 * y << " -0.02\">"
      << "<joint axis=\"0 1 0\"/><joint axis=\"1 0 0\"/><joint axis=\"0 0 1\"/>"
      << "<inertial pos=\"0 " << 0.5 * len[0] * y << " 0\" mass=\"" << mass[0]
      << "\" diaginertia=\"" << diag(samples::cylinder_inertia(mass[0], r, len[0], 1)) << "\"/>"
      << "<body pos=\"0 " << len[0] * y << " 0\"><joint axis=\"0 0 1\"/>"
      << "<inertial pos=\"0 " << 0.5 * len[1] * y << " 0\" mass=\"" << mass[1]
      << "\" diaginertia=\"" << diag(samples::cylinder_inertia(mass[1], r, len[1], 1)) << "\"/>"
      << "<body pos=\"0 " << len[1] * y << " 0\"><joint axis=\"0 1 0\"/><joint axis=\"0 0 1\"/>"
      << "<inertial pos=\"0 " << 0.5 * len[2] * y << " 0\" mass=\"" << mass[2]
      << "\" diaginertia=\"" << diag(samples::cylinder_inertia(mass[2], r, len[2], 1)) << "\"/>"
      << "</body></body></body>";
  }
  x << "</body></worldbody></mujoco>";
  return x.str();
}

}  // namespace flapsim::multibody::samples
