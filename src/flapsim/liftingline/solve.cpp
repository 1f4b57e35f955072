#include "flapsim/liftingline/solve.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"
#include "flapsim/core/fault.hpp"
#include "flapsim/liftingline/biot_savart.hpp"

namespace flapsim::liftingline {
namespace {

/// Piecewise-linear interpolation of f (given at eta_src) at eta.
double interp(const std::vector<double>& eta_src, const std::vector<double>& f, double eta) {
  auto it = std::upper_bound(eta_src.begin(), eta_src.end(), eta);
  std::size_t k = static_cast<std::size_t>(it - eta_src.begin());
  k = std::clamp<std::size_t>(k, 1, eta_src.size() - 1) - 1;
  const double d = eta_src[k + 1] - eta_src[k];
  const double t = d > 0 ? std::clamp((eta - eta_src[k]) / d, 0.0, 1.0) : 0.0;
  return (1 - t) * f[k] + t * f[k + 1];
}

struct Section {
  double gamma_kj = 0;
  double alpha = 0, re = 0, vperp = 0;
  Vec3 e_perp = Vec3::Zero();
  polar::Coefficients c;
};

/// attachment: the separation lag's f (polar/separation.hpp), or < 0 for the static polar.
Section section(const LinePoint& pt, const Vec3& vrel, const polar::Polar& polar, double nu,
                bool count, double attachment) {
  Section s;
  const Vec3 vp = vrel - vrel.dot(pt.e_line) * pt.e_line;
  s.vperp = vp.norm();
  s.alpha = std::atan2(vp.dot(pt.e_up), vp.dot(pt.e_chord));
  s.re = s.vperp * pt.chord / nu;
  if (s.vperp > 0) s.e_perp = vp / s.vperp;
  if (s.re > 0) {
    s.c = polar.at(s.alpha, s.re, count);
    if (attachment >= 0) s.c.cl = polar::lagged_lift(polar.split(s.alpha, s.re), attachment);
    s.gamma_kj = 0.5 * s.vperp * pt.chord * s.c.cl;
  }
  return s;
}

}  // namespace

StepReport solve_step(std::vector<Line>& lines, const std::vector<std::vector<Vec3>>& u_flow,
                      const LineParams& p, double dt) {
  FLAPSIM_CHECK(u_flow.size() == lines.size(), "u_flow needs one array per line");
  FLAPSIM_CHECK(dt > 0 && p.delta > 0 && p.spacing > 0 && p.rho > 0 && p.nu > 0,
                "lifting-line parameters dt, delta, spacing, rho, nu must be > 0");
  FLAPSIM_CHECK(p.relaxation > 0 && p.relaxation <= 1, "relaxation must be in (0, 1]");
  FLAPSIM_CHECK(!p.separation_lag.enabled || p.separation_lag.chords > 0,
                "separation lag: chords (tau = a c / |V|) must be > 0");
  std::vector<std::size_t> off(lines.size() + 1, 0);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    Line& L = lines[l];
    FLAPSIM_CHECK(L.polar != nullptr, "line '" + L.name + "' has no polar");
    check_geometry(L.geometry, "lifting line '" + L.name + "'");
    FLAPSIM_CHECK(u_flow[l].size() == L.geometry.size(),
                  "u_flow must have one velocity per point of line '" + L.name + "'");
    off[l + 1] = off[l] + L.geometry.size();
    // Back edge of the swept sheet: the previous points moved with the fluid.
    BackEdge back;
    if (L.before.started) {
      for (std::size_t k = 0; k < L.before.geometry.size(); ++k)
        back.x.push_back(L.before.geometry[k].x +
                         dt * (p.convection ? *p.convection : L.before.u[k]));
      back.eta = arc_fraction(L.before.geometry);
      back.panel_eta = L.before.panel_eta;
      back.panel_gamma = L.before.panel_gamma;
    } else {  // first step: the line starts with Gamma = 0, from where the fluid was a dt ago
      for (std::size_t k = 0; k < L.geometry.size(); ++k)
        back.x.push_back(L.geometry[k].x +
                         dt * ((p.convection ? *p.convection : u_flow[l][k]) - L.geometry[k].v));
      back.eta = arc_fraction(L.geometry);
      back.panel_eta = front_nodes(L.geometry, p.spacing);
      back.panel_gamma.assign(back.panel_eta.size() - 1, 0.0);
    }
    L.sheet = build_sheet(L.geometry, back, p.spacing);
    // Initial guess: previous circulation at the same arc fraction.
    const std::vector<double> eta = arc_fraction(L.geometry);
    L.gamma.assign(L.geometry.size(), 0.0);
    if (L.before.started)
      for (std::size_t k = 0; k < eta.size(); ++k)
        L.gamma[k] = interp(back.eta, L.before.gamma, eta[k]);
    // Separation lag: f relaxed over dt at the previous points (S3), then carried to the new
    // points at the same arc fraction; a line starts attached (f = 1).
    L.attachment.assign(L.geometry.size(), p.separation_lag.enabled ? 1.0 : -1.0);
    if (p.separation_lag.enabled && L.before.started && !L.before.attachment.empty()) {
      std::vector<double> f(L.before.attachment.size());
      for (std::size_t k = 0; k < f.size(); ++k)
        f[k] = polar::relax_attachment(L.before.attachment[k], L.before.attachment_static[k], dt,
                                       L.before.tau[k]);
      for (std::size_t k = 0; k < eta.size(); ++k) L.attachment[k] = interp(back.eta, f, eta[k]);
    }
  }
  const std::size_t N = off.back();

