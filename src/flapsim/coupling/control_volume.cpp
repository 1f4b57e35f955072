#include "flapsim/coupling/control_volume.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/liftingline/solve.hpp"
#include "flapsim/vpm/interp.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::coupling {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// d f / d x_a at node (i, j, k) of g: fourth-order central differences where the stencil fits,
// second-order ones next to the sub-grid's edge (the boxes' faces lie one node inside).
double ddx(const vpm::Grid& g, const std::vector<double>& f, int a, int i, int j, int k) {
  const std::array<int, 3> n0{i, j, k};
  auto at = [&](int d) {
    std::array<int, 3> m = n0;
    m[a] += d;
    return f[g.index(m[0], m[1], m[2])];
  };
  const int x = n0[a];
  if (x >= 2 && x <= g.n[a] - 3) return (at(-2) - 8 * at(-1) + 8 * at(1) - at(2)) / (12 * g.h);
  if (x >= 1 && x <= g.n[a] - 2) return (at(1) - at(-1)) / (2 * g.h);
  return 0.0;
}

// omega = curl u (1/s) on the nodes one inside the edge of g; zero on the edge. Where every
// stencil fits (two nodes from the edge) the fourth-order differences are written out: the same
// expression as ddx, node by node (z slabs in parallel: no sums across nodes).
void curl(const vpm::Grid& g, const vpm::VectorField& u, vpm::VectorField& w) {
  const std::size_t sx = 1, sy = std::size_t(g.n[0]), sz = sy * std::size_t(g.n[1]);
  const double d = 12 * g.h;
  auto d4 = [d](const double* f, std::size_t s) {
    return (f[-2 * std::ptrdiff_t(s)] - 8 * f[-std::ptrdiff_t(s)] + 8 * f[s] - f[2 * s]) / d;
  };
#pragma omp parallel for schedule(static)
  for (int k = 1; k < g.n[2] - 1; ++k)
    for (int j = 1; j < g.n[1] - 1; ++j) {
      const bool inner = k >= 2 && k <= g.n[2] - 3 && j >= 2 && j <= g.n[1] - 3;
      for (int i = 1; i < g.n[0] - 1; ++i) {
        const std::size_t q = g.index(i, j, k);
        if (inner && i >= 2 && i <= g.n[0] - 3) {
          const double *u0 = u.c[0].data() + q, *u1 = u.c[1].data() + q, *u2 = u.c[2].data() + q;
          w.c[0][q] = d4(u2, sy) - d4(u1, sz);
          w.c[1][q] = d4(u0, sz) - d4(u2, sx);
          w.c[2][q] = d4(u1, sx) - d4(u0, sy);
          continue;
        }
        w.c[0][q] = ddx(g, u.c[2], 1, i, j, k) - ddx(g, u.c[1], 2, i, j, k);
        w.c[1][q] = ddx(g, u.c[0], 2, i, j, k) - ddx(g, u.c[2], 0, i, j, k);
        w.c[2][q] = ddx(g, u.c[1], 0, i, j, k) - ddx(g, u.c[0], 1, i, j, k);
      }
    }
}
}  // namespace

struct BirdControlVolume::Impl {
  std::array<int, 3> off{};  // flow-grid index of the sub-grid's node (0, 0, 0)
  std::unique_ptr<vpm::Interpolator> interp;
  std::unique_ptr<vpm::PoissonSolver> poisson;
  vpm::VectorField omega, u;          // total, on the sub-grid (u with the free stream)
  vpm::VectorField omega_new, u_new;  // newest sheet + bound lines, and their velocity
  vpm::VectorField omega_curl;        // curl u (the curl_of_u option)
  Vec3 u_inf = Vec3::Zero();
  vpm::Particles parts;
  std::vector<liftingline::VortexParticle> line_particles;  // the step's sheet and bound lines
};

