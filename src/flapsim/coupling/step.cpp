#include "flapsim/coupling/step.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "flapsim/core/error.hpp"
#include "flapsim/core/fault.hpp"
#include "flapsim/liftingline/biot_savart.hpp"
#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::coupling {

namespace fb = flapsim::bird;
namespace mb = flapsim::multibody;
namespace geo = flapsim::geometry;
namespace ll = flapsim::liftingline;

namespace {

using Clock = std::chrono::steady_clock;

/// Adds the time since t0 to acc and restarts t0.
void lap(Clock::time_point& t0, double& acc) {
  const auto t1 = Clock::now();
  acc += std::chrono::duration<double>(t1 - t0).count();
  t0 = t1;
}

fb::BirdSpec checked_spec(const CouplingOptions& o) {
  if (!o.bird.feathers) throw InputError("coupling", "the coupled bird needs its feathers");
  if (!(o.dt > 0)) throw InputError("coupling", "the flow step dt must be positive");
  if (o.mb_substeps < 1) throw InputError("coupling", "mb_substeps must be >= 1");
  if (!o.polar) throw InputError("coupling", "no polar given");
  return o.bird;
}

vpm::VpmOptions flow_options(const CouplingOptions& o) {
  vpm::VpmOptions v = o.vpm;
  v.u_inf = Vec3(-o.U0, 0, 0);
  v.nu = o.nu;
  return v;
}

}  // namespace

CoupledBird::CoupledBird(const CouplingOptions& o)
    : CoupledBird(o, std::make_shared<vpm::VpmSolver>(flow_options(o))) {}

CoupledBird::CoupledBird(const CouplingOptions& o, std::shared_ptr<vpm::VpmSolver> flow)
    : o_(o),
      bird_(fb::build_bird(checked_spec(o))),
      gait_(o.gait, o.relations, o.gait_blend_time, -1.0),
      s_(bird_.model),
      integ_(bird_.model),
      d_(bird_.model),
      d_lines_(bird_.model),
      loads_(bird_.model),
      drag_{o.bird.anatomy.body_drag_coefficient, o.bird.anatomy.body_frontal_area},
      qdd_(VecX::Zero(bird_.model.nq)),
      u_flow_(2),
      u_other_(2) {
  FLAPSIM_CHECK(flow != nullptr, "CoupledBird: no flow");
  o_.line.rho = o.rho;
  o_.line.nu = o.nu;
  // The one grid spacing: the lines shed and spread their vorticity at the flow's resolution.
  const double h = o_.vpm.grid.h;
  o_.line.spacing = h;
  o_.line.delta = o_.vpm.eps_over_h * h;
  o_.line.particle_volume = h * h * h;
  body_.role = o.bird.body_role;
  body_q0_ = o.bird.body_lock;
  // The gait drives the wings; body coordinates switched to Prescribed fly straight.
  motion_ = [this, gait = fb::gait_motion(bird_, gait_, gait_)](double t, VecX& q, VecX& qd,
                                                                VecX& qdd) {
    gait(t, q, qd, qdd);
    body_prescribed(t, q, qd, qdd);
  };
  const mb::Model& m = bird_.model;
  motion_(0.0, s_.q, s_.qd, qdd_);
  fb::settle_feathers(bird_, s_);
  flow_ = std::move(flow);
  lines_.resize(2);
  for (int side = 0; side < 2; ++side) {
    lines_[side].name = side == 0 ? "right" : "left";
    lines_[side].polar = o_.polar;
  }
  // The line one step before the start (the gait at -dt, feathers as settled at 0), so that the
  // first step's velocities are those of the gait.
  mb::State sp = s_;
  motion_(-o_.dt, sp.q, sp.qd, qdd_);
  sp.t = -o_.dt;
  mb::forward_kinematics(m, sp.q, sp.qd, d_);
  for (int side = 0; side < 2; ++side) {
    ExtractionStats es;
    prev_[side] = extract_wing_line(bird_, d_, sp.q, side, o_.line_points, nullptr, &es);
    if (es.tangent_baseline >= 0) baseline_[side] = es.tangent_baseline;
    contour_prev_[side] = geo::build_wing_contour(wing_points(bird_, d_, side));
  }
  mb::forward_kinematics(m, s_.q, s_.qd, d_lines_);  // the state at t = 0
  cog0_ = cog();
}

