// CoupledBird::save / load (step.hpp): the checkpoint of the coupled bird.
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::coupling {

/// The fields of a CoupledBird that steps change (CoupledBird::each_saved pairs them with its
/// members), in one order for writing and reading.
struct BirdCheckpoint {
  explicit BirdCheckpoint(const multibody::Data& d0) : d{d0, d0} {}
  BodyMotion body;
  std::array<double, 6> body_q0{}, damping{}, damping_rate{};
  double body_t0 = 0;
  bird::Gait::State gait;
  multibody::State s;
  std::array<multibody::Data, 2> d;  // d_, d_lines_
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

// The gait (its state() and restore()) and the lines (only what carries over:
// visit(Archive&, Line&)) are copied apart.
template <class Self, class F>
void CoupledBird::each_saved(Self& b, BirdCheckpoint& c, F&& f) {
  f(b.body_, c.body), f(b.body_q0_, c.body_q0), f(b.body_damping_, c.damping);
  f(b.body_damping_rate_, c.damping_rate), f(b.body_t0_, c.body_t0), f(b.s_, c.s);
  f(b.d_, c.d[0]), f(b.d_lines_, c.d[1]), f(b.contour_prev_, c.contour_prev), f(b.loads_, c.loads);
  f(b.line_, c.line), f(b.prev_, c.prev), f(b.baseline_, c.baseline), f(b.times_, c.times);
  f(b.cog0_, c.cog0), f(b.shift_, c.shift), f(b.r_, c.r), f(b.n_, c.n);
}

namespace {

void visit(Archive& a, BirdCheckpoint& b) {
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

const auto copy_out = [](const auto& member, auto& field) { field = member; };
const auto copy_in = [](auto& member, const auto& field) { member = field; };

}  // namespace

void CoupledBird::save(io::CheckpointWriter& w, const std::string& prefix) const {
  BirdCheckpoint b(d_);
  each_saved(*this, b, copy_out);
  b.gait = gait_.state();
  b.lines = lines_;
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
    BirdCheckpoint b(d_);
    each_saved(*this, b, copy_out);
    b.gait = gait_.state();
    b.lines = lines_;
    Archive a(r, prefix + "bird");
    visit(a, b);
    a.done();
    return b;
  };
  BirdCheckpoint b = read();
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
  each_saved(*this, b, copy_in);
  gait_.restore(b.gait);
  for (int side = 0; side < 2; ++side) {
    liftingline::Line& L = lines_[side];
    const liftingline::Line& S = b.lines[side];
    L.geometry = S.geometry;
    L.moment_point = S.moment_point;
    L.before = S.before;
    L.gamma = S.gamma;
    L.attachment = S.attachment;
  }
}

}  // namespace flapsim::coupling
