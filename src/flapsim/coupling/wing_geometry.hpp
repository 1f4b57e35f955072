// coupling: the bird's skeleton as wing geometry (paper section 2.3, figure 4; appendix C).
//
// From the multibody state (after multibody::forward_kinematics) of a bird with feathers:
//   - wing_points():   shoulder, wrist, hand tip, feather tips s4 ... p3 and the body's forward
//                      axis in I (geometry::WingPoints) for one wing (0 right, 1 left; the left
//                      wing's points are the mirror image the bird model gives, so the contour
//                      and extraction run with WingSide::kLeft);
//   - feather_segments(): root-tip segments of the seven feathers, index = bird::FeatherId
//                      (p3 first), for the force transfer;
//   - forearm_twist_function(): the pronation twist of the wrist rotation along the forearm,
//                      0 at the elbow rising to q_wY at the wrist (bird::forearm_twist), and 0
//                      outboard of the wrist and inboard of the elbow. Outboard, the hand's
//                      rotation already shows in the contour (the primaries' tips move with the
//                      hand); the arm does not twist. So the twist is discontinuous at the
//                      wrist by q_wY (|q_wY| <= A_wY = 0.083 A_sX = 5 deg for the figure-6 gait).
//   - to_line_geometry(): geometry::LiftingLine (root to tip) + point velocities -> the
//                      liftingline::LineGeometry the solver takes. Right wing: same order.
//                      Left wing: reversed (tip to root) and line_dir negated, so that
//                      e_up = e_chord x e_line equals the extraction's up_dir (-Z when flat) on
//                      both wings and positive circulation lifts on both.
// Units SI, frame I (= the flow frame D while the body is held: see step.hpp).
#pragma once

#include <array>
#include <vector>

#include "flapsim/bird/bird.hpp"
#include "flapsim/geometry/force_transfer.hpp"
#include "flapsim/geometry/lifting_line.hpp"
#include "flapsim/geometry/line_motion.hpp"
#include "flapsim/geometry/wing_contour.hpp"
#include "flapsim/liftingline/line.hpp"
#include "flapsim/multibody/state.hpp"

namespace flapsim::coupling {

geometry::WingPoints wing_points(const bird::Bird& b, const multibody::Data& d, int side);
std::array<geometry::FeatherSegment, bird::kFeathers> feather_segments(const bird::Bird& b,
                                                                       const multibody::Data& d,
                                                                       int side);
geometry::TwistFunction forearm_twist_function(const bird::Bird& b, const multibody::Data& d,
                                               const VecX& q, int side);

/// Extraction options for one wing (side, points, twist from the state, optional warm start).
geometry::ExtractionOptions extraction_options(const bird::Bird& b, const multibody::Data& d,
                                               const VecX& q, int side, int n_points,
                                               const geometry::LiftingLine* warm_start);
/// How a line was obtained (robust_extraction).
struct ExtractionStats {
  int attempts = 0;              ///< extract_lifting_line calls (1 = the first succeeded)
  bool fallback = false;         ///< none converged: re-projected first guess used (see below)
  double contour_s = 0;          ///< wall time of the contour (geometry::build_wing_contour), s
  double tangent_baseline = -1;  ///< baseline (chords) of the returned line; -1: the fallback
};
/// Contour + extraction of one wing at the state of d / q. geometry::extract_lifting_line does
/// not converge on every pose of the real bird (tangent_baseline 1, cold start: fails on ~half
/// of the upstroke poses at 20 points; docs/coupling.md), so this tries, in order: warm start
/// and cold start with tangent_baseline first_baseline, then the others of 1, 0.5, 0.25, 0 and
/// 2 chords (the coupled loop passes the previous step's baseline, so that the line changes
/// baseline only when it must: lines of different baselines differ by up to ~7 mm, which the
/// finite-difference velocities would see). If none converges
/// (2 of 168 poses over a period at 12-24 points), it takes the paper's first guess and
/// re-projects each chord orthogonal to the line (appendix C's first correction, without the
/// point moves): the line then stays at the first guess' quarter points, orthogonal, but not
/// on the converged sections. stats says which was used; the run counts the fallbacks.
geometry::LiftingLine extract_wing_line(const bird::Bird& b, const multibody::Data& d,
                                        const VecX& q, int side, int n_points,
                                        const geometry::LiftingLine* warm_start,
                                        ExtractionStats* stats = nullptr,
                                        double first_baseline = 1.0);

/// The solver's geometry of one wing's line; motion[k] is the velocity of line.points[k].
liftingline::LineGeometry to_line_geometry(const geometry::LiftingLine& line,
                                           const std::vector<geometry::PointMotion>& motion,
                                           int side);
/// Index in the solver's geometry of point k of the extracted line (the reversal of the left).
inline std::size_t solver_index(std::size_t k, std::size_t n, int side) {
  return side == 0 ? k : n - 1 - k;
}

}  // namespace flapsim::coupling