CoupledBird::~CoupledBird() = default;

void CoupledBird::body_prescribed(double t, VecX& q, VecX& qd, VecX& qdd) const {
  for (int i = 0; i < 6; ++i)
    if (body_.role[i] == mb::Role::Prescribed) {
      const int c = bird_.body_coord[i];
      q[c] = body_q0_[i] + body_.rate[i] * (t - body_t0_);
      qd[c] = body_.rate[i];
      qdd[c] = 0.0;
    }
}

void CoupledBird::set_body_motion(const BodyMotion& motion) {
  mb::ModelBuilder b(bird_.model);
  for (int i = 0; i < 6; ++i) {
    const int c = bird_.body_coord[i];
    const mb::Role r = motion.role[i];
    if (r != mb::Role::Locked && r != mb::Role::Prescribed && r != mb::Role::Free)
      throw InputError("coupling", std::string("body coordinate '") + fb::body_coord_name(i) +
                                       "': role must be Locked, Prescribed or Free");
    double lock = 0.0;
    if (r == mb::Role::Locked) lock = s_.q[c], s_.qd[c] = 0.0;
    if (r == mb::Role::Prescribed) body_q0_[i] = s_.q[c], s_.qd[c] = motion.rate[i];
    b.set_role(c, r, lock);
  }
  body_ = motion;
  body_t0_ = s_.t;
  // The model's roles are constant: a new model, and the integrator and dynamics scratch sized
  // for its free coordinates (the kinematics of the last line solve stay valid).
  bird_.model = b.build();
  integ_ = mb::Integrator(bird_.model);
  d_ = mb::Data(bird_.model);
}

void CoupledBird::bird_cg(const mb::Data& d, Vec3& x, Vec3& v) const {
  const mb::Model& m = bird_.model;
  x.setZero();
  v.setZero();
  double M = 0;
  for (int f = 0; f < int(m.frames.size()); ++f) {
    const double mf = m.frames[f].mass;
    if (mf <= 0) continue;
    x += mf * d.c_I[f];
    v += mf * mb::point_velocity(d, f, m.frames[f].com);
    M += mf;
  }
  x /= M;
  v /= M;
}

Vec3 CoupledBird::cog() const {
  const int b = bird_.body;
  return d_lines_.p_I[b] + d_lines_.R_I[b] * bird_.model.frames[b].com;
}

const StepReport& CoupledBird::step() {
  if (step_lines().status == Status::ok) advance_flow({this});
  return r_;
}

const StepReport& CoupledBird::step_lines() {
  auto t0 = Clock::now();
  r_ = StepReport{};
  r_.t = s_.t;
  if (!pose_at_t_n()) return r_;
  lap(t0, times_.gait_multibody);
  extract_lines();  // times its stages 3 and 4 itself
  t0 = Clock::now();
  sample_flow();
  lap(t0, times_.flow_sample);
  solve_circulation();
  lap(t0, times_.circulation);
  load_the_feathers();
  lap(t0, times_.feathers);
  advance_multibody();
  lap(t0, times_.multibody_step);
  collect_vorticity();
  lap(t0, times_.vpm_step);
  return r_;
}

