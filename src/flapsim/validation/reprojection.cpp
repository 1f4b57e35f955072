// Reprojection run (reprojection.hpp).
#include "flapsim/validation/reprojection.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/vpm/solver.hpp"

namespace flapsim::validation {

using namespace flapsim::vpm;

PollutedRing polluted_ring(int n) {
  PollutedRing c;
  VpmOptions& o = c.options;
  o.grid.n = {n, n, n};
  o.grid.h = 3.2 / n;
  o.grid.origin = Vec3(-1.6, -1.6, -1.6);
  o.drop_threshold = 0.0;  // keep every node: the case is about the projection itself
  c.spec.R = 1.0;
  c.spec.a = 0.25;
  c.ring = gaussian_ring(o.grid, c.spec);
  // Pollution grad f, f = A exp(-|x - x0|^2 / b^2): curl-free, strongly divergent.
  c.polluted = c.ring;
  const Vec3 x0(0.3, -0.2, 0.1);
  const double b = 0.3, A = 0.25 * 5.09 * b;  // |grad f| peaks at 0.21 max|omega_ring|
  const Grid& g = o.grid;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 d = g.node(i, j, k) - x0;
        const Vec3 gf = -2.0 * A / (b * b) * std::exp(-d.squaredNorm() / (b * b)) * d;
        for (int q = 0; q < 3; ++q) c.polluted.c[q][g.index(i, j, k)] += gf[q];
      }
  return c;
}

ReprojectionResult run_reprojection(const ReprojectionCase& c) {
  PollutedRing p = polluted_ring(c.n);
  p.options.reprojection = c.method;
  auto max_diff = [](const VectorField& x, const VectorField& y) {
    double m = 0;
    for (int q = 0; q < 3; ++q)
      for (std::size_t i = 0; i < x.c[q].size(); ++i)
        m = std::max(m, std::fabs(x.c[q][i] - y.c[q][i]));
    return m;
  };
  const Grid& g = p.options.grid;
  VpmSolver s(p.options);
  s.add_vorticity_field(p.polluted);
  ReprojectionResult r;
  const double wring = lamb_oseen_omega(p.spec.gamma, p.spec.a, 0.0);  // Gamma/(pi a^2): ring peak
  {
    const Diagnostics& d = s.diagnostics();
    r.div_before = d.max_div_vorticity / (d.max_vorticity / g.h);
  }
  r.pollution = max_diff(s.vorticity(), p.ring) / wring;
  s.reproject_now();
  {
    const Diagnostics& d = s.diagnostics();
    r.div_after = d.max_div_vorticity / (d.max_vorticity / g.h);
  }
  r.residual = max_diff(s.vorticity(), p.ring) / wring;
  r.passed = r.div_after < c.div_tolerance && r.residual < c.residual_tolerance * r.pollution;
  return r;
}

}  // namespace flapsim::validation
