// bird: MuJoCo MJCF export of the rigid skeleton (`flapsim export-mjcf`).
//
// Writes the massive bodies of a multibody Model (the bird's body and bones, with masses,
// centres of mass, inertias about the CoM and joints) as MJCF XML; massless subtrees (the
// control-feathers) and point springs are left out. MuJoCo conventions followed:
//  - several joints in one MuJoCo body compose as successive local transformations in the order
//    they are listed, so each chain of massless intermediate frames (shoulder Y–X–Z, wrist Y–Z,
//    body x–y–z–yaw–pitch–roll) is merged into the massive body that ends it (the chain must have
//    zero offsets between its elementary joints, which build_bird guarantees);
//  - inertia is given about the centre of mass (<inertial fullinertia>); geoms are visual only
//    (density 0, no contacts);
//  - every moving body has mass > 0 (merging leaves no massless body);
//  - coordinates map one to one to MuJoCo joints (slide/hinge, same order as the Model, same
//    sign), so qpos = q and MuJoCo's mass matrix equals ours. With free_joint = true the six
//    body coordinates become one <freejoint> (position + unit quaternion) instead.
// Gravity is written as the model's (Z down in flapsim: "0 0 9.81").
#pragma once

#include <string>

#include "flapsim/bird/bird.hpp"

namespace flapsim::bird {

struct MjcfOptions {
  std::string model_name = "flapsim_bird";
  bool free_joint = false;  ///< body as <freejoint/> instead of 3 slides + 3 hinges
  double timestep = 1e-4;   ///< s, written in <option>
};

/// MJCF text of the rigid skeleton of `b` (feathers omitted even if present).
std::string to_mjcf(const Bird& b, const MjcfOptions& opt = {});

}  // namespace flapsim::bird
