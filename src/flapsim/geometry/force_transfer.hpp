// Transfer of lifting-line forces to the feathers (paper section 2.3, figure 3).
//
// Each lifting-line point goes to its closest feather: the feather whose segment root-tip is
// nearest to the point (distance to the segment, not to its centre: a point beside the root of
// a long feather belongs to that feather, not to a shorter neighbour whose centre happens to be
// closer; ties go to the lower index). Each feather f then receives, at its centre x_f (the
// midpoint of root and tip),
//   F_f = sum_l dF_l                                   (section 2.3)
//   M_f = sum_l (x_l - x_f) x dF_l  [+ sum_l dM_l]     (section 2.3, M_f = sum dx_l x dF_l)
// where dM_l are optional point moments (e.g. the airfoil's quarter-chord moment). So
// sum_f F_f = sum_l dF_l and, about any point O,
// sum_f [(x_f - O) x F_f + M_f] = sum_l [(x_l - O) x dF_l + dM_l] (to round-off).
// Units: m, N, N*m; any one frame (I in flapsim).
#pragma once

#include <span>
#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::geometry {

struct FeatherSegment {
  Vec3 root;  // m
  Vec3 tip;   // m
  Vec3 centre() const { return 0.5 * (root + tip); }
};

struct FeatherLoad {
  Vec3 force = Vec3::Zero();   // N, applied at the feather's centre
  Vec3 moment = Vec3::Zero();  // N*m
};

/// Index of the feather whose segment is nearest to x (m).
int nearest_feather(std::span<const FeatherSegment> feathers, const Vec3& x);

/// Loads on each feather from forces dF_l (N) at points x_l (m) and optional point moments
/// dM_l (N*m; empty = none). `assignment`, if given, receives each point's feather index.
std::vector<FeatherLoad> transfer_line_forces(std::span<const FeatherSegment> feathers,
                                              std::span<const Vec3> points,
                                              std::span<const Vec3> forces,
                                              std::span<const Vec3> moments = {},
                                              std::vector<int>* assignment = nullptr);

}  // namespace flapsim::geometry
