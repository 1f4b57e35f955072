#include "flapsim/coupling/checkpoint.hpp"

#include <cmath>
#include <utility>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/run.hpp"
#include "flapsim/coupling/step.hpp"

namespace flapsim::coupling {

// ---- Archive --------------------------------------------------------------------------------

Archive::Archive(const io::CheckpointReader& r, const std::string& name)
    : reading_(true), v_(r.f64(name)), where_(r.where() + " [" + name + "]") {}

Archive::Archive(std::vector<double> values, std::string where)
    : reading_(true), v_(std::move(values)), where_(std::move(where)) {}

void Archive::fail(const std::string& what) const {
  throw InputError(where_, "checkpoint: " + what);
}

double Archive::next() {
  if (i_ >= v_.size()) fail("fewer values than the run's state has");
  return v_[i_++];
}

void Archive::done() const {
  if (reading_ && i_ != v_.size()) fail("more values than the run's state has");
}

void Archive::operator()(double& x) {
  if (reading_)
    x = next();
  else
    v_.push_back(x);
}

namespace {
/// An integer stored as a double: must be whole and within the type's range.
template <class I>
void integer(Archive& a, I& x, double lo, double hi) {
  double d = static_cast<double>(x);
  a(d);
  if (a.reading()) {
    if (!(d >= lo && d <= hi) || d != std::floor(d))
      throw InputError("checkpoint", "checkpoint: an integer value is out of range");
    x = static_cast<I>(d);
  }
}
}  // namespace

void Archive::operator()(int& x) { integer(*this, x, -2147483648.0, 2147483647.0); }
void Archive::operator()(long& x) { integer(*this, x, -9.0e15, 9.0e15); }
void Archive::operator()(std::size_t& x) { integer(*this, x, 0.0, 9.0e15); }
void Archive::operator()(bool& x) {
  int i = x ? 1 : 0;
  integer(*this, i, 0.0, 1.0);
  x = i != 0;
}

void Archive::size(std::size_t& n, std::size_t each) {
  (*this)(n);
  if (reading_ && each > 0 && n > (v_.size() - i_) / each) fail("a list longer than the file");
}

void Archive::operator()(Vec3& x) {
  for (int k = 0; k < 3; ++k) (*this)(x[k]);
}
void Archive::operator()(Mat3& x) {
  for (int k = 0; k < 9; ++k) (*this)(x.data()[k]);
}
void Archive::operator()(VecX& x) {
  std::size_t n = std::size_t(x.size());
  size(n);
  if (reading_) x.resize(Eigen::Index(n));
  for (Eigen::Index k = 0; k < x.size(); ++k) (*this)(x[k]);
}
void Archive::operator()(MatX& x) {
  std::size_t r = std::size_t(x.rows()), c = std::size_t(x.cols());
  size(r);
  size(c, r);
  if (reading_) x.resize(Eigen::Index(r), Eigen::Index(c));
  for (Eigen::Index k = 0; k < x.size(); ++k) (*this)(x.data()[k]);
}
void Archive::operator()(std::vector<double>& x) {
  std::size_t n = x.size();
  size(n);
  if (reading_) x.resize(n);
  for (double& e : x) (*this)(e);
}
void Archive::operator()(std::vector<Vec3>& x) {
  std::size_t n = x.size();
  size(n, 3);
  if (reading_) x.resize(n);
  for (Vec3& e : x) (*this)(e);
}
void Archive::operator()(std::vector<Mat3>& x) {
  std::size_t n = x.size();
  size(n, 9);
  if (reading_) x.resize(n);
  for (Mat3& e : x) (*this)(e);
}

// ---- the objects ----------------------------------------------------------------------------

void visit(Archive& a, liftingline::LinePoint& p) {
  a(p.x), a(p.chord), a(p.e_chord), a(p.e_line), a(p.e_up), a(p.v);
}

void visit(Archive& a, liftingline::LineState& s) {
  a(s.started);
  a.list(s.geometry);
  a(s.gamma), a(s.u), a(s.panel_eta), a(s.panel_gamma);
  a(s.attachment), a(s.attachment_static), a(s.tau);
}

void visit(Archive& a, liftingline::Line& L) {
  a.list(L.geometry);
  a(L.moment_point);
  visit(a, L.before);
  a(L.gamma), a(L.attachment);
}

void visit(Archive& a, geometry::LinePoint& p) {
  a(p.position), a(p.chord), a(p.chord_dir), a(p.line_dir), a(p.up_dir), a(p.leading);
  a(p.trailing), a(p.a), a(p.b), a(p.u), a(p.twist);
}

void visit(Archive& a, geometry::LiftingLine& L) {
  a.list(L.points);
  a(L.iterations), a(L.max_residual);
}

void visit(Archive& a, geometry::Polyline& p) { a(p.points), a(p.arc); }

void visit(Archive& a, geometry::WingContour& c) {
  visit(a, c.leading_edge);
  visit(a, c.trailing_edge);
}

void visit(Archive& a, multibody::State& s) { a(s.q), a(s.qd), a(s.t); }

void visit(Archive& a, multibody::Data& d) {
  a(d.R_I), a(d.p_I), a(d.axis_I), a(d.w_I), a(d.v_I), a(d.dw_I), a(d.a_I), a(d.c_I), a(d.Ic_I);
  a(d.M), a(d.tau), a(d.qdd), a(d.rate), a(d.q_applied);
}

void visit(Archive& a, multibody::PointLoad& p) { a(p.frame), a(p.p_frame), a(p.f_I), a(p.m_I); }

void visit(Archive& a, multibody::Loads& l) {
  a.list(l.points);
  a(l.tau);
}

void visit(Archive& a, bird::GaitParams& p) {
  a(p.q0_sY), a(p.A_sY), a(p.A_sX), a(p.q0_sZ), a(p.f);
}

void visit(Archive& a, bird::Gait::Event& e) { a(e.t), a(e.delta); }

void visit(Archive& a, bird::Gait::State& s) {
  a(s.base), a(s.phi_c0), a(s.phi_c1);
  a.list(s.events);
  visit(a, s.target);
  a(s.last_event_t), a(s.valid_from);
}

void visit(Archive& a, control::PeriodAverage::Sample& s) { a(s.t), a(s.f), a(s.t_begin); }

void visit(Archive& a, control::PeriodAverage& p) {
  using PA = control::PeriodAverage;
  int form = static_cast<int>(p.form());
  a(form);
  std::vector<PA::Sample> v(p.samples().begin(), p.samples().end());
  a.list(v);
  if (a.reading()) {
    if (form < 0 || form > 2) throw InputError("checkpoint", "checkpoint: bad period average");
    p.restore(static_cast<PA::Form>(form), std::deque<PA::Sample>(v.begin(), v.end()));
  }
}

void visit(Archive& a, control::Pid::State& s) {
  a(s.integral), a(s.last_error), a(s.started), a(s.out);
}

void visit(Archive& a, control::LongitudinalController::State& s) {
  visit(a, s.z), visit(a, s.x), visit(a, s.theta);
  a(s.dF);
}

void visit(Archive& a, control::TrimController::State& s) {
  a(s.J), a(s.have_last), a(s.q_last), a(s.F_last), a(s.updates);
}

void visit(Archive& a, control::PidGains& g) { a(g.kp), a(g.ki), a(g.kd); }

void visit(Archive& a, control::LongitudinalModel& m) {
  a(m.S), a(m.S_pinv), a(m.q_eq);
  visit(a, m.z), visit(a, m.x), visit(a, m.theta);
  a(m.pitch_index), a(m.compensate_pitch);
}

void visit(Archive& a, control::LongitudinalState& s) { a(s.v_z), a(s.v_x), a(s.theta); }

void visit(Archive& a, vpm::Diagnostics& d) {
  a(d.step), a(d.t), a(d.total_vorticity), a(d.linear_impulse), a(d.angular_impulse);
  a(d.enstrophy), a(d.kinetic_energy), a(d.max_vorticity), a(d.max_div_vorticity), a(d.particles);
  a(d.lcfl), a(d.max_grad_u), a(d.dropped_vorticity), a(d.dropped_abs), a(d.outflow_removed);
  a(d.boundary_lost), a(d.remeshed), a(d.filtered), a(d.reprojected), a(d.cfl_violations);
}

void visit(Archive& a, StepReport& r) {
  a(r.t), a(r.force_line), a(r.force_wing[0]), a(r.force_wing[1]), a(r.moment_cog);
  a(r.drag_body), a(r.moment_weight_cog);
  for (auto& side : r.tau) a(side);
  a(r.power_wing), a(r.power), a(r.power_aero), a(r.power_dampers), a(r.x_cg), a(r.v_cg);
  a(r.pitch), a(r.newton_iterations), a(r.newton_residual), a(r.converged);
  a(r.extraction_iterations), a(r.extraction_attempts), a(r.extraction_fallbacks);
  a(r.extraction_baseline_switches), a(r.polar_extended), a(r.particles);
}

void visit(Archive& a, PeriodMean& m) {
  a(m.FX), a(m.FZ), a(m.MY), a(m.P), a(m.MY_weight), a(m.P_aero), a(m.P_dampers), a(m.FX_body);
  a(m.vX), a(m.vZ), a(m.theta);
}
void visit(Archive& a, SolverHealth& h) {
  a(h.all_converged), a(h.unconverged_steps), a(h.max_residual), a(h.polar_extended);
  a(h.line_point_steps), a(h.cfl_violations), a(h.extraction_fallbacks);
  a(h.extraction_attempts), a(h.baseline_switches);
}

void visit(Archive& a, vpm::VpmTimes& t) {
  t.for_each([&a](const char*, const vpm::VpmTimes::Part& p) {
    auto& q = const_cast<vpm::VpmTimes::Part&>(p);  // t itself is not const
    a(q.s), a(q.calls);
  });
}

void visit(Archive& a, StageTimes& t) {
  a(t.gait_multibody), a(t.geometry), a(t.lines), a(t.flow_sample), a(t.circulation);
  a(t.feathers), a(t.multibody_step), a(t.vpm_step);
}

// ---- large arrays ---------------------------------------------------------------------------

namespace {

void save_field(io::CheckpointWriter& w, const std::string& name, const vpm::VectorField& f) {
  for (int c = 0; c < 3; ++c) w.f64(name + "/" + std::to_string(c), f.c[c]);
}
vpm::VectorField load_field(const io::CheckpointReader& r, const std::string& name) {
  vpm::VectorField f;
  for (int c = 0; c < 3; ++c) f.c[c] = r.f64(name + "/" + std::to_string(c));
  return f;
}

}  // namespace

void save(io::CheckpointWriter& w, const std::string& prefix, const vpm::VpmState& s) {
  Archive a;
  auto& m = const_cast<vpm::VpmState&>(s);  // writing only reads the fields
  a(m.grid.origin), a(m.grid.h);
  for (int& n : m.grid.n) a(n);
  a(m.wake_valid), a(m.n_on_nodes), a(m.omega_is_prefix), a(m.has_bound), a(m.t), a(m.step);
  a(m.cfl_violations), a(m.diag_valid);
  visit(a, m.diag);
  a(m.total_dropped), a(m.total_outflow), a(m.total_lost);
  visit(a, m.times);
  a.save(w, prefix + "scalars");
  const vpm::Particles& p = s.particles;
  for (int c = 0; c < 3; ++c) {
    w.f64(prefix + "particles/x" + std::to_string(c), p.x[c]);
    w.f64(prefix + "particles/alpha" + std::to_string(c), p.alpha[c]);
  }
  w.f64(prefix + "particles/vol", p.vol);
  w.i64(prefix + "node_of", std::vector<std::int64_t>(s.node_of.begin(), s.node_of.end()));
  if (s.wake_valid) save_field(w, prefix + "omega_wake", s.omega_wake);
  if (s.has_bound) save_field(w, prefix + "omega_bound", s.omega_bound);
}

vpm::VpmState load_vpm(const io::CheckpointReader& r, const std::string& prefix) {
  vpm::VpmState s;
  Archive a(r, prefix + "scalars");
  a(s.grid.origin), a(s.grid.h);
  for (int& n : s.grid.n) a(n);
  a(s.wake_valid), a(s.n_on_nodes), a(s.omega_is_prefix), a(s.has_bound), a(s.t), a(s.step);
  a(s.cfl_violations), a(s.diag_valid);
  visit(a, s.diag);
  a(s.total_dropped), a(s.total_outflow), a(s.total_lost);
  visit(a, s.times);
  a.done();
  vpm::Particles& p = s.particles;
  for (int c = 0; c < 3; ++c) {
    p.x[c] = r.f64(prefix + "particles/x" + std::to_string(c));
    p.alpha[c] = r.f64(prefix + "particles/alpha" + std::to_string(c));
  }
  p.vol = r.f64(prefix + "particles/vol");
  for (std::int64_t id : r.i64(prefix + "node_of")) {
    if (id < 0) throw InputError(r.where(), "checkpoint: negative particle node");
    s.node_of.push_back(std::size_t(id));
  }
  if (s.wake_valid) s.omega_wake = load_field(r, prefix + "omega_wake");
  if (s.has_bound) s.omega_bound = load_field(r, prefix + "omega_bound");
  return s;
}

void save(io::CheckpointWriter& w, const std::string& prefix, const wake::FrozenWake& f) {
  const auto& list = f.list();
  std::vector<double> t;
  for (const auto& s : list) t.push_back(s.t);
  w.f64(prefix + "t", t);
  // All slabs of a component in one block: snapshots x slab_size values.
  for (int c = 0; c < 3; ++c) {
    std::vector<double> v;
    v.reserve(list.size() * f.slab_size());
    for (const auto& s : list) v.insert(v.end(), s.slab.c[c].begin(), s.slab.c[c].end());
    w.f64(prefix + "slab" + std::to_string(c), v);
  }
}

void load(const io::CheckpointReader& r, const std::string& prefix, wake::FrozenWake& f) {
  const std::vector<double> t = r.f64(prefix + "t");
  const std::size_t n = f.slab_size();
  std::vector<wake::FrozenWake::Snapshot> list(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) list[k].t = t[k];
  for (int c = 0; c < 3; ++c) {
    const std::string name = prefix + "slab" + std::to_string(c);
    if (r.count(name) != t.size() * n)
      throw InputError(r.where(), "checkpoint: frozen-wake slabs of another size");
    const std::vector<double> v = r.f64(name);
    for (std::size_t k = 0; k < t.size(); ++k)
      list[k].slab.c[c].assign(v.begin() + std::ptrdiff_t(k * n),
                               v.begin() + std::ptrdiff_t((k + 1) * n));
  }
  f.restore(std::move(list));
}

}  // namespace flapsim::coupling
