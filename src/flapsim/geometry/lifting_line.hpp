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
//   root closure (shoulder - s4 tip): min(a_0, b_0) = 0, so no section leaves the wing.
// - Tangent t_k: derivative of the quadratic through P_{k-1}, P_k, P_{k+1} (one-sided through
//   P_0..P_2 at the root, P_{N-3}..P_{N-1} at the tip), parameterised by the chord length between
//   points: second order for any spacing.
// - First guess (the paper's): a_k = b_k = u_k, the quarter points between edge samples at the
//   same normalised position. Then the unknowns d_k = b_k - a_k (k < N-1) are solved from the N-1
//   orthogonality residuals r_k = (T_k - L_k)/|T_k - L_k| . t_k by Newton's method with a line
//   search (Jacobian by coloured finite differences). Appendix C's point-by-point relaxation of
//   the same conditions amplifies short waves along the line by about
//   (3c/16h)|tan(sweep_LE) - tan(sweep_TE)| (c chord, h spacing): it diverges on finely sampled
//   tapered wings, hence Newton (docs/geometry.md).
// - Converged when max_k |r_k| <= tolerance (the sine of the worst orthogonality error). If not
//   within max_iterations, or if a converged section leaves the contour, throws RunError (step
//   -1, quantity "lifting-line extraction"): never a silent result.
// - Frames: every vector in the frame of the contour (I in flapsim). up_dir = chord_dir x
//   line_dir: for a flat right wing at zero angles (chord along -X, line along +Y) it is -Z.
// - Twist (optional): a callback gives the twist angle (rad) at a line point; the chord (and up)
//   are rotated by it about line_dir (right hand: positive = trailing edge down on the right
//   wing = nose up). The planform, the line and the section end points do not change.
#pragma once

#include <functional>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/geometry/wing_contour.hpp"

namespace flapsim::geometry {

/// Twist angle (rad) at a lifting-line point given its position (m, frame of the contour).
using TwistFunction = std::function<double(const Vec3& position)>;

struct ExtractionOptions {
  int n_points = 40;                 // N >= 3, root and tip included (ignored if distribution set)
  std::vector<double> distribution;  // optional u_k: strictly increasing, u_0 = 0, u_{N-1} = 1
  double tolerance = 1e-10;          // on max_k |chord_dir . line_dir|
  int max_iterations = 100;          // Levenberg-Marquardt iterations per grid level
  double tangent_baseline = 1.0;     // tangent secant length / local chord (see above)
  TwistFunction twist;               // optional
};

struct LinePoint {
  Vec3 position;   // quarter-chord point, m
  double chord;    // m (0 at the tip)
  Vec3 chord_dir;  // unit, leading edge -> trailing edge (twisted)
  Vec3 line_dir;   // unit tangent, root -> tip
  Vec3 up_dir;     // unit, chord_dir x line_dir
  Vec3 leading;    // section end on the leading edge, m
  Vec3 trailing;   // section end on the trailing edge, m
  double a;        // normalised arc length of `leading` on the leading edge
  double b;        // normalised arc length of `trailing` on the trailing edge
  double u;        // distribution parameter (0 root, 1 tip): maps points between steps
  double twist;    // rad, applied about line_dir
};

struct LiftingLine {
  std::vector<LinePoint> points;  // root (index 0) to tip
  int iterations = 0;             // Newton iterations used
  double max_residual = 0.0;      // max_k |chord_dir . line_dir| before twist
};

/// Uniform distribution u_k = k/(n-1), n >= 3.
std::vector<double> uniform_distribution(int n);

/// The paper's first guess: quarter points between leading- and trailing-edge samples at the
/// same normalised arc length u_k (not orthogonal to the chord). Same fields as the result.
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
