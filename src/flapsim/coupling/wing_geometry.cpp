#include "flapsim/coupling/wing_geometry.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "flapsim/core/error.hpp"

namespace flapsim::coupling {

namespace fb = flapsim::bird;
namespace geo = flapsim::geometry;

geo::WingPoints wing_points(const fb::Bird& b, const multibody::Data& d, int side) {
  FLAPSIM_CHECK(b.feathers, "coupling needs the bird with its feathers");
  geo::WingPoints w;
  w.shoulder = fb::shoulder_position(b, d, side);
  w.wrist = fb::wrist_position(b, d, side);
  w.hand_tip = fb::hand_tip_position(b, d, side);
  for (int k = fb::kFeathers - 1; k >= 0; --k)
    w.feather_tips.push_back(fb::feather_tip(b, d, side, k));
  w.body_forward = d.R_I[b.body].col(0);
  return w;
}

std::array<geo::FeatherSegment, fb::kFeathers> feather_segments(const fb::Bird& b,
                                                                const multibody::Data& d,
                                                                int side) {
  std::array<geo::FeatherSegment, fb::kFeathers> s;
  for (int k = 0; k < fb::kFeathers; ++k)
    s[k] = {fb::feather_root(b, d, side, k), fb::feather_tip(b, d, side, k)};
  return s;
}

geo::TwistFunction forearm_twist_function(const fb::Bird& b, const multibody::Data& d,
                                          const VecX& q, int side) {
  const Vec3 e = fb::elbow_position(b, d, side), w = fb::wrist_position(b, d, side);
  const double lf = (w - e).norm();
  const double qwy = q[b.wing[side].coord[fb::kWristY]];
  const fb::AnatomySpec a = b.anatomy;
  return [e, w, lf, qwy, a](const Vec3& x) {
    const double xi = (x - e).dot(w - e) / lf;  // m along the forearm from the elbow
    if (xi < 0 || xi > lf) return 0.0;
    return fb::forearm_twist(a, xi * a.l_forearm / lf, qwy);
  };
}

/// Every segment runs along the line directions at both its ends (liftingline needs it).
static bool runs_along(const geo::LiftingLine& L) {
  for (std::size_t i = 0; i + 1 < L.points.size(); ++i) {
    const Vec3 dd = L.points[i + 1].position - L.points[i].position;
    if (dd.dot(L.points[i].line_dir) <= 0 || dd.dot(L.points[i + 1].line_dir) <= 0) return false;
  }
  return true;
}

geo::ExtractionOptions extraction_options(const fb::Bird& b, const multibody::Data& d,
                                          const VecX& q, int side, int n_points,
                                          const geo::LiftingLine* warm_start) {
  geo::ExtractionOptions o;
  o.side = side == 0 ? geo::WingSide::kRight : geo::WingSide::kLeft;
  o.n_points = n_points;
  o.twist = forearm_twist_function(b, d, q, side);
  o.warm_start = warm_start;
  return o;
}

geo::LiftingLine extract_wing_line(const fb::Bird& b, const multibody::Data& d, const VecX& q,
                                   int side, int n_points, const geo::LiftingLine* warm_start,
                                   ExtractionStats* stats, double first_baseline) {
  ExtractionStats st;
  const auto t0 = std::chrono::steady_clock::now();
  const geo::WingContour c = geo::build_wing_contour(wing_points(b, d, side));
  st.contour_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  geo::ExtractionOptions o = extraction_options(b, d, q, side, n_points, nullptr);
  std::vector<double> baselines{first_baseline};
  for (double tb : {1.0, 0.5, 0.25, 0.0, 2.0})
    if (tb != first_baseline) baselines.push_back(tb);
  for (double tb : baselines) {
    o.tangent_baseline = tb;
    for (const geo::LiftingLine* w : {warm_start, static_cast<const geo::LiftingLine*>(nullptr)}) {
      o.warm_start = w;
      ++st.attempts;
      try {
        geo::LiftingLine L = geo::extract_lifting_line(c, o);
        if (runs_along(L)) {
          st.tangent_baseline = tb;
          if (stats) *stats = st;
          return L;
        }
      } catch (const RunError&) {
      }
      if (warm_start == nullptr) break;  // cold start already tried
    }
  }
  // Fallback: the first guess with each chord re-projected orthogonal to the line, twisted.
  st.fallback = true;
  geo::LiftingLine L = geo::first_guess_line(c, geo::uniform_distribution(n_points), 1.0);
  const double sgn = side == 0 ? 1.0 : -1.0;
  L.max_residual = 0;
  // Where the first guess folds back (at the wrist of a folded wing), drop interior points
  // until every segment runs along both its end tangents (liftingline::check_geometry).
  std::vector<Vec3> pts, tan;
  for (bool changed = true; changed;) {
    changed = false;
    pts.clear();
    for (const geo::LinePoint& p : L.points) pts.push_back(p.position);
    tan = geo::line_tangents(pts, std::vector<double>(pts.size(), 0.0));
    for (std::size_t i = 0; i + 1 < pts.size() && pts.size() > 3; ++i) {
      const Vec3 dd = pts[i + 1] - pts[i];
      if (dd.dot(tan[i]) <= 1e-9 * dd.norm() || dd.dot(tan[i + 1]) <= 1e-9 * dd.norm()) {
        const std::size_t drop = (i + 1 + 1 < pts.size()) ? i + 1 : i;  // keep root and tip
        L.points.erase(L.points.begin() + static_cast<std::ptrdiff_t>(drop == 0 ? 1 : drop));
        changed = true;
        break;
      }
    }
  }
  for (std::size_t i = 0; i < L.points.size(); ++i) {
    geo::LinePoint& p = L.points[i];
    const Vec3 t = tan[i];
    Vec3 cd = p.chord_dir - p.chord_dir.dot(t) * t;
    const double s = cd.norm();
    L.max_residual = std::max(L.max_residual, std::abs(p.chord_dir.dot(t)));
    if (s > 1e-12) cd /= s;
    p.chord *= s;
    p.twist = o.twist ? o.twist(p.position) : 0.0;
    const Vec3 k = sgn * t;  // nose-up rotation axis (lifting_line.hpp)
    cd = cd * std::cos(p.twist) + k.cross(cd) * std::sin(p.twist);
    p.chord_dir = cd.normalized();
    p.line_dir = t;
    p.up_dir = side == 0 ? p.chord_dir.cross(t) : t.cross(p.chord_dir);
  }
  if (stats) *stats = st;
  return L;
}

liftingline::LineGeometry to_line_geometry(const geo::LiftingLine& line,
                                           const std::vector<geo::PointMotion>& motion, int side) {
  const std::size_t n = line.points.size();
  FLAPSIM_CHECK(motion.size() == n, "to_line_geometry: one motion per point");
  liftingline::LineGeometry g(n);
  for (std::size_t k = 0; k < n; ++k) {
    const geo::LinePoint& p = line.points[k];
    liftingline::LinePoint& q = g[solver_index(k, n, side)];
    q.x = p.position;
    q.chord = std::max(0.0, p.chord);
    q.e_chord = p.chord_dir;
    q.e_line = side == 0 ? p.line_dir : Vec3(-p.line_dir);
    q.e_up = q.e_chord.cross(q.e_line).normalized();
    q.v = motion[k].velocity;
  }
  return g;
}

}  // namespace flapsim::coupling
