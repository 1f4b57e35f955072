#include "flapsim/coupling/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "flapsim/core/error.hpp"

#include "flapsim/liftingline/line.hpp"

namespace flapsim::coupling {

namespace fb = flapsim::bird;

std::vector<std::string> timeseries_columns(bool with_cv) {
  std::vector<std::string> cols{"t_s",       "t_over_T",  "FX_N",       "FY_N",
                                "FZ_N",      "MY_cog_Nm", "FX_right_N", "FZ_right_N",
                                "FX_left_N", "FZ_left_N", "drag_body_N"};
  for (const char* sd : {"right", "left"})
    for (int j = 0; j < fb::kWingJoints; ++j)
      cols.push_back(std::string("tau_") + sd + "_" + fb::wing_joint_name(j) + "_Nm");
  for (const char* n :
       {"P_right_W", "P_left_W", "P_W", "P_aero_W", "newton_iterations", "newton_residual",
        "converged", "extraction_iterations", "extraction_attempts", "extraction_fallbacks",
        "extraction_baseline_switches", "particles", "lcfl", "P_dampers_W", "x_cg_m", "z_cg_m",
        "vx_cg_m_s", "vz_cg_m_s", "pitch_deg"})
    cols.push_back(n);
  if (with_cv)
    for (const char* n : {"FX_cv_N", "FY_cv_N", "FZ_cv_N", "FX_cv_long_N", "FZ_cv_long_N",
                          "FX_profile_N", "FY_profile_N", "FZ_profile_N"})
      cols.push_back(n);
  return cols;
}

std::vector<double> timeseries_row(const StepReport& r, double t_over_T, double lcfl) {
  std::vector<double> row{r.t,
                          t_over_T,
                          r.force_line.x(),
                          r.force_line.y(),
                          r.force_line.z(),
                          r.moment_cog.y(),
                          r.force_wing[0].x(),
                          r.force_wing[0].z(),
                          r.force_wing[1].x(),
                          r.force_wing[1].z(),
                          r.drag_body.norm()};
  for (int sd = 0; sd < 2; ++sd)
    for (int j = 0; j < fb::kWingJoints; ++j) row.push_back(r.tau[sd][j]);
  row.insert(row.end(),
             {r.power_wing[0], r.power_wing[1], r.power, r.power_aero, double(r.newton_iterations),
              r.newton_residual, r.converged ? 1.0 : 0.0, double(r.extraction_iterations),
              double(r.extraction_attempts), double(r.extraction_fallbacks),
              double(r.extraction_baseline_switches), double(r.particles), lcfl, r.power_dampers,
              r.x_cg.x(), r.x_cg.z(), r.v_cg.x(), r.v_cg.z(), r.pitch * kRadToDeg});
  return row;
}

void append_cv_columns(std::vector<double>& row, const Vec3& F, const Vec3& F2, const Vec3& D) {
  row.insert(row.end(), {F.x(), F.y(), F.z(), F2.x(), F2.z(), D.x(), D.y(), D.z()});
}

std::vector<std::string> line_point_columns() {
  return {"t_over_T",
          "side",
          "k_root_to_tip",
          "eta_root_to_tip",
          "x_m",
          "y_m",
          "z_m",
          "chord_m",
          "twist_deg",
          "alpha_deg",
          "alpha_qs_deg",
          "alpha_geo_deg",
          "re",
          "cl",
          "cd",
          "cm",
          "extended",
          "attachment",
          "attachment_static",
          "weight_m",
          "Fx_N",
          "Fy_N",
          "Fz_N",
          "vx_m_s",
          "vy_m_s",
          "vz_m_s",
          "P_aero_W"};
}

namespace {
/// Angle of attack (rad) of a relative velocity at a line point, as liftingline measures it.
double section_alpha(const liftingline::LinePoint& q, const Vec3& vrel) {
  const Vec3 vp = vrel - vrel.dot(q.e_line) * q.e_line;
  return std::atan2(vp.dot(q.e_up), vp.dot(q.e_chord));
}
nlohmann::json pt(const Vec3& x) { return {x.x(), x.y(), x.z()}; }
}  // namespace

// alpha_qs: from the kinematics alone (free stream minus the point's velocity, no induced
// velocity); alpha_geo: the geometric incidence (free stream only).
void write_line_points(const CoupledBird& c, double tT, io::CsvWriter& csv) {
  const Vec3 u_inf(-c.options().U0, 0, 0);
  for (int side = 0; side < 2; ++side) {
    const auto& L = c.lines()[side];
    const std::size_t n = L.geometry.size();
    const std::vector<double> eta = liftingline::arc_fraction(L.geometry);
    for (std::size_t k = 0; k < n; ++k) {  // k: root to tip
      const std::size_t j = solver_index(k, n, side);
      const auto& q = L.geometry[j];
      const auto& r = L.result.points[j];
      const double twist =
          c.extracted()[side].points.size() == n ? c.extracted()[side].points[k].twist : 0.0;
      csv.row({tT,
               double(side),
               double(k),
               side == 0 ? eta[j] : 1.0 - eta[j],
               q.x.x(),
               q.x.y(),
               q.x.z(),
               q.chord,
               twist * kRadToDeg,
               r.alpha * kRadToDeg,
               section_alpha(q, u_inf - q.v) * kRadToDeg,
               section_alpha(q, u_inf) * kRadToDeg,
               r.re,
               r.cl,
               r.cd,
               r.cm,
               r.extended ? 1.0 : 0.0,
               r.attachment,
               r.attachment_static,
               r.weight,
               r.force.x(),
               r.force.y(),
               r.force.z(),
               q.v.x(),
               q.v.y(),
               q.v.z(),
               -r.force.dot(q.v)});
    }
  }
}

io::PolyData lines_poly(const CoupledBird& c) {
  io::PolyData p;
  io::DataArray g{"gamma_m2_s", 1, {}}, a{"alpha_deg", 1, {}}, cl{"CL", 1, {}},
      ch{"chord_m", 1, {}}, f{"force_N", 3, {}}, cd{"chord_dir", 3, {}}, at{"attachment", 1, {}};
  for (const auto& L : c.lines()) {
    std::vector<std::int64_t> idx;
    for (std::size_t k = 0; k < L.geometry.size(); ++k) {
      const auto& q = L.geometry[k];
      const auto& r = L.result.points[k];
      idx.push_back(static_cast<std::int64_t>(p.points.size()));
      p.points.push_back({q.x.x(), q.x.y(), q.x.z()});
      g.values.push_back(r.gamma);
      a.values.push_back(r.alpha * kRadToDeg);
      cl.values.push_back(r.cl);
      at.values.push_back(r.attachment);
      ch.values.push_back(q.chord);
      f.values.insert(f.values.end(), {r.force.x(), r.force.y(), r.force.z()});
      cd.values.insert(cd.values.end(), {q.e_chord.x(), q.e_chord.y(), q.e_chord.z()});
    }
    p.lines.push_back(idx);
  }
  p.point_data = {g, a, cl, at, ch, f, cd};
  return p;
}

io::PolyData skeleton_poly(const fb::Bird& b, const multibody::Data& d) {
  io::PolyData poly;
  auto add = [&](const Vec3& x) {
    poly.points.push_back({x.x(), x.y(), x.z()});
    return static_cast<std::int64_t>(poly.points.size() - 1);
  };
  const std::int64_t c = add(d.p_I[b.body]);
  for (int side = 0; side < 2; ++side)
    poly.lines.push_back({c, add(fb::shoulder_position(b, d, side)),
                          add(fb::elbow_position(b, d, side)), add(fb::wrist_position(b, d, side)),
                          add(fb::hand_tip_position(b, d, side))});
  return poly;
}

io::PolyData feathers_poly(const fb::Bird& b, const multibody::Data& d) {
  io::PolyData poly;
  io::DataArray id{"feather", 1, {}};
  for (int side = 0; side < 2; ++side) {
    std::vector<std::int64_t> edge;
    for (int k = fb::kFeathers - 1; k >= 0; --k) {
      const Vec3 r = fb::feather_root(b, d, side, k), t = fb::feather_tip(b, d, side, k);
      const auto n = static_cast<std::int64_t>(poly.points.size());
      poly.points.push_back({r.x(), r.y(), r.z()});
      poly.points.push_back({t.x(), t.y(), t.z()});
      id.values.push_back(k);
      id.values.push_back(k);
      poly.lines.push_back({n, n + 1});
      edge.push_back(n + 1);
    }
    poly.lines.push_back(edge);  // trailing edge through the tips, root to tip
  }
  poly.point_data.push_back(id);
  return poly;
}

io::ImageData wake_image(const vpm::Grid& g, const vpm::VectorField& om,
                         const vpm::VectorField* u) {
  io::ImageData img;
  for (int a = 0; a < 3; ++a) {
    img.origin[a] = g.origin[a];
    img.spacing[a] = g.h;
    img.points[a] = g.n[a];
  }
  const std::size_t N = g.size();
  io::DataArray w{"vorticity", 3, std::vector<double>(3 * N)},
      wm{"vorticity_magnitude", 1, std::vector<double>(N)};
  for (std::size_t i = 0; i < N; ++i) {
    double m2 = 0;
    for (int c = 0; c < 3; ++c) {
      w.values[3 * i + c] = om.c[c][i];
      m2 += om.c[c][i] * om.c[c][i];
    }
    wm.values[i] = std::sqrt(m2);
  }
  img.point_data = {w, wm};
  if (u) {
    io::DataArray v{"velocity", 3, std::vector<double>(3 * N)};
    for (std::size_t i = 0; i < N; ++i)
      for (int c = 0; c < 3; ++c) v.values[3 * i + c] = u->c[c][i];
    img.point_data.push_back(std::move(v));
  }
  return img;
}

void write_projection(const vpm::Grid& g, const vpm::VectorField& real,
                      const vpm::VectorField& frozen, int along, io::CsvWriter& csv) {
  const int other = along == 2 ? 1 : 2;
  auto mag = [](const vpm::VectorField& f, std::size_t q) {
    return std::sqrt(f.c[0][q] * f.c[0][q] + f.c[1][q] * f.c[1][q] + f.c[2][q] * f.c[2][q]);
  };
  for (int b = 0; b < g.n[other]; ++b)
    for (int i = 0; i < g.n[0]; ++i) {
      double mr = 0, mf = 0;
      for (int c = 0; c < g.n[along]; ++c) {
        const std::size_t q = along == 2 ? g.index(i, b, c) : g.index(i, c, b);
        mr = std::max(mr, mag(real, q));
        mf = std::max(mf, mag(frozen, q));
      }
      csv.row({g.origin[0] + i * g.h, g.origin[other] + b * g.h, mr, mf});
    }
}

void write_wing_snapshots(io::Output& out, const nlohmann::json& snapshots) {
  nlohmann::json j;
  j["frame"] = "inertial I (X forward, Y right wing, Z down), m; right wing";
  j["feather_names"] = {"p3", "p2", "p1", "s1", "s2", "s3", "s4"};
  j["snapshots"] = snapshots;
  std::ofstream f(out.path("wing_snapshots.json"));
  f << j.dump(1);
  if (!f) throw RunError(-1, "I/O", "cannot write wing_snapshots.json");
}

nlohmann::json wing_snapshot(const CoupledBird& c, double t_over_T) {
  const fb::Bird& b = c.bird();
  const multibody::Data& d = c.data_at_lines();
  nlohmann::json s;
  s["bones"] = {pt(fb::shoulder_position(b, d, 0)), pt(fb::elbow_position(b, d, 0)),
                pt(fb::wrist_position(b, d, 0)), pt(fb::hand_tip_position(b, d, 0))};
  nlohmann::json fr = nlohmann::json::array(), ft = nlohmann::json::array();
  for (int k = 0; k < fb::kFeathers; ++k) {
    fr.push_back(pt(fb::feather_root(b, d, 0, k)));
    ft.push_back(pt(fb::feather_tip(b, d, 0, k)));
  }
  s["feather_roots"] = fr;
  s["feather_tips"] = ft;
  nlohmann::json lp = nlohmann::json::array(), le = nlohmann::json::array(),
                 te = nlohmann::json::array(), gam = nlohmann::json::array();
  const auto& L = c.extracted()[0];
  for (std::size_t k = 0; k < L.points.size(); ++k) {
    lp.push_back(pt(L.points[k].position));
    le.push_back(pt(L.points[k].leading));
    te.push_back(pt(L.points[k].trailing));
    gam.push_back(c.lines()[0].result.points[k].gamma);
  }
  s["line"] = lp;
  s["section_leading"] = le;
  s["section_trailing"] = te;
  s["gamma_m2_s"] = gam;
  s["t_over_T"] = t_over_T;
  return s;
}

}  // namespace flapsim::coupling