// 1-2. gait and multibody state at t_n (the driven coordinates were set by the last step).
bool CoupledBird::pose_at_t_n() {
  const mb::Model& m = bird_.model;
  qdd_.setZero();
  motion_(s_.t, s_.q, s_.qd, qdd_);
  mb::forward_kinematics(m, s_.q, s_.qd, d_lines_);
  // The bird must be upright and inside the flow grid (freed body coordinates).
  const double pitch = s_.q[bird_.body_coord[fb::kBodyPitch]],
               roll = s_.q[bird_.body_coord[fb::kBodyRoll]];
  r_.pitch = pitch;
  bird_cg(d_lines_, r_.x_cg, r_.v_cg);
  if (!(std::abs(pitch) < kPi / 2 && std::abs(roll) < kPi / 2)) {
    r_.status = Status::tumbled;
    r_.status_detail = "body attitude (|pitch| or |roll| >= 90 deg) at step " + std::to_string(n_);
    return false;
  }
  const vpm::Grid& g = flow_->grid();
  const double margin = 3 * g.h;
  for (int side = 0; side < 2; ++side)
    for (const Vec3& x : {fb::wingtip_position(bird_, d_lines_, side), cog()}) {
      for (int a = 0; a < 3; ++a) {
        const double lo = g.origin[a] + margin, hi = g.origin[a] + (g.n[a] - 1) * g.h - margin;
        if (x[a] > lo && x[a] < hi) continue;  // (false for a NaN too)
        static const char* faces[3][2] = {{"back", "front"}, {"-Y", "+Y"}, {"-Z", "+Z"}};
        char where[160];
        std::snprintf(where, sizeof where, " (%c = %.4g m, within 3 h of the grid's %s face)",
                      "XYZ"[a], x[a], faces[a][x[a] < lo ? 0 : 1]);
        r_.status = Status::left_domain;
        r_.status_detail = "bird position (wing tip or CoG) outside the flow grid at step " +
                           std::to_string(n_) + where;
        return false;
      }
    }
  return true;
}

// 3-4. wing geometry (contours of both wings, inside extract_wing_line) and lifting lines:
// extraction (warm start: the previous line), twist, velocities.
void CoupledBird::extract_lines() {
  auto t0 = Clock::now();
  const Vec3 c = cog();
  double contour_s = 0;
  for (int side = 0; side < 2; ++side) {
    ExtractionStats es;
    line_[side] = extract_wing_line(bird_, d_lines_, s_.q, side, o_.line_points, &prev_[side], &es,
                                    o_.sticky_baseline ? baseline_[side] : 1.0);
    if (es.tangent_baseline != baseline_[side]) ++r_.extraction_baseline_switches;
    if (es.tangent_baseline >= 0) baseline_[side] = es.tangent_baseline;
    contour_s += es.contour_s;
    r_.extraction_attempts += es.attempts;
    r_.extraction_fallbacks += es.fallback ? 1 : 0;
    r_.extraction_iterations += line_[side].iterations;
    // Point velocities: the contour's motion under each section (geometry/line_motion.hpp: no
    // jump when the extraction changes baseline) or, as in the paper, the line points' own
    // finite differences.
    const geo::WingContour contour = geo::build_wing_contour(wing_points(bird_, d_lines_, side));
    const auto motion = o_.contour_velocities
                            ? geo::contour_motion(contour_prev_[side], line_[side], o_.dt)
                            : geo::finite_difference_motion(prev_[side], line_[side], o_.dt);
    contour_prev_[side] = contour;
    lines_[side].geometry = to_line_geometry(line_[side], motion, side);
    lines_[side].moment_point = c;
    prev_[side] = line_[side];
  }
  lap(t0, times_.lines);
  times_.lines -= contour_s;  // stage 3 (contours) ran inside extract_wing_line
  times_.geometry += contour_s;
}

// 5. flow sample: free stream + wake at the points of both lines.
void CoupledBird::sample_flow() {
  x_.clear();
  for (const auto& L : lines_)
    for (const auto& p : L.geometry) x_.push_back(p.x);
  flow_->sample_velocity(x_, u_, vpm::Include::WakeOnly);
  const std::size_t n0 = lines_[0].geometry.size();
  u_flow_[0].assign(u_.begin(), u_.begin() + n0);
  u_flow_[1].assign(u_.begin() + n0, u_.end());
  // The other birds of a formation: their bound lines, with the lines' own core.
  for (int side = 0; side < 2; ++side) {
    u_other_[side].assign(u_flow_[side].size(), Vec3::Zero());
    if (!other_bound_ || other_bound_->empty()) continue;
    for (std::size_t k = 0; k < u_flow_[side].size(); ++k) {
      const Vec3& x = lines_[side].geometry[k].x;
      Vec3 u = Vec3::Zero();
      for (const ll::VortexParticle& p : *other_bound_)
        u += ll::particle_velocity(p.x, p.alpha, x, o_.line.delta);
      u_other_[side][k] = u;
      u_flow_[side][k] += u;
    }
  }
}