BirdControlVolume::BirdControlVolume(CoupledBird& bird, const std::vector<wake::Box>& boxes,
                                     const Vec3& x_ref_D, const std::string& where, bool curl_of_u)
    : impl_(std::make_unique<Impl>()), curl_of_u_(curl_of_u) {
  FLAPSIM_CHECK(!boxes.empty(), "control volume: no box");
  const vpm::Grid& g = bird.flow().grid();
  const vpm::VpmOptions& vo = bird.flow().options();
  // Sub-grid: the union of the boxes snapped outwards to nodes, plus one node on every side
  // (ControlVolumeForce wants its faces to be interior nodes).
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] = g.n[a], hi[a] = -1;
    for (const wake::Box& b : boxes) {
      if (!(b.hi[a] > b.lo[a]))
        throw InputError(where, "control-volume box: hi must exceed lo on every axis");
      lo[a] = std::min(lo[a], static_cast<int>(std::floor((b.lo[a] - g.origin[a]) / g.h + 1e-9)));
      hi[a] = std::max(hi[a], static_cast<int>(std::ceil((b.hi[a] - g.origin[a]) / g.h - 1e-9)));
    }
    if (lo[a] - 1 < 0 || hi[a] + 1 > g.n[a] - 1 || vo.bc[a] != vpm::Boundary::Unbounded)
      throw InputError(where,
                       "control-volume box must lie inside the flow grid with a node to "
                       "spare on every side (axis " +
                           std::to_string(a) + ")");
    impl_->off[a] = lo[a] - 1;
    sub_.n[a] = hi[a] - lo[a] + 3;
  }
  sub_.h = g.h;
  sub_.origin = g.node(impl_->off[0], impl_->off[1], impl_->off[2]);
  impl_->interp = std::make_unique<vpm::Interpolator>(
      sub_, std::array<bool, 3>{false, false, false}, vo.kernel);
  vpm::PoissonOptions po;
  po.kernel = vo.green;
  po.eps_over_h = vo.eps_over_h;
  po.planner = vo.planner;
  impl_->poisson = std::make_unique<vpm::PoissonSolver>(sub_, po);
  impl_->omega = vpm::make_vector_field(sub_);
  impl_->u = vpm::make_vector_field(sub_);
  impl_->u_new = vpm::make_vector_field(sub_);
  impl_->u_inf = vo.u_inf;
  rho_ = bird.options().rho;
  x_ref_ = x_ref_D;
  boxes_ = boxes;
  flow_origin_ = g.origin;
  for (const wake::Box& b : boxes) cv_.emplace_back(sub_, b, x_ref_D, rho_);
}

BirdControlVolume::~BirdControlVolume() = default;

void BirdControlVolume::before_step(CoupledBird& bird) {
  const auto t0 = Clock::now();
  vpm::VpmSolver& f = bird.flow();
  const vpm::Grid& g = f.grid();
  const vpm::VectorField& w = f.vorticity();
  const vpm::VectorField& u = f.wake_velocity();
  Impl& m = *impl_;
  const Vec3 moved = g.origin - flow_origin_;
  if (moved.norm() > 1e-9 * g.h) {  // the grid followed the bird: the boxes go with it
    flow_origin_ = g.origin;
    sub_.origin += moved;
    m.interp = std::make_unique<vpm::Interpolator>(sub_, std::array<bool, 3>{false, false, false},
                                                   f.options().kernel);
    cv_.clear();
    for (wake::Box& b : boxes_) {
      b.lo += moved, b.hi += moved;
      cv_.emplace_back(sub_, b, x_ref_, rho_);
    }
    ++moves_;
  }
#pragma omp parallel for schedule(static)
  for (int k = 0; k < sub_.n[2]; ++k)
    for (int j = 0; j < sub_.n[1]; ++j) {
      const std::size_t q = sub_.index(0, j, k);
      const std::size_t Q = g.index(m.off[0], j + m.off[1], k + m.off[2]);
      for (int c = 0; c < 3; ++c) {
        const double ui = m.u_inf[c];
        const double *ws = w.c[c].data() + Q, *us = u.c[c].data() + Q;
        double *wd = m.omega.c[c].data() + q, *ud = m.u.c[c].data() + q;
        for (int i = 0; i < sub_.n[0]; ++i) {
          wd[i] = ws[i];
          ud[i] = us[i] + ui;
        }
      }
    }
  seconds_ += since(t0);
}

