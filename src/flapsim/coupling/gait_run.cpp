#include "flapsim/coupling/gait_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/bird/power.hpp"
#include "flapsim/control/period_average.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/coupling/run_output.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/energy.hpp"
#include "flapsim/multibody/integrator.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::coupling {

namespace fb = flapsim::bird;
namespace mb = flapsim::multibody;

namespace {

std::vector<std::string> columns() {
  std::vector<std::string> cols{"t_s", "phase_deg"};
  for (int j = 0; j < fb::kWingJoints; ++j)
    cols.push_back(std::string("q_") + fb::wing_joint_name(j) + "_deg");
  for (int j = 0; j < fb::kWingJoints; ++j)
    cols.push_back(std::string("tau_") + fb::wing_joint_name(j) + "_Nm");
  for (const char* n : {"P_W", "P_right_W", "Pbar_W", "P_diss_W", "E_kin_J"}) cols.push_back(n);
  for (const char* pt : {"tip", "wrist"})
    for (const char* ax : {"x", "y", "z"}) cols.push_back(std::string(pt) + "_" + ax + "_m");
  for (const char* n : {"body_x_m", "body_z_m", "body_pitch_deg"}) cols.push_back(n);
  return cols;
}

nlohmann::json point_json(const Vec3& x) { return {x.x(), x.y(), x.z()}; }

nlohmann::json snapshot(const fb::Bird& b, const mb::Data& d, double t) {
  nlohmann::json sn;
  sn["t"] = t;
  sn["shoulder"] = point_json(fb::shoulder_position(b, d, 0));
  sn["bones"] = {point_json(fb::shoulder_position(b, d, 0)),
                 point_json(fb::elbow_position(b, d, 0)), point_json(fb::wrist_position(b, d, 0)),
                 point_json(fb::hand_tip_position(b, d, 0))};
  nlohmann::json fr = nlohmann::json::array(), ft = nlohmann::json::array();
  if (b.feathers)
    for (int k = 0; k < fb::kFeathers; ++k) {
      fr.push_back(point_json(fb::feather_root(b, d, 0, k)));
      ft.push_back(point_json(fb::feather_tip(b, d, 0, k)));
    }
  sn["feather_roots"] = fr;
  sn["feather_tips"] = ft;
  return sn;
}

}  // namespace

GaitRunResult run_gait(const GaitRunSpec& spec, io::Output& out, io::Progress& progress) {
  const fb::Bird b = fb::build_bird(spec.bird);
  const mb::Model& m = b.model;
  const fb::Gait gait(spec.gait, spec.relations, spec.blend_time);
  const mb::PrescribedMotion motion = fb::gait_motion(b, gait, gait);
  const double T = 1.0 / spec.gait.f;
  const int spp = spec.steps_per_period;
  const double dt = T / spp;
  const long nsteps = static_cast<long>(spec.periods) * spp;

  mb::State s(m);
  for (int k = 0; k < 6; ++k) s.q[b.body_coord[k]] = spec.bird.body_lock[k];  // free: start
  VecX qdd = VecX::Zero(m.nq);
  motion(0.0, s.q, s.qd, qdd);
  GaitRunResult res;
  res.coordinates = m.nq;
  res.feather_settle_rate = fb::settle_feathers(b, s);
  mb::Integrator integ(m);
  mb::Loads loads(m);
  mb::Data d(m);
  io::CsvWriter& csv = out.timeseries(columns());

  control::PeriodAverage power(T);  // eq. 7 of (joint power, feather dissipation)
  nlohmann::json snaps = nlohmann::json::array();
  const long snap_every = std::max<long>(1, spp / std::max(1, spec.snapshots));
  progress.start("ibis-gait", nsteps);
  for (long i = 0; i <= nsteps; ++i) {
    if (i > 0) integ.step_rk4(m, motion, loads, dt, s, d);
    integ.evaluate(m, motion, loads, s, d);  // exact torques and rates at the new state
    const double P = fb::mechanical_power(b, s.q, s.qd, d.tau);
    const auto Pj = fb::joint_power(b, s.q, s.qd, d.tau);
    double P_right = 0;
    for (double x : Pj[0]) P_right += x;
    const double P_diss = fb::feather_dissipation(b, d.rate);
    mb::forward_kinematics(m, s.q, s.qd, d);
    const double Ek = mb::kinetic_energy(m, d);
    VecX pw(2);
    pw << P, P_diss;
    power.push(s.t, pw);
    const Vec3 sh = fb::shoulder_position(b, d, 0);
    const Vec3 tip = fb::wingtip_position(b, d, 0) - sh, wr = fb::wrist_position(b, d, 0) - sh;
    double phi, phid, phidd;
    gait.phase(s.t, phi, phid, phidd);
    std::vector<double> row{s.t, std::fmod(phi, 2 * kPi) * kRadToDeg};
    for (int j = 0; j < fb::kWingJoints; ++j) row.push_back(s.q[b.wing[0].coord[j]] * kRadToDeg);
    for (int j = 0; j < fb::kWingJoints; ++j) row.push_back(d.tau[b.wing[0].coord[j]]);
    row.insert(row.end(), {P, P_right, power.full() ? power.mean()[0] : NAN, P_diss, Ek});
    row.insert(row.end(), {tip.x(), tip.y(), tip.z(), wr.x(), wr.y(), wr.z()});
    row.insert(row.end(), {s.q[b.body_coord[fb::kBodyX]], s.q[b.body_coord[fb::kBodyZ]],
                           s.q[b.body_coord[fb::kBodyPitch]] * kRadToDeg});
    csv.row(row);
    if (!std::isfinite(P)) throw RunError(i, "joint power", "non-finite joint torque");
    const bool last_period = i >= nsteps - spp;
    if (last_period)
      for (int j = 0; j < fb::kWingJoints; ++j)
        res.tau_max_Nm[j] = std::max(res.tau_max_Nm[j], std::abs(d.tau[b.wing[0].coord[j]]));
    if (i == nsteps) {
      const VecX mean = power.mean();
      res.P_mean_W = mean[0];
      res.P_dissipated_W = mean[1];
    }
    if (last_period && i < nsteps && (i - (nsteps - spp)) % snap_every == 0)
      snaps.push_back(snapshot(b, d, s.t));
    if (spec.vtk_every > 0 && i % spec.vtk_every == 0) {
      out.poly("skeleton", i, s.t, skeleton_poly(b, d));
      if (b.feathers) out.poly("feathers", i, s.t, feathers_poly(b, d));
    }
    progress.update(i, s.t);
  }
  progress.finish();
  write_wing_snapshots(out, snaps);
  return res;
}

}  // namespace flapsim::coupling