// 6. circulation and forces.
void CoupledBird::solve_circulation() {
  const ll::StepReport sr = ll::solve_step(lines_, u_flow_, o_.line, o_.dt);
  r_.newton_iterations = sr.iterations;
  r_.converged = sr.converged;
  r_.newton_residual = sr.residual;
  for (int side = 0; side < 2; ++side) {
    const ll::LineResult& R = lines_[side].result;
    r_.force_wing[side] = R.force;
    r_.force_line += R.force;
    r_.moment_cog += R.moment;
    r_.polar_extended += R.polar_extended;
    for (std::size_t k = 0; k < R.points.size(); ++k)
      r_.power_aero -= R.points[k].force.dot(lines_[side].geometry[k].v);
  }
}

// 7. feather loads (+ body drag at the CoG; gravity is in the model), torques and power.
void CoupledBird::load_the_feathers() {
  const mb::Model& m = bird_.model;
  loads_.clear();
  for (int side = 0; side < 2; ++side) {
    const auto feathers = feather_segments(bird_, d_lines_, side);
    const std::size_t n = line_[side].points.size();
    load_x_.resize(n), load_f_.resize(n), load_m_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const ll::PointResult& pr = lines_[side].result.points[solver_index(k, n, side)];
      load_x_[k] = line_[side].points[k].position;
      load_f_[k] = pr.force;
      load_m_[k] = pr.moment;
    }
    const auto fl = geo::transfer_line_forces(feathers, load_x_, load_f_, load_m_);
    for (int k = 0; k < fb::kFeathers; ++k) {
      const fb::FeatherIndex& fi = bird_.wing[side].feather[k];
      loads_.add(fi.frame, 0.5 * (fi.root_frame + fi.tip_frame), fl[k].force, fl[k].moment);
    }
  }
  const int b = bird_.body;
  const Vec3 com = m.frames[b].com;
  const Vec3 v_body = mb::point_velocity(d_lines_, b, com);
  r_.drag_body = geo::body_drag(drag_, o_.rho, Vec3(-o_.U0, 0, 0) - v_body);
  loads_.add(b, com, r_.drag_body);
  for (int i = 0; i < 6; ++i)  // the body dampers (set_body_damping)
    if (body_damping_[i] > 0) {
      const int c = bird_.body_coord[i], fr = m.coords[c].frame;
      const Vec3 g = -body_damping_[i] * (s_.qd[c] - body_damping_rate_[i]) * d_lines_.axis_I[fr];
      if (mb::is_rotation(m.coords[c].type))
        loads_.add(fr, Vec3::Zero(), Vec3::Zero(), g);
      else
        loads_.add(fr, Vec3::Zero(), g);
    }
  if (fault::inject("loads")) loads_.points[0].f_I.x() = std::nan("");  // tests (core/fault)
  for (const mb::PointLoad& l : loads_.points)  // a NaN here would only show in the next state
    if (!l.f_I.allFinite() || !l.m_I.allFinite())
      throw RunError(n_, "aerodynamic loads",
                     "non-finite force or moment on " + m.frames[l.frame].name);
  const Vec3 c = cog();
  for (int f = 0; f < int(m.frames.size()); ++f)
    if (f != b && m.frames[f].mass > 0)
      r_.moment_weight_cog += (d_lines_.c_I[f] - c).cross(m.frames[f].mass * m.gravity_I);
  integ_.evaluate(m, motion_, loads_, s_, d_);
  r_.power_dampers = fb::feather_dissipation(bird_, d_.rate);
  const auto Pj = fb::joint_power(bird_, s_.q, s_.qd, d_.tau);
  for (int side = 0; side < 2; ++side) {
    r_.power_wing[side] = 0;
    for (int j = 0; j < fb::kWingJoints; ++j) {
      r_.tau[side][j] = d_.tau[bird_.wing[side].coord[j]];
      r_.power_wing[side] += Pj[side][j];
    }
    r_.power += r_.power_wing[side];
  }
}