  // Self-induced velocity u_self = uc + A gamma (all lines' bound + sheet elements, all points).
  std::vector<Vec3> xs(N);
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t k = 0; k < lines[l].geometry.size(); ++k)
      xs[off[l] + k] = lines[l].geometry[k].x;
  MatX A = MatX::Zero(3 * N, N);
  MatX uc = MatX::Zero(3, N);
  if (p.self_induction) {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t>(N); ++q) {
      for (std::size_t l = 0; l < lines.size(); ++l)
        for (const Element& e : lines[l].sheet.elements) {
          const Vec3 K = segment_velocity(e.a, e.b, xs[q], p.delta);
          uc.col(q) += e.strength.c0 * K;
          for (int i = 0; i < e.strength.n; ++i)
            A.block<3, 1>(3 * q, off[l] + e.strength.j[i]) += e.strength.w[i] * K;
        }
    }
  }

  VecX g(N), gkj(N);
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t k = 0; k < lines[l].geometry.size(); ++k) g[off[l] + k] = lines[l].gamma[k];
  if (N > 0 && fault::inject("circulation")) g[0] = std::nan("");  // tests (core/fault.hpp)
  auto velocity = [&](const VecX& gam, std::size_t l, std::size_t k) -> Vec3 {
    const std::size_t q = off[l] + k;
    return u_flow[l][k] + uc.col(q) + A.middleRows<3>(3 * q) * gam;
  };
  // Residual r(G) = Gamma_KJ(u(G)) - G. Newton: (I - D A) dG = r, D_k = dGamma_KJ/du at point k
  // (central differences of the section, step 1e-6 |V|), backtracking when |r| grows.
  auto evaluate = [&](const VecX& gam, VecX& out, double& res, double& scale) {
    res = 0;
    scale = 0;
    for (std::size_t l = 0; l < lines.size(); ++l)
      for (std::size_t k = 0; k < lines[l].geometry.size(); ++k) {
        const LinePoint& pt = lines[l].geometry[k];
        const Section s = section(pt, velocity(gam, l, k) - pt.v, *lines[l].polar, p.nu, false,
                                  lines[l].attachment[k]);
        out[off[l] + k] = s.gamma_kj;
        const double r = std::abs(s.gamma_kj - gam[off[l] + k]);
        // (std::max drops a NaN argument: test each point)
        if (!std::isfinite(r))
          throw RunError(-1, "lifting-line circulation",
                         "non-finite circulation at point " + std::to_string(k) + " of line " +
                             std::to_string(l));
        res = std::max(res, r);
        scale = std::max(scale, std::abs(s.gamma_kj));
      }
  };
  // Residual of point q's own equation with its circulation set to gq, the others held.
  auto point_residual = [&](const VecX& gam, std::size_t q, double gq) {
    std::size_t l = 0;
    while (off[l + 1] <= q) ++l;
    const std::size_t k = q - off[l];
    const LinePoint& pt = lines[l].geometry[k];
    const Vec3 u = velocity(gam, l, k) + A.block<3, 1>(3 * q, q) * (gq - gam[q]);
    return section(pt, u - pt.v, *lines[l].polar, p.nu, false, lines[l].attachment[k]).gamma_kj -
           gq;
  };
  // Sets gam[q] to the root of point_residual nearest to gam[q] (a sign change on a scan of
  // [-2 G, 2 G], G = the largest circulation, then bisection). False if there is none.
  auto point_root = [&](VecX& gam, std::size_t q, double gscale) {
    const double G = 2 * std::max({gscale, std::abs(gam[q]), 1e-12});
    constexpr int kScan = 256;
    double best_lo = 0, best_hi = 0, best_dist = 1e300;
    double x0 = -G, f0 = point_residual(gam, q, x0);
    for (int i = 1; i <= kScan; ++i) {
      const double x1 = -G + 2 * G * i / kScan, f1 = point_residual(gam, q, x1);
      if ((f0 <= 0) != (f1 <= 0)) {
        const double dist = std::max(0.0, std::max(x0 - gam[q], gam[q] - x1));
        if (dist < best_dist) best_dist = dist, best_lo = x0, best_hi = x1;
      }
      x0 = x1;
      f0 = f1;
    }
    if (best_dist == 1e300) return false;
    double flo = point_residual(gam, q, best_lo);
    for (int i = 0; i < 60 && best_hi - best_lo > 1e-14 * G; ++i) {
      const double xm = 0.5 * (best_lo + best_hi), fm = point_residual(gam, q, xm);
      if ((fm <= 0) == (flo <= 0))
        best_lo = xm, flo = fm;
      else
        best_hi = xm;
    }
    gam[q] = 0.5 * (best_lo + best_hi);
    return true;
  };
  StepReport rep;
  double res = 0, scale = 0;
  evaluate(g, gkj, res, scale);
  MatX J(N, N);
  for (int it = 1; it <= p.max_iterations; ++it) {
    rep.iterations = it;
    rep.residual = scale > 0 ? res / scale : 0.0;
    if (res <= p.tolerance * scale) {
      rep.converged = true;
      break;
    }
    // Jacobian of Gamma_KJ with respect to G: D_k (1x3) times rows 3k..3k+2 of A.
    for (std::size_t l = 0; l < lines.size(); ++l)
      for (std::size_t k = 0; k < lines[l].geometry.size(); ++k) {
        const LinePoint& pt = lines[l].geometry[k];
        const Vec3 V = velocity(g, l, k) - pt.v;
        const double e = 1e-6 * std::max(V.norm(), 1e-12);
        Eigen::RowVector3d D;
        for (int c = 0; c < 3; ++c) {
          Vec3 dv = Vec3::Zero();
          dv[c] = e;
          const double fk = lines[l].attachment[k];
          const double gp = section(pt, V + dv, *lines[l].polar, p.nu, false, fk).gamma_kj;
          const double gm = section(pt, V - dv, *lines[l].polar, p.nu, false, fk).gamma_kj;
          D[c] = (gp - gm) / (2 * e);
        }
        const std::size_t q = off[l] + k;
        J.row(q) = -D * A.middleRows<3>(3 * q);
        J(q, q) += 1.0;
      }
    const VecX r = gkj - g;
    const VecX dg = J.partialPivLu().solve(r);
    // Line search on the merit phi = |r|_2^2 (Armijo: the Newton direction decreases phi at the
    // rate -2 phi, accept a step t with phi(t) <= (1 - 1e-4 t) phi). The max-norm is not a merit
    // function: a step may lower it and raise the residual elsewhere, and Newton then cycles.
    const double phi = r.squaredNorm();
    double step = p.relaxation;
    VecX gn(N), fn(N);
    double rn = 0, sn = 0;
    bool accepted = false;
    for (int bt = 0; bt < 30; ++bt, step *= 0.5) {
      gn = g + step * dg;
      evaluate(gn, fn, rn, sn);
      if ((fn - gn).squaredNorm() <= (1 - 1e-4 * step) * phi) {
        accepted = true;
        break;
      }
    }
    // Stuck: no descent at all, or only by tiny steps (a local minimum of phi, at a fold of the
    // solution branch: at the stall front dC_L/dalpha < 0 turns the self-induced downwash into
    // a positive feedback, and the root followed from the previous step may disappear).
    // Then one nonlinear Jacobi sweep: every point whose equation is not satisfied moves to the
    // nearest root of its own equation with the others held at their current values (all at
    // once, so that mirror-symmetric wings stay symmetric); Newton goes on from there.
    if (!accepted || step < 1.0 / 64) {
      if (rep.fallbacks >= p.max_fallbacks) {
        if (!accepted) break;
      } else {
        if (accepted) g = gn;
        ++rep.fallbacks;
        VecX gj = g;
        for (std::size_t q = 0; q < N; ++q)
          if (std::abs(point_residual(g, q, g[q])) > p.tolerance * scale) {
            VecX t = g;
            if (point_root(t, q, scale)) gj[q] = t[q];
          }
        g = gj;
        evaluate(g, gkj, res, scale);
        continue;
      }
    }
    g = gn;
    gkj = fn;
    res = rn;
    scale = sn;
  }
  // The solution is the last Kutta-Joukowski evaluation (exact when there is no self-induction).
  if (rep.converged) g = gkj;

  for (std::size_t l = 0; l < lines.size(); ++l) {
    Line& L = lines[l];
    const std::size_t n = L.geometry.size();
    const std::vector<double> w = span_weights(L.geometry);
    LineResult& R = L.result;
    R = LineResult{};
    R.points.resize(n);
    double len = 0, gsum = 0;
    R.gamma_min = 1e300;
    R.gamma_max = -1e300;
    for (std::size_t k = 0; k < n; ++k) {
      const LinePoint& pt = L.geometry[k];
      PointResult& P = R.points[k];
      L.gamma[k] = g[off[l] + k];
      P.gamma = L.gamma[k];
      P.u = velocity(g, l, k);
      P.v_rel = P.u - pt.v;
      const Section s = section(pt, P.v_rel, *L.polar, p.nu, true, L.attachment[k]);
      if (L.attachment[k] >= 0) {
        P.attachment = L.attachment[k];
        P.attachment_static = s.re > 0 ? L.polar->split(s.alpha, s.re).f_st : 1.0;
        // A section at rest keeps its attachment.
        P.lag_time = s.vperp > 0 ? p.separation_lag.chords * pt.chord / s.vperp : 1e300;
      }
      P.alpha = s.alpha;
      P.re = s.re;
      P.cl = s.c.cl;
      P.cd = s.c.cd;
      P.cm = s.c.cm;
      P.extended = s.c.alpha_extended;
      R.polar_extended += P.extended ? 1 : 0;
      P.weight = w[k];
      const double q = 0.5 * p.rho * s.vperp * s.vperp;
      const Vec3 f = p.rho * P.v_rel.cross(P.gamma * pt.e_line) + q * pt.chord * P.cd * s.e_perp;
      P.force = w[k] * f;
      P.moment =
          p.section_moment ? Vec3(w[k] * q * pt.chord * pt.chord * P.cm * pt.e_line) : Vec3::Zero();
      R.force += P.force;
      R.moment += (pt.x - L.moment_point).cross(P.force) + P.moment;
      gsum += P.gamma * w[k];
      len += w[k];
      R.gamma_min = std::min(R.gamma_min, P.gamma);
      R.gamma_max = std::max(R.gamma_max, P.gamma);
    }
    R.gamma_mean = gsum / len;
  }
  return rep;
}

