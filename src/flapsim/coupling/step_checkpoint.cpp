// CoupledBird::save / load (step.hpp): the checkpoint of the coupled bird.
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::coupling {

namespace {

/// The fields of a CoupledBird that steps change, in one order for writing and reading.
struct BirdState {
  BodyMotion body;
  std::array<double, 6> body_q0{}, damping{}, damping_rate{};
  double body_t0 = 0;
  bird::Gait::State gait;
  multibody::State s;
  std::vector<multibody::Data> d;  // d_, d_lines_
  std::array<geometry::WingContour, 2> contour_prev;
  multibody::Loads loads;
  std::vector<liftingline::Line> lines;
  std::array<geometry::LiftingLine, 2> line, prev;
  std::array<double, 2> baseline{};
  StageTimes times;
  Vec3 cog0 = Vec3::Zero();
  std::array<int, 3> shift{};
  StepReport r;
  long n = 0;
};

void visit(Archive& a, BirdState& b) {
  for (int i = 0; i < 6; ++i) {
    int role = static_cast<int>(b.body.role[i]);
    a(role);
    b.body.role[i] = static_cast<multibody::Role>(role);
  }
  a(b.body.rate), a(b.body_q0), a(b.damping), a(b.damping_rate), a(b.body_t0);
  coupling::visit(a, b.gait);
  coupling::visit(a, b.s);
  for (auto& d : b.d) coupling::visit(a, d);
  for (auto& c : b.contour_prev) coupling::visit(a, c);
  coupling::visit(a, b.loads);
  for (auto& L : b.lines) coupling::visit(a, L);
  for (auto& L : b.line) coupling::visit(a, L);
  for (auto& L : b.prev) coupling::visit(a, L);
  a(b.baseline);
  coupling::visit(a, b.times);
  a(b.cog0);
  for (int& c : b.shift) a(c);
  coupling::visit(a, b.r);
  a(b.n);
}

}  // namespace

void CoupledBird::save(io::CheckpointWriter& w, const std::string& prefix) const {
  BirdState b{body_,
              body_q0_,
              body_damping_,
              body_damping_rate_,
              body_t0_,
              gait_.state(),
              s_,
              {d_, d_lines_},
              contour_prev_,
              loads_,
              lines_,
              line_,
              prev_,
              baseline_,
              times_,
              cog0_,
              shift_,
              r_,
              n_};
  Archive a;
  visit(a, b);
  a.save(w, prefix + "bird");
  coupling::save(w, prefix + "flow/", flow_->save_state());
}

void CoupledBird::load(const io::CheckpointReader& r, const std::string& prefix) {
  // Read everything before changing anything: a bad file leaves the bird as it was. The
  // multibody workspaces are read into copies of this bird's (their solver scratch is sized
  // for its model), so a change of the model's roles reads them again after it.
  auto read = [&] {
    BirdState b{body_,
                body_q0_,
                body_damping_,
                body_damping_rate_,
                body_t0_,
                gait_.state(),
                s_,
                {d_, d_lines_},
                contour_prev_,
                loads_,
                lines_,
                line_,
                prev_,
                baseline_,
                times_,
                cog0_,
                shift_,
                r_,
                n_};
    Archive a(r, prefix + "bird");
    visit(a, b);
    a.done();
    return b;
  };
  BirdState b = read();
  const vpm::VpmState flow = load_vpm(r, prefix + "flow/");
  auto bad = [&](const std::string& what) {
    throw InputError(r.where(), "checkpoint: bird state: " + what);
  };
  for (int i = 0; i < 6; ++i) {
    const multibody::Role x = b.body.role[i];
    if (x != multibody::Role::Locked && x != multibody::Role::Prescribed &&
        x != multibody::Role::Free)
      bad("body coordinate role");
  }
  if (b.lines.size() != 2) bad("two lines expected");
  const long nq = bird_.model.nq;
  if (b.s.q.size() != nq || b.s.qd.size() != nq) bad("multibody state of another size");
  for (const auto& d : b.d)
    if (d.R_I.size() != d_.R_I.size() || d.tau.size() != nq || d.M.rows() != nq ||
        d.M.cols() != nq || d.qdd.size() != nq || d.rate.size() != nq || d.q_applied.size() != nq)
      bad("kinematics of another size");
  if (b.loads.tau.size() != nq) bad("loads of another size");
  flow_->restore_state(flow);
  // The model's roles first: set_body_motion rebuilds it, taking the lock values from the
  // state (locked coordinates sit at theirs); the saved state then overwrites what it set.
  if (b.body.role != body_.role) {
    s_ = b.s;
    set_body_motion(b.body);
    b = read();
  }
  body_ = b.body;
  body_q0_ = b.body_q0;
  body_damping_ = b.damping;
  body_damping_rate_ = b.damping_rate;
  body_t0_ = b.body_t0;
  gait_.restore(b.gait);
  s_ = b.s;
  d_ = b.d[0];
  d_lines_ = b.d[1];
  contour_prev_ = b.contour_prev;
  loads_ = b.loads;
  for (int side = 0; side < 2; ++side) {
    liftingline::Line& L = lines_[side];
    const liftingline::Line& S = b.lines[side];
    L.geometry = S.geometry;
    L.moment_point = S.moment_point;
    L.before = S.before;
    L.gamma = S.gamma;
    L.attachment = S.attachment;
  }
  line_ = b.line;
  prev_ = b.prev;
  baseline_ = b.baseline;
  times_ = b.times;
  cog0_ = b.cog0;
  shift_ = b.shift;
  r_ = b.r;
  n_ = b.n;
}

}  // namespace flapsim::coupling
