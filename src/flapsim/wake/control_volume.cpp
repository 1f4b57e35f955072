#include "flapsim/wake/control_volume.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::wake {

namespace {

constexpr double kInvNm1 = 0.5;  // 1/(N-1), N = 3

// Node index range [lo, hi] covering the box (snapped outwards), at least one node inside the
// grid on every side so that the faces are interior nodes.
void snap(const vpm::Grid& g, const Box& b, std::array<int, 3>& lo, std::array<int, 3>& hi) {
  for (int a = 0; a < 3; ++a) {
    FLAPSIM_CHECK(b.hi[a] > b.lo[a], "control volume: box must have hi > lo on every axis");
    lo[a] = static_cast<int>(std::floor((b.lo[a] - g.origin[a]) / g.h + 1e-9));
    hi[a] = static_cast<int>(std::ceil((b.hi[a] - g.origin[a]) / g.h - 1e-9));
    FLAPSIM_CHECK(lo[a] >= 1 && hi[a] <= g.n[a] - 2 && hi[a] > lo[a],
                  "control volume: the box must lie at least one node inside the grid");
  }
}

// Trapezoid weight of index i on [lo, hi] (in units of h).
double tw(int i, int lo, int hi) { return (i == lo || i == hi) ? 0.5 : 1.0; }

Vec3 at(const vpm::VectorField& f, std::size_t q) { return {f.c[0][q], f.c[1][q], f.c[2][q]}; }

std::vector<SurfaceNode> surface_nodes(const vpm::Grid& g, const std::array<int, 3>& lo,
                                       const std::array<int, 3>& hi, const Vec3& x_ref) {
  std::vector<SurfaceNode> s;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      std::array<int, 3> ijk{};
      ijk[a] = side ? hi[a] : lo[a];
      Vec3 n = Vec3::Zero();
      n[a] = side ? 1.0 : -1.0;
      for (int j = lo[b]; j <= hi[b]; ++j)
        for (int k = lo[c]; k <= hi[c]; ++k) {
          ijk[b] = j, ijk[c] = k;
          const double w = tw(j, lo[b], hi[b]) * tw(k, lo[c], hi[c]) * g.h * g.h;
          s.push_back(
              {g.index(ijk[0], ijk[1], ijk[2]), n, w, g.node(ijk[0], ijk[1], ijk[2]) - x_ref});
        }
    }
  }
  return s;
}

ImpulseTerms volume_and_surface(const vpm::Grid& g, const std::array<int, 3>& lo,
                                const std::array<int, 3>& hi, const Vec3& x_ref,
                                const std::vector<SurfaceNode>& surf, const vpm::VectorField& w,
                                const vpm::VectorField& u) {
  FLAPSIM_CHECK(w.c[0].size() == g.size() && u.c[0].size() == g.size(),
                "control volume: fields do not match the grid");
  ImpulseTerms t;
  const double h3 = g.h * g.h * g.h;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const double wjk = tw(j, lo[1], hi[1]) * tw(k, lo[2], hi[2]) * h3;
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const std::size_t q = g.index(i, j, k);
        const Vec3 om = at(w, q);
        if (om.isZero(0.0)) continue;
        const double wt = wjk * tw(i, lo[0], hi[0]);
        const Vec3 x = g.node(i, j, k) - x_ref;
        t.impulse += wt * x.cross(om);
        t.lamb += wt * at(u, q).cross(om);
      }
    }
  t.impulse *= kInvNm1;
  for (const SurfaceNode& s : surf) {
    const Vec3 om = at(w, s.node), uu = at(u, s.node);
    // n . gamma_imp = -1/(N-1) (n.u)(x x omega) + 1/(N-1) (n.omega)(x x u)
    t.surface += s.w * kInvNm1 * (-s.n.dot(uu) * s.x.cross(om) + s.n.dot(om) * s.x.cross(uu));
  }
  return t;
}

}  // namespace

ImpulseTerms impulse_terms(const vpm::Grid& grid, const Box& box, const Vec3& x_ref_D,
                           const vpm::VectorField& omega, const vpm::VectorField& u_D) {
  std::array<int, 3> lo{}, hi{};
  snap(grid, box, lo, hi);
  return volume_and_surface(grid, lo, hi, x_ref_D, surface_nodes(grid, lo, hi, x_ref_D), omega,
                            u_D);
}

ControlVolumeForce::ControlVolumeForce(const vpm::Grid& grid, const Box& box, const Vec3& x_ref_D,
                                       double rho)
    : grid_(grid), x_ref_(x_ref_D), rho_(rho) {
  FLAPSIM_CHECK(rho > 0, "control volume: density must be > 0");
  snap(grid_, box, lo_, hi_);
  for (const SurfaceNode& s : surface_nodes(grid_, lo_, hi_, x_ref_))
    surface_.push_back({s.node, s.n, s.w, s.x});
}

void ControlVolumeForce::push(double t_s, const vpm::VectorField& omega,
                              const vpm::VectorField& u_D) {
  if (n_ > 0) FLAPSIM_CHECK(t_s > s_[(n_ - 1) % 3].t, "control volume: time must increase");
  Sample& slot = s_[n_ % 3];
  slot.t = t_s;
  slot.terms = volume_and_surface(grid_, lo_, hi_, x_ref_, surface_, omega, u_D);
  ++n_;
}

ControlVolumeForce::Result ControlVolumeForce::result() const {
  FLAPSIM_CHECK(ready(), "control volume: needs three samples");
  const Sample& a = s_[(n_ - 3) % 3];  // previous
  const Sample& m = s_[(n_ - 2) % 3];  // middle: the force is for this one
  const Sample& b = s_[(n_ - 1) % 3];  // next
  Result r;
  r.t = m.t;
  r.terms = m.terms;
  // Central differences on a possibly non-uniform spacing (second order at the middle).
  const double h1 = m.t - a.t, h2 = b.t - m.t;
  const double ca = -h2 / (h1 * (h1 + h2)), cm = (h2 - h1) / (h1 * h2), cb = h1 / (h2 * (h1 + h2));
  r.d_impulse_dt = ca * a.terms.impulse + cm * m.terms.impulse + cb * b.terms.impulse;
  r.force = rho_ * (-r.d_impulse_dt + m.terms.lamb + m.terms.surface);  // eq. 17
  return r;
}

Box ControlVolumeForce::snapped_box() const {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = grid_.origin[a] + grid_.h * lo_[a];
    b.hi[a] = grid_.origin[a] + grid_.h * hi_[a];
  }
  return b;
}

}  // namespace flapsim::wake
