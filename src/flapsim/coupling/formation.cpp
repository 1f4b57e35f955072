#include "flapsim/coupling/formation.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/bird/bird.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::coupling {

double spatial_phase(double dx_m, double f_hz, double U0_m_s) {
  return 2 * kPi * f_hz * dx_m / U0_m_s;
}

CouplingOptions placed(const CouplingOptions& model, const FormationBird& b) {
  CouplingOptions o = model;
  for (int a = 0; a < 3; ++a) o.bird.body_lock[bird::kBodyX + a] += b.offset_D[a];
  for (double& phi0 : o.relations.phase) phi0 -= b.phase;
  return o;
}

Domain holding_birds(const Domain& d, const std::vector<Vec3>& offsets_D) {
  Domain out = d;
  double ahead = 0, behind = 0, y = 0, z = 0;  // m, beyond the one bird's place
  for (const Vec3& p : offsets_D) {
    ahead = std::max(ahead, p.x());
    behind = std::max(behind, -p.x());
    y = std::max(y, std::abs(p.y()));
    z = std::max(z, std::abs(p.z()));
  }
  out.front += ahead;
  out.bird_behind += behind;
  out.half_width += y;
  out.half_height += z;
  return out;
}

void add_line_sample(const CoupledBird& bird, FormationRecord& rec) {
  const auto& lines = bird.lines();
  const auto& u = bird.flow_sample();
  const auto& uo = bird.other_bound_sample();
  if (rec.x.empty()) {
    rec.x.resize(lines.size()), rec.u.resize(lines.size()), rec.u_other_bound.resize(lines.size());
    rec.samples.assign(lines.size(), 0);
    for (std::size_t s = 0; s < lines.size(); ++s) {
      const std::size_t n = lines[s].geometry.size();
      rec.x[s].assign(n, Vec3::Zero());
      rec.u[s].assign(n, Vec3::Zero());
      rec.u_other_bound[s].assign(n, Vec3::Zero());
    }
  }
  for (std::size_t s = 0; s < lines.size(); ++s) {
    const std::size_t n = lines[s].geometry.size();
    if (n != rec.x[s].size() || u[s].size() != n || uo[s].size() != n) continue;
    for (std::size_t k = 0; k < n; ++k) {
      rec.x[s][k] += lines[s].geometry[k].x;
      rec.u[s][k] += u[s][k];
      rec.u_other_bound[s][k] += uo[s][k];
    }
    ++rec.samples[s];
  }
}

void finish_line_sample(FormationRecord& rec) {
  for (std::size_t s = 0; s < rec.x.size(); ++s) {
    const double w = rec.samples[s] > 0 ? 1.0 / double(rec.samples[s]) : 0.0;
    for (auto* v : {&rec.x[s], &rec.u[s], &rec.u_other_bound[s]})
      for (Vec3& e : *v) e *= w;
  }
}

}  // namespace flapsim::coupling
