// Recording observer of the VPM validation drivers (vpm_observer.hpp).
#include "flapsim/validation/vpm_observer.hpp"

#include <cmath>
#include <vector>

#include "flapsim/io/output.hpp"

namespace flapsim::validation {

using namespace flapsim::vpm;

StepObserver vpm_recorder(io::Output& out, io::Progress& progress, long field_interval,
                          long total_steps) {
  auto* csv = &out.timeseries(
      {"step", "t_s", "kinetic_energy_m5_s2", "enstrophy_m3_s2", "impulse_x_m4_s", "impulse_y_m4_s",
       "impulse_z_m4_s", "total_vorticity_m3_s", "max_vorticity_1_s", "max_div_vorticity_1_ms",
       "particles", "lcfl", "dropped_abs_m3_s", "cfl_violations"});
  progress.start("vpm", total_steps);
  return [csv, &out, &progress, field_interval](VpmSolver& s, const Diagnostics& d) {
    csv->row({double(d.step), d.t, d.kinetic_energy, d.enstrophy, d.linear_impulse[0],
              d.linear_impulse[1], d.linear_impulse[2], d.total_vorticity.norm(), d.max_vorticity,
              d.max_div_vorticity, double(d.particles), d.lcfl, d.dropped_abs,
              double(d.cfl_violations)});
    progress.update(d.step, d.t);
    if (field_interval <= 0 || d.step % field_interval != 0) return;
    const Grid& g = s.grid();
    io::ImageData img;
    for (int a = 0; a < 3; ++a) {
      img.origin[a] = g.origin[a];
      img.spacing[a] = g.h;
      img.points[a] = g.n[a];
    }
    const std::size_t N = g.size();
    io::DataArray w{"vorticity", 3, std::vector<double>(3 * N)},
        wm{"vorticity_magnitude", 1, std::vector<double>(N)},
        u{"velocity", 3, std::vector<double>(3 * N)}, q{"q_criterion", 1, {}};
    const VectorField& om = s.vorticity();
    const VectorField& uw = s.wake_velocity();
    const Vec3 uinf = s.options().u_inf;
    for (std::size_t i = 0; i < N; ++i) {
      double m2 = 0;
      for (int c = 0; c < 3; ++c) {
        w.values[3 * i + c] = om.c[c][i];
        u.values[3 * i + c] = uw.c[c][i] + uinf[c];
        m2 += om.c[c][i] * om.c[c][i];
      }
      wm.values[i] = std::sqrt(m2);
    }
    ScalarField qf;
    s.q_criterion(qf);
    q.values = qf.v;
    img.point_data = {w, wm, u, q};
    out.field("flow", d.step, d.t, img);
  };
}

}  // namespace flapsim::validation