void shed_particles(const std::vector<Line>& lines, const LineParams& p,
                    std::vector<VortexParticle>& out) {
  for (const Line& L : lines) sheet_particles(L.sheet, L.gamma, false, p.particle_volume, out);
}

void bound_particles(const std::vector<Line>& lines, const LineParams& p,
                     std::vector<VortexParticle>& out) {
  for (const Line& L : lines) sheet_particles(L.sheet, L.gamma, true, p.particle_volume, out);
}

void end_step(std::vector<Line>& lines) {
  for (Line& L : lines) {
    L.before.started = true;
    L.before.geometry = L.geometry;
    L.before.gamma = L.gamma;
    L.before.u.resize(L.result.points.size());
    for (std::size_t k = 0; k < L.result.points.size(); ++k) L.before.u[k] = L.result.points[k].u;
    L.before.attachment.clear();
    L.before.attachment_static.clear();
    L.before.tau.clear();
    if (!L.attachment.empty() && L.attachment[0] >= 0)
      for (const PointResult& P : L.result.points) {
        L.before.attachment.push_back(P.attachment);
        L.before.attachment_static.push_back(P.attachment_static);
        L.before.tau.push_back(P.lag_time);
      }
    L.before.panel_eta = L.sheet.front_eta;
    L.before.panel_gamma.resize(L.sheet.front_gamma.size());
    for (std::size_t f = 0; f < L.sheet.front_gamma.size(); ++f)
      L.before.panel_gamma[f] = L.sheet.front_gamma[f](L.gamma);
  }
}

}  // namespace flapsim::liftingline
