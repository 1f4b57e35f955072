#include "flapsim/liftingline/prescribed_wake.hpp"

#include "flapsim/core/error.hpp"
#include "flapsim/liftingline/biot_savart.hpp"

namespace flapsim::liftingline {

PrescribedWake::PrescribedWake(const Vec3& u_inf, double sigma) : u_inf_(u_inf), sigma_(sigma) {
  FLAPSIM_CHECK(sigma > 0, "prescribed wake: sigma must be > 0");
}

void PrescribedWake::add(const std::vector<VortexParticle>& particles) {
  p_.insert(p_.end(), particles.begin(), particles.end());
}

void PrescribedWake::advance(double dt) {
  for (VortexParticle& q : p_) q.x += dt * u_inf_;
}

Vec3 PrescribedWake::velocity(const Vec3& x) const {
  Vec3 u = u_inf_;
  for (const VortexParticle& q : p_) u += particle_velocity(q.x, q.alpha, x, sigma_);
  return u;
}

std::vector<Vec3> PrescribedWake::velocities(const LineGeometry& g) const {
  std::vector<Vec3> u(g.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(g.size()); ++k)
    u[k] = velocity(g[k].x);
  return u;
}

Vec3 PrescribedWake::total_vorticity() const {
  Vec3 s = Vec3::Zero();
  for (const VortexParticle& q : p_) s += q.alpha;
  return s;
}

StepReport prescribed_wake_step(std::vector<Line>& lines, PrescribedWake& wake, const LineParams& p,
                                double dt) {
  std::vector<std::vector<Vec3>> u(lines.size());
  for (std::size_t l = 0; l < lines.size(); ++l) u[l] = wake.velocities(lines[l].geometry);
  const StepReport rep = solve_step(lines, u, p, dt);
  std::vector<VortexParticle> shed;
  shed_particles(lines, p, shed);
  wake.add(shed);
  end_step(lines);
  wake.advance(dt);
  return rep;
}

}  // namespace flapsim::liftingline
