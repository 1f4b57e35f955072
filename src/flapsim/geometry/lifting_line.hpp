// Lifting-line extraction from a wing contour (paper section 2.3 and appendix C).
//
// The immersed lifting line must (i) pass through the quarter chord and (ii) be orthogonal to
// the chord at each of its points. A section k of the wing is the segment from a point L_k of the
// leading edge (normalised arc length a_k) to a point T_k of the trailing edge (b_k); the line
// point is its quarter point P_k = L_k + (T_k - L_k)/4, so (i) holds by construction, and the
// extraction finds the sections for which (ii) holds: the chord T_k - L_k is orthogonal to the
// line's tangent t_k at P_k. Equivalently, L_k and T_k are where the plane through P_k orthogonal
// to t_k cuts the two edges, as in appendix C (the tests check it that way).
//
// - Stations: the mean (a_k + b_k)/2 of section k is m_k = m_0 + (1 - m_0) u_k, where u_k is the
//   distribution (0 at the root, 1 at the tip; uniform by default). The tip section is the wing
//   tip itself (a = b = 1, chord 0). The root section is the orthogonal section that touches the
//   root chord (shoulder - trailing root point): min(a_0, b_0) = 0, so no section leaves the wing.
// - Tangent t_k ("the line passing through the two closest quarter-chord line points", appendix
//   C, taken at the scale of the chord): the secant of the line of points over an arc length of
//   tangent_baseline x c_k centred on P_k (c_k the local chord; never shorter than the two
//   neighbouring segments; clamped at the ends). With the neighbours' secant alone the solver
//   fails on finely sampled wings folded at the wrist (the sections would have to fan round the
//   wrist and cross behind it); over one chord it converges for all N tried (docs/geometry.md).
// - Solution: from the paper's first guess (a_k = b_k = u_k: quarter points between edge
//   samples at the same normalised position), the unknowns d_k = b_k - a_k (k < N-1) are solved
//   from the N-1 residuals r_k = (T_k - L_k)/|T_k - L_k| . t_k by Levenberg-Marquardt (Jacobian
//   by finite differences), on 5, 9, 17, ... points first, each level started from the previous
//   one. This imposes the conditions appendix C iterates towards; its literal point-by-point
//   relaxation diverges or leaves the wing on these wings at N = 200 and on folded poses at any
//   N (studies/appendix_c_study.cpp).
// - Converged when max_k |r_k| <= tolerance (the sine of the worst orthogonality error). If not
//   within max_iterations, or if a converged section leaves the contour, throws RunError (step
//   -1, quantity "lifting-line extraction"): never a silent result.
// - Frames: every vector in the frame of the contour (I in flapsim). Right wing: up_dir =
//   chord_dir x line_dir (paper appendix C); for a flat right wing at zero angles (chord along
//   -X, line along +Y) it is -Z. Left wing (the mirror image, line along -Y): up_dir = line_dir
//   x chord_dir, so that it is -Z too (a mirror flips cross products).
// - Twist (optional): a callback gives the twist angle (rad) at a line point; the chord (and up)
//   are rotated by it about the spanwise axis, positive = trailing edge down = nose up on either
//   wing (right wing: right-handed about line_dir; left wing: about -line_dir). The planform,
//   the line and the section end points do not change.
#pragma once

#include <functional>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/geometry/wing_contour.hpp"

namespace flapsim::geometry {

struct LiftingLine;

/// Twist angle (rad) at a lifting-line point given its position (m, frame of the contour).
using TwistFunction = std::function<double(const Vec3& position)>;

enum class WingSide { kRight, kLeft };

struct ExtractionOptions {
  WingSide side = WingSide::kRight;  // sets the sign of up_dir and of the twist (see above)
  int n_points = 40;                 // N >= 3, root and tip included (ignored if distribution set)
  std::vector<double> distribution;  // optional u_k: strictly increasing, u_0 = 0, u_{N-1} = 1
  double tolerance = 1e-10;          // on max_k |chord_dir . line_dir|
  int max_iterations = 100;          // Levenberg-Marquardt iterations per grid level
  double tangent_baseline = 1.0;     // tangent secant length / local chord, >= 0 (see above)
  TwistFunction twist;               // optional
  // Cold-start retries of the root section (see lifting_line.cpp): if the first guess d = 0
  // does not converge, start again with d_0 = -root_start, then +root_start (normalised arc
  // length; 0 disables the retries).
  double root_start = 0.02;
  // Optional warm start (e.g. the previous time step's line of the same wing): its sections,
  // interpolated in u, start the solver on the requested distribution directly; if that fails
  // to converge, the extraction starts again from the first guess. Not owned; may be null.
  const LiftingLine* warm_start = nullptr;
};

struct LinePoint {
  Vec3 position;   // quarter-chord point, m
  double chord;    // m (0 at the tip)
  Vec3 chord_dir;  // unit, leading edge -> trailing edge (twisted)
  Vec3 line_dir;   // unit tangent, root -> tip
  Vec3 up_dir;     // unit, chord_dir x line_dir (right wing) or line_dir x chord_dir (left)
  Vec3 leading;    // section end on the leading edge, m
  Vec3 trailing;   // section end on the trailing edge, m
  double a;        // normalised arc length of `leading` on the leading edge
  double b;        // normalised arc length of `trailing` on the trailing edge
  double u;        // distribution parameter (0 root, 1 tip): maps points between steps
  double twist;    // rad, applied about line_dir
};

struct LiftingLine {
  std::vector<LinePoint> points;  // root (index 0) to tip
  int iterations = 0;             // Levenberg-Marquardt iterations used (all levels)
  double max_residual = 0.0;      // max_k |chord_dir . line_dir| before twist
};

/// Uniform distribution u_k = k/(n-1), n >= 3.
std::vector<double> uniform_distribution(int n);

/// The paper's first guess: quarter points between leading- and trailing-edge samples at the
/// same normalised arc length u_k (not orthogonal to the chord). Same fields as the result;
/// tangents as in the extraction with the given tangent_baseline (in chords).
LiftingLine first_guess_line(const WingContour& contour, const std::vector<double>& distribution,
                             double tangent_baseline);

/// Extracts the lifting line (see the header comment). Throws RunError if it does not converge.
LiftingLine extract_lifting_line(const WingContour& contour, const ExtractionOptions& options);

/// Line tangents (unit) of a polyline of points: at point k the secant over baseline[k] (m) of
/// arc length centred on it, clamped to the ends, and never shorter than the two adjacent
/// segments (baseline 0 gives the neighbours' secant P_{k+1} - P_{k-1}).
std::vector<Vec3> line_tangents(const std::vector<Vec3>& points,
                                const std::vector<double>& baseline);

/// Twist rising linearly from twist_a at point a to twist_b at point b, measured by the
/// projection of the position on the segment a-b and clamped to [twist_a, twist_b] outside it
/// (e.g. the forearm twist: elbow 0, wrist q_wY). Angles in rad, points in m.
TwistFunction linear_twist(const Vec3& a, const Vec3& b, double twist_a, double twist_b);

}  // namespace flapsim::geometry