void BirdControlVolume::after_step(CoupledBird& bird, double t_n) {
  const auto t0 = Clock::now();
  Impl& m = *impl_;
  // The particles the step handed the flow (liftingline keeps this step's sheet and circulation
  // after end_step): the sheet shed over [t_{n-1}, t_n] and the bound lines at t_n.
  std::vector<liftingline::VortexParticle>& p = m.line_particles;
  p.clear();
  const liftingline::LineParams& lp = bird.options().line;
  liftingline::shed_particles(bird.lines(), lp, p);
  liftingline::bound_particles(bird.lines(), lp, p);
  m.parts.clear();
  const double vol = sub_.h * sub_.h * sub_.h;
  for (const auto& q : p) {
    const std::array<double, 3> x{q.x[0], q.x[1], q.x[2]};
    if (!m.interp->inside(x)) {
      ++outside_;
      continue;
    }
    m.parts.push(x, {q.alpha[0], q.alpha[1], q.alpha[2]}, vol);
  }
  m.interp->p2m(m.parts, m.omega_new);  // the flow's P2M (VpmSolver deposits with smoothing 0)
  m.poisson->velocity(m.omega_new, m.u_new);
  const long long nsub = static_cast<long long>(sub_.size());
  for (int c = 0; c < 3; ++c) {
    double *w = m.omega.c[c].data(), *u = m.u.c[c].data();
    const double *wn = m.omega_new.c[c].data(), *un = m.u_new.c[c].data();
#pragma omp parallel for schedule(static)
    for (long long q = 0; q < nsub; ++q) {
      w[q] += wn[q];
      u[q] += un[q];
    }
  }
  if (curl_of_u_) {
    if (m.omega_curl.c[0].size() != sub_.size()) m.omega_curl = vpm::make_vector_field(sub_);
    curl(sub_, m.u, m.omega_curl);
  }
  for (auto& cv : cv_) cv.push(t_n, curl_of_u_ ? m.omega_curl : m.omega, m.u);
  seconds_ += since(t0);
}

Vec3 profile_drag_force(const std::vector<liftingline::Line>& lines, double rho) {
  Vec3 f = Vec3::Zero();
  for (const auto& L : lines)
    for (std::size_t k = 0; k < L.geometry.size() && k < L.result.points.size(); ++k) {
      const liftingline::LinePoint& q = L.geometry[k];
      const liftingline::PointResult& r = L.result.points[k];
      const Vec3 vp = r.v_rel - r.v_rel.dot(q.e_line) * q.e_line;
      const double s = vp.norm();
      if (s > 0) f += 0.5 * rho * s * q.chord * r.cd * r.weight * vp;
    }
  return f;
}

void BirdControlVolume::save(io::CheckpointWriter& w, const std::string& prefix) const {
  Archive a;
  auto& m = const_cast<BirdControlVolume&>(*this);  // writing only reads the fields
  std::size_t n = cv_.size();
  a(n);
  for (wake::Box& b : m.boxes_) a(b.lo), a(b.hi);
  a(m.sub_.origin), a(m.flow_origin_), a(m.moves_), a(m.seconds_), a(m.outside_);
  for (const auto& cv : cv_) {
    wake::ControlVolumeForce::History h = cv.history();
    a(h.n);
    for (auto& s : h.s) a(s.t), a(s.terms.impulse), a(s.terms.lamb), a(s.terms.surface);
  }
  a.save(w, prefix + "control_volume");
}

void BirdControlVolume::load(const io::CheckpointReader& r, const std::string& prefix) {
  Archive a(r, prefix + "control_volume");
  std::size_t n = 0;
  a(n);
  if (n != cv_.size()) throw InputError(r.where(), "checkpoint: another number of CV boxes");
  std::vector<wake::Box> boxes = boxes_;
  Vec3 origin, flow_origin;
  int moves = 0;
  double seconds = 0;
  long outside = 0;
  for (wake::Box& b : boxes) a(b.lo), a(b.hi);
  a(origin), a(flow_origin), a(moves), a(seconds), a(outside);
  std::vector<wake::ControlVolumeForce::History> hist(n);
  for (auto& h : hist) {
    a(h.n);
    for (auto& s : h.s) a(s.t), a(s.terms.impulse), a(s.terms.lamb), a(s.terms.surface);
    if (h.n < 0) throw InputError(r.where(), "checkpoint: bad CV record");
  }
  a.done();
  if (origin != sub_.origin) {  // the boxes had moved with the grid (as before_step does)
    sub_.origin = origin;
    impl_->interp = std::make_unique<vpm::Interpolator>(
        sub_, std::array<bool, 3>{false, false, false}, impl_->interp->kernel());
    cv_.clear();
    for (const wake::Box& b : boxes) cv_.emplace_back(sub_, b, x_ref_, rho_);
  }
  boxes_ = boxes;
  flow_origin_ = flow_origin;
  moves_ = moves, seconds_ = seconds, outside_ = outside;
  for (std::size_t k = 0; k < n; ++k) cv_[k].restore(hist[k]);
}

}  // namespace flapsim::coupling
