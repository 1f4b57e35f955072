// Convergence studies of the Poisson solver (poisson_convergence.hpp).
#include "flapsim/validation/poisson_convergence.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::validation {

using namespace flapsim::vpm;

const char* to_string(StudyField f) {
  switch (f) {
    case StudyField::BumpBlob:
      return "bump-blob";
    case StudyField::SphereVortex:
      return "sphere-vortex";
    case StudyField::Column:
      return "column";
    case StudyField::PerturbedColumn:
      return "perturbed-column";
  }
  return "?";
}

double required_order(GreenKernel k) {
  switch (k) {
    case GreenKernel::Hej2:
      return 1.9;
    case GreenKernel::Hej4:
      return 3.8;
    case GreenKernel::Hej6:
      return 5.5;
    case GreenKernel::Hej8:
      return 7.0;
  }
  return 0.0;
}

bool reaches_required_order(const Study& s) {
  const bool blob = s.field == StudyField::BumpBlob || s.field == StudyField::SphereVortex;
  const double need = required_order(s.kernel);
  return s.order_u_l2 >= need && (!blob || s.order_psi_l2 >= need);
}

namespace {
// Solves the field at resolution n with each kernel (the fields are sampled once).
std::vector<StudyPoint> solve_at(StudyField field, const std::vector<GreenKernel>& kernels, int n,
                                 FftPlanner planner) {
  const bool column = field == StudyField::Column || field == StudyField::PerturbedColumn;
  Grid g;
  g.h = 2.0 / n;
  g.n = {n, n, column ? n / 2 : n};
  g.origin = Vec3(-1.0 + 0.5 * g.h, -1.0 + 0.5 * g.h, column ? 0.0 : -1.0 + 0.5 * g.h);
  VectorField w, uref, psiref;
  VectorField u = make_vector_field(g), psi = make_vector_field(g);
  if (column) {
    PerturbedColumn c;
    c.Lz = 1.0;
    c.sharpness = 2.0;
    if (field == StudyField::Column) c.amp = 0.0;
    sample(
        g, [&](const Vec3& x) { return c.omega(x); }, w);
    sample(
        g, [&](const Vec3& x) { return c.velocity(x); }, uref);
  } else if (field == StudyField::BumpBlob) {
    BumpBlob b;
    sample(
        g, [&](const Vec3& x) { return b.omega(x); }, w);
    sample(
        g, [&](const Vec3& x) { return b.velocity(x); }, uref);
    sample(
        g, [&](const Vec3& x) { return b.psi(x); }, psiref);
  } else {
    SphereVortex s;
    s.axis = Vec3(1.0, 2.0, 3.0).normalized();
    sample(
        g, [&](const Vec3& x) { return s.omega(x); }, w);
    sample(
        g, [&](const Vec3& x) { return s.velocity(x); }, uref);
    sample(
        g, [&](const Vec3& x) { return s.psi(x); }, psiref);
  }
  std::vector<StudyPoint> out;
  for (GreenKernel kernel : kernels) {
    PoissonOptions o;
    o.kernel = kernel;
    o.planner = planner;
    if (column) o.bc[2] = Boundary::Periodic;
    PoissonSolver solver(g, o);
    StudyPoint pt;
    pt.n = n;
    solver.velocity(w, u);
    pt.u = field_error(u, uref);
    if (!column) {
      solver.streamfunction(w, psi);
      pt.psi = field_error(psi, psiref);
    }
    out.push_back(pt);
  }
  return out;
}
}  // namespace

std::vector<Study> convergence_studies(StudyField field, const std::vector<GreenKernel>& kernels,
                                       const std::vector<int>& ns, FftPlanner planner) {
  FLAPSIM_CHECK(!ns.empty() && !kernels.empty(), "convergence_studies: no resolutions or kernels");
  std::vector<Study> studies(kernels.size());
  for (std::size_t i = 0; i < kernels.size(); ++i) {
    studies[i].field = field;
    studies[i].kernel = kernels[i];
  }
  for (int n : ns) {
    const auto pts = solve_at(field, kernels, n, planner);
    for (std::size_t i = 0; i < kernels.size(); ++i) studies[i].points.push_back(pts[i]);
  }
  for (Study& s : studies) {
    if (s.points.size() < 2) continue;
    const StudyPoint& a = s.points[s.points.size() - 2];
    const StudyPoint& b = s.points.back();
    FLAPSIM_CHECK(b.n == 2 * a.n, "convergence_studies: resolutions must double");
    s.order_u_l2 = std::log2(a.u.l2_rel / b.u.l2_rel);
    s.order_u_max = std::log2(a.u.max_rel / b.u.max_rel);
    if (b.psi.l2_rel > 0.0) s.order_psi_l2 = std::log2(a.psi.l2_rel / b.psi.l2_rel);
  }
  return studies;
}

Study convergence_study(StudyField field, GreenKernel kernel, const std::vector<int>& ns,
                        FftPlanner planner) {
  return convergence_studies(field, {kernel}, ns, planner).front();
}

}  // namespace flapsim::validation