// 8. multibody step t_n -> t_{n+1} (substeps; loads held constant in I).
void CoupledBird::advance_multibody() {
  const mb::Model& m = bird_.model;
  const double h = o_.dt / o_.mb_substeps;
  for (int i = 0; i < o_.mb_substeps; ++i) integ_.step_rk4(m, motion_, loads_, h, s_, d_);
  for (int i = 0; i < m.nq; ++i)
    if (!std::isfinite(s_.q[i])) throw RunError(n_, "multibody state", "non-finite coordinate");
}

// 9. VPM step with the new shed and bound vorticity: this bird's particles first (before the
// lines end their step), then the one flow step of all the birds of the flow.
void CoupledBird::collect_vorticity() {
  shed_.clear();
  bound_.clear();
  ll::shed_particles(lines_, o_.line, shed_);
  ll::bound_particles(lines_, o_.line, bound_);
}

void CoupledBird::advance_flow(const std::vector<CoupledBird*>& birds) {
  FLAPSIM_CHECK(!birds.empty(), "advance_flow: no bird");
  CoupledBird& b0 = *birds[0];
  const auto t0 = Clock::now();
  vpm::VpmSolver& flow = *b0.flow_;
  std::vector<Vec3>& px = b0.px_;
  std::vector<Vec3>& pa = b0.pa_;
  for (CoupledBird* b : birds) {
    FLAPSIM_CHECK(b->flow_.get() == &flow, "advance_flow: birds of different flows");
    FLAPSIM_CHECK(birds.size() == 1 || !b->o_.follow_body,
                  "advance_flow: follow_body needs a flow of its own");
    px.clear();
    pa.clear();
    for (const auto& p : b->shed_) px.push_back(p.x), pa.push_back(p.alpha);
    if (!px.empty()) flow.add_particles(px, pa, 0.0);
  }
  px.clear();
  pa.clear();
  for (CoupledBird* b : birds)
    for (const auto& p : b->bound_) px.push_back(p.x), pa.push_back(p.alpha);
  flow.set_bound_vorticity(px, pa, 0.0);
  for (CoupledBird* b : birds) ll::end_step(b->lines_);
  flow.step(b0.o_.dt);
  for (CoupledBird* b : birds) b->end_flow_step();
  b0.times_.vpm_step += std::chrono::duration<double>(Clock::now() - t0).count();
  b0.times_.vpm = flow.times();
}

void CoupledBird::end_flow_step() {
  if (o_.follow_body) {
    const std::array<int, 3> want = follow_cells(cog() - cog0_, o_.vpm.grid.h, shift_);
    if (want != shift_) {
      flow_->shift_grid({want[0] - shift_[0], want[1] - shift_[1], want[2] - shift_[2]});
      shift_ = want;
    }
  }
  r_.particles = flow_->particles().size();
  ++n_;
}

std::array<int, 3> follow_cells(const Vec3& drift_m, double h, const std::array<int, 3>& current) {
  std::array<int, 3> c = current;
  for (int a = 0; a < 3; ++a) {
    const double cells = drift_m[a] / h - current[a];  // drift relative to the grid, in cells
    if (cells > 1.0) c[a] += int(std::floor(cells));
    if (cells < -1.0) c[a] -= int(std::floor(-cells));
  }
  return c;
}

void total_load(const mb::Loads& loads, const mb::Data& d, const Vec3& o, Vec3& force,
                Vec3& moment) {
  force.setZero();
  moment.setZero();
  for (const mb::PointLoad& p : loads.points) {
    const Vec3 x = mb::point_position(d, p.frame, p.p_frame);
    force += p.f_I;
    moment += (x - o).cross(p.f_I) + p.m_I;
  }
}

}  // namespace flapsim::coupling
