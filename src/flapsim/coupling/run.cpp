#include "flapsim/coupling/run.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "flapsim/control/period_average.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/coupling/control_volume.hpp"
#include "flapsim/coupling/run_output.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/io/interrupt.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/liftingline/line.hpp"
#include "flapsim/vpm/memory.hpp"
#include "flapsim/vpm/solver.hpp"
#include "flapsim/wake/frozen_wake.hpp"

namespace flapsim::coupling {

namespace {

/// The reference area S (m^2, both wings), span (m) and body drag (N) at t = 0.
void reference_geometry(const CoupledBird& bird, const StepReport& r, RunResult& out) {
  for (const auto& L : bird.lines()) {
    const auto w = liftingline::span_weights(L.geometry);
    for (std::size_t k = 0; k < w.size(); ++k) out.S += L.geometry[k].chord * w[k];
    out.span += liftingline::line_length(L.geometry);
  }
  out.cbar = out.S / out.span;
  out.body_drag = r.drag_body.norm();
}

void count(const CoupledBird& bird, const StepReport& r, SolverHealth& h) {
  h.all_converged = h.all_converged && r.converged;
  h.max_residual = std::max(h.max_residual, r.newton_residual);
  h.unconverged_steps += r.converged ? 0 : 1;
  h.extraction_fallbacks += r.extraction_fallbacks;
  h.extraction_attempts += r.extraction_attempts;
  h.baseline_switches += r.extraction_baseline_switches;
  h.polar_extended += r.polar_extended;
  for (const auto& L : bird.lines()) h.line_point_steps += long(L.geometry.size());
}

/// u_D (m/s): the flow's velocity with the free stream.
vpm::VectorField total_velocity(vpm::VpmSolver& f) {
  vpm::VectorField u = f.wake_velocity();
  const Vec3 u_inf = f.options().u_inf;
  for (int c = 0; c < 3; ++c)
    for (double& x : u.c[c]) x += u_inf[c];
  return u;
}

/// spec, checked for what a formation cannot do yet (InputError).
const RunSpec& checked(const RunSpec& spec) {
  const std::size_t n = spec.alone >= 0 ? 1 : spec.birds.size();
  if (spec.alone >= int(spec.birds.size()))
    throw InputError("formation", "the bird flown alone is not one of the formation's");
  for (std::size_t a = 0; a < spec.birds.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (spec.birds[a].name == spec.birds[b].name)
        throw InputError("formation", "two birds named '" + spec.birds[a].name + "'");
  if (n > 1 && !spec.diagnostics.cv_boxes.empty())
    throw InputError(spec.diagnostics.cv_where,
                     "the control volume is one bird's: not with several birds");
  if (!spec.birds.empty() && spec.output.checkpoint_every > 0)
    throw InputError("output.checkpoint_every", "a formation run writes no checkpoints");
  if (n > 1 && spec.model.follow_body)
    throw InputError("formation", "the domain cannot follow several birds");
  return spec;
}

std::vector<Vec3> offsets(const RunSpec& spec) {
  std::vector<Vec3> x;
  for (const FormationBird& b : spec.birds) x.push_back(b.offset_D);
  return x;
}

std::vector<FormationBird> flying(const RunSpec& spec) {
  if (spec.alone >= 0) return {spec.birds[spec.alone]};
  return spec.birds;
}

/// One CoupledBird per bird of the formation on the flow of the first (one bird without).
std::vector<std::unique_ptr<CoupledBird>> make_birds(const CouplingOptions& o,
                                                     const std::vector<FormationBird>& f) {
  std::vector<std::unique_ptr<CoupledBird>> b;
  if (f.empty()) b.push_back(std::make_unique<CoupledBird>(o));
  for (std::size_t k = 0; k < f.size(); ++k)
    b.push_back(k == 0 ? std::make_unique<CoupledBird>(placed(o, f[k]))
                       : std::make_unique<CoupledBird>(placed(o, f[k]), b[0]->shared_flow()));
  return b;
}

void add_times(StageTimes& t, const StageTimes& b) {
  t.gait_multibody += b.gait_multibody, t.geometry += b.geometry, t.lines += b.lines;
  t.flow_sample += b.flow_sample, t.circulation += b.circulation, t.feathers += b.feathers;
  t.multibody_step += b.multibody_step, t.vpm_step += b.vpm_step;
}

}  // namespace

/// The control-volume diagnostic of a run. The force of step i is known after step i + 1
/// (central difference of the impulse): its CSV row waits (pending) until then, and one extra
/// step, not part of the run, closes the last one.
class CvRecorder {
 public:
  CvRecorder(CoupledBird& bird, const DiagnosticsSpec& d, long spp, long nsteps, int periods,
             ControlVolumeSummary& sum, LastPeriod& last)
      : spp_(spp), nsteps_(nsteps), sum_(sum), last_(last) {
    // Ahead of the outflow zone (its damping is no flow physics) with 2 h to spare.
    const vpm::Grid& g = bird.flow().grid();
    const double zone_end = g.origin.x() + bird.options().vpm.outflow.length + 2 * g.h;
    for (const wake::Box& b : d.cv_boxes)
      if (b.lo.x() < zone_end)
        throw InputError(d.cv_where, "the control-volume box reaches into the outflow zone (x < " +
                                         std::to_string(zone_end) + " m)");
    cv_ = std::make_unique<BirdControlVolume>(bird, d.cv_boxes, Vec3::Zero(), d.cv_where,
                                              d.cv_curl_u);
    for (std::size_t k = 0; k < cv_->boxes(); ++k) sum.boxes.push_back(cv_->box(k).snapped_box());
    sum.sub_grid_nodes = cv_->sub_grid().n;
    sums_.assign(periods, VecX::Zero(9));
    counts_.assign(periods, 0);
    rho_ = bird.options().rho;
  }
  void before_step(CoupledBird& bird) { cv_->before_step(bird); }
  void after_step(CoupledBird& bird, double t_n) { cv_->after_step(bird, t_n); }
  /// Holds step's row until its force is known.
  void hold(long step, std::vector<double> row, const CoupledBird& bird) {
    pending_ = std::move(row);
    pending_step_ = step;
    pending_drag_ = profile_drag_force(bird.lines(), rho_);
  }
  /// Completes the pending row (with the force if known) and writes it.
  void flush(bool known, io::CsvWriter* csv) {
    if (pending_.empty()) return;
    Vec3 F = Vec3::Constant(std::nan("")), F2 = F;
    if (known && cv_->ready()) {
      FLAPSIM_CHECK(std::abs(cv_->box(0).result().t - pending_[0]) < 1e-9,
                    "control volume: sample out of step with the row");
      F = cv_->box(0).result().force;
      if (cv_->boxes() > 1) F2 = cv_->box(1).result().force;
    }
    append_cv_columns(pending_, F, F2, pending_drag_);
    if (csv) csv->row(pending_);
    pending_.clear();
    if (std::isfinite(F.x())) {  // means over the steps that have a CV force
      VecX v(9);
      v << F, F2, pending_drag_;
      sums_[pending_step_ / spp_] += v;
      ++counts_[pending_step_ / spp_];
    }
    if (pending_step_ >= nsteps_ - spp_) {
      last_.FX_cv.push_back(F.x());
      last_.FZ_cv.push_back(F.z());
      last_.DX_profile.push_back(pending_drag_.x());
      last_.DZ_profile.push_back(pending_drag_.z());
    }
  }
  /// Fills the summary; periods: the periods the run completed.
  void finish(std::size_t periods) {
    sum_.seconds = cv_->seconds();
    sum_.particles_outside = cv_->particles_outside();
    for (std::size_t k = 0; k < periods && k < sums_.size(); ++k) {
      CvPeriodMean m;
      m.n = counts_[k];
      if (m.n > 0) {
        const VecX v = sums_[k] / m.n;
        m.F = v.segment<3>(0), m.F_long = v.segment<3>(3), m.D_profile = v.segment<3>(6);
      }
      sum_.periods.push_back(m);
    }
  }
  /// Checkpoint: the pending row, the per-period sums and the boxes' records.
  void save(io::CheckpointWriter& w) const {
    Archive a;
    auto& m = const_cast<CvRecorder&>(*this);  // writing only reads the fields
    m.visit(a);
    a.save(w, "run/cv_recorder");
    cv_->save(w, "run/");
  }
  void load(const io::CheckpointReader& r) {
    Archive a(r, "run/cv_recorder");
    std::vector<VecX> sums = sums_;
    std::vector<int> counts = counts_;
    visit(a);
    a.done();
    if (sums_.size() != sums.size() || counts_.size() != counts.size())
      throw InputError(r.where(), "checkpoint: control-volume record of another length");
    for (const VecX& v : sums_)
      if (v.size() != 9) throw InputError(r.where(), "checkpoint: bad control-volume sums");
    if (pending_step_ < 0 || pending_step_ >= long(spp_) * long(sums_.size()))
      throw InputError(r.where(), "checkpoint: bad control-volume pending row");
    cv_->load(r, "run/");
  }

 private:
  void visit(Archive& a) {
    std::size_t n = sums_.size();
    a.size(n, 9);
    sums_.resize(n), counts_.resize(n);
    for (VecX& v : sums_) a(v);
    for (int& c : counts_) a(c);
    a(pending_), a(pending_step_), a(pending_drag_);
  }

  std::unique_ptr<BirdControlVolume> cv_;
  long spp_, nsteps_;
  ControlVolumeSummary& sum_;
  LastPeriod& last_;
  // Per period: the sum of the CV rows and their number. The mean is over the steps that have
  // a force (all of them but the first of the run and the two around a move of the boxes: the
  // loads are held over a step, so with every step present this is eq. 7 exactly).
  std::vector<VecX> sums_;
  std::vector<int> counts_;      // steps with a CV force, per period
  std::vector<double> pending_;  // CSV row of the previous step
  long pending_step_ = 0;
  Vec3 pending_drag_ = Vec3::Zero();
  double rho_ = 0;
};

namespace {

/// The run's options (apply); with checkpoints, its memory checked again with their copies of
/// the flow counted (vpm/memory.hpp), before the flow is allocated.
CouplingOptions run_options(const RunSpec& spec) {
  CouplingOptions o = apply(spec.model, spec.resolution,
                            holding_boxes(holding_birds(spec.domain, offsets(spec)),
                                          spec.diagnostics.cv_boxes, spec.resolution.h));
  if (spec.output.checkpoint_every > 0)
    vpm::check_memory(o.vpm, "resolution.h",
                      "raise resolution.h, or shrink the domain (domain.front, domain.half_width, "
                      "domain.half_height, wake.periods), or write no checkpoints "
                      "(output.checkpoint_every = 0)",
                      true);
  return o;
}

}  // namespace

CoupledRun::CoupledRun(const RunSpec& spec, io::Output& out, io::Progress& progress)
    : spec_(checked(spec)),
      out_(out),
      progress_(progress),
      w0_(std::chrono::steady_clock::now()),
      o_(run_options(spec)),
      flying_(flying(spec)),
      birds_(make_birds(o_, flying_)),
      bird_(*birds_[0]),
      T_(1.0 / o_.gait.f),
      spp_(std::lround(T_ / o_.dt)),
      nsteps_(spp_ * spec.periods),
      snap_every_(std::max<long>(1, spp_ / spec.output.snapshots)),
      snaps_(nlohmann::json::array()),
      period_(T_) {
  res_.steps_per_period = spp_;
  res_.mb_substeps = o_.mb_substeps;
  res_.grid_nodes = bird_.flow().grid().size();
  res_.mass = bird_.bird().model.total_mass();
  res_.polar = o_.polar->describe();
  res_.has_cv = !spec.diagnostics.cv_boxes.empty();
  // Resuming: the checkpoint is read and checked first, and the outputs continue from it.
  std::optional<io::CheckpointReader> ck;
  if (out.resuming() && std::filesystem::exists(checkpoint_path())) {
    ck = io::CheckpointReader::open(checkpoint_path());
    if (!out.program().empty() && ck->program() != out.program())
      throw InputError(checkpoint_path(), "written by " + ck->program() + ", this is " +
                                              out.program() +
                                              ": a run resumes only with the flapsim that "
                                              "started it (run it again without --resume)");
    if (ck->scenario_hash() != out.scenario_hash())
      throw InputError(checkpoint_path(),
                       "written for another scenario than this folder's "
                       "scenario.resolved.toml (run it again without --resume)");
    out.restore(*ck);
  }
  if (res_.has_cv)
    cv_ = std::make_unique<CvRecorder>(bird_, spec.diagnostics, spp_, nsteps_, spec.periods,
                                       res_.cv, res_.last);
  const bool full = spec.output.full;
  csv_ = &out.timeseries(timeseries_columns(res_.has_cv), spec.output.series);
  pts_csv_ = full ? &out.timeseries(line_point_columns(), "line_points") : nullptr;
  // Frozen wake (figure 12): a snapshot of the slab [frozen_x, frozen_x + U0 dt] after every
  // step (the slabs of successive steps tile the wake exactly at any dt).
  if (full && spec.diagnostics.frozen_wake)
    frozen_ = std::make_unique<wake::FrozenWake>(bird_.flow().grid(), spec.diagnostics.frozen_x,
                                                 o_.U0 * o_.dt, o_.U0);
  // A formation: the others' bound vorticity for each bird's sample, each bird's record.
  for (auto& b : birds_) bird_ptrs_.push_back(b.get());
  others_.resize(birds_.size());
  if (birds_.size() > 1)
    for (std::size_t k = 0; k < birds_.size(); ++k) birds_[k]->set_other_bound(&others_[k]);
  for (std::size_t k = 0; k < flying_.size(); ++k) {
    res_.birds.emplace_back();
    res_.birds.back().bird = flying_[k];
    bird_period_.emplace_back(T_);
    bird_csv_.push_back(
        k == 0 ? csv_
               : &out.timeseries(timeseries_columns(false), "timeseries_" + flying_[k].name));
  }
  progress.start(spec.label, nsteps_);
  if (ck) load_checkpoint(*ck);
}

void CoupledRun::record_bird(std::size_t k, const StepReport& r, long i, bool last) {
  FormationRecord& rec = res_.birds[k];
  VecX f(4);
  f << r.force_line.x(), r.force_line.z(), r.moment_cog.y(), r.power;
  bird_period_[k].push_held(i * o_.dt, (i + 1) * o_.dt, f);
  if ((i + 1) % spp_ == 0) {
    const VecX m = bird_period_[k].mean();
    rec.periods.push_back({m[0], m[1], m[2], m[3]});
  }
  rec.unconverged_steps += r.converged ? 0 : 1;
  rec.polar_extended += r.polar_extended;
  rec.extraction_fallbacks += r.extraction_fallbacks;
  if (last) add_line_sample(*birds_[k], rec);
  if (k > 0) bird_csv_[k]->row(timeseries_row(r, r.t / T_, bird_.flow().diagnostics().lcfl));
}

// ---- checkpoint -----------------------------------------------------------------------------

std::string checkpoint_file(const std::string& series) {
  return series == "timeseries" ? "checkpoint.bin" : "checkpoint_" + series + ".bin";
}

std::string CoupledRun::checkpoint_path() const {
  return out_.path(checkpoint_file(spec_.output.series));
}

void CoupledRun::visit_state(Archive& a) {
  long spp = spp_, nsteps = nsteps_;
  a(spp), a(nsteps), a(i_);
  if (a.reading() && (spp != spp_ || nsteps != nsteps_ || i_ < 0 || i_ > nsteps_))
    throw InputError("checkpoint", "checkpoint: steps of another run");
  a(res_.steps), a(res_.S), a(res_.cbar), a(res_.span), a(res_.body_drag);
  a.list(res_.periods);
  LastPeriod& l = res_.last;
  for (auto* v : {&l.t_over_T, &l.FX, &l.FZ, &l.FX_cv, &l.FZ_cv, &l.DX_profile, &l.DZ_profile,
                  &l.x_cg, &l.z_cg, &l.pitch})
    a(*v);
  coupling::visit(a, res_.health);
  a(res_.frozen_wake_s), a(res_.output_s);
  coupling::visit(a, period_);
}

void CoupledRun::write_checkpoint() {
  const auto t0 = std::chrono::steady_clock::now();
  auto w = io::CheckpointWriter::to_file(checkpoint_path(), out_.program(), out_.scenario_hash());
  w.i64("run/threads", omp_get_max_threads());
  Archive a;
  visit_state(a);
  a.save(w, "run/scalars");
  w.str("run/snapshots", snaps_.dump());
  bird_.save(w, "run/");
  if (driver_) {
    Archive d;
    driver_(d);
    d.save(w, "run/driver");
  }
  if (cv_) cv_->save(w);
  if (frozen_) save(w, "run/frozen/", *frozen_);
  out_.save(w);
  w.commit(checkpoint_path());
  ++res_.checkpoints;
  res_.checkpoint_bytes = w.size();
  res_.checkpoint_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void CoupledRun::load_checkpoint(const io::CheckpointReader& r) {
  const long threads = r.i64_1("run/threads");
  if (threads != omp_get_max_threads())
    std::cerr << "flapsim: warning: " << r.where() << ": written with " << threads
              << " threads, resumed with " << omp_get_max_threads()
              << ": the results will not be bit-identical to a run that was not stopped\n";
  Archive a(r, "run/scalars");
  visit_state(a);
  a.done();
  try {
    snaps_ = nlohmann::json::parse(r.str("run/snapshots"));
  } catch (const nlohmann::json::exception&) {
    throw InputError(r.where(), "checkpoint: bad wing snapshots");
  }
  if (!snaps_.is_array()) throw InputError(r.where(), "checkpoint: bad wing snapshots");
  bird_.load(r, "run/");
  if (r.has("run/driver")) driver_saved_ = r.f64("run/driver");
  if (cv_) cv_->load(r);
  if (frozen_) load(r, "run/frozen/", *frozen_);
  res_.resumed_from_step = i_;
  out_.summary()["resumed"][spec_.output.series] = {{"from_step", i_}};
  ended_ = i_ >= nsteps_;
  progress_.update(i_, i_ * o_.dt);
}

CoupledRun::~CoupledRun() = default;

bool CoupledRun::checkpoint_with(std::function<void(Archive&)> visit) {
  driver_ = std::move(visit);
  if (!resumed()) return false;
  if (!driver_saved_)
    throw InputError(checkpoint_path(), "checkpoint: no state of the run's controller");
  Archive a(std::move(*driver_saved_), checkpoint_path() + " [run/driver]");
  driver_saved_.reset();
  driver_(a);
  a.done();
  return true;
}

void CoupledRun::set_gait_target(const bird::GaitParams& p) {
  for (auto& b : birds_) b->set_gait_target(b->state().t, p);  // each keeps its phase lag
}

const bird::GaitParams& CoupledRun::gait_target() const { return bird_.gait().target(); }

bool CoupledRun::run_period() {
  do {
    if (!step()) return false;
  } while (i_ % spp_ != 0);
  return true;
}

bool CoupledRun::step() {
  if (ended_ || i_ >= nsteps_) {
    ended_ = true;
    return false;
  }
  const long i = i_;
  const OutputSpec& os = spec_.output;
  const bool full = os.full;
  if (cv_) cv_->before_step(bird_);
  // Every bird samples the others' bound vorticity of the previous step (what the flow held
  // over its last step), whatever the order of the birds.
  if (birds_.size() > 1)
    for (std::size_t k = 0; k < birds_.size(); ++k) {
      others_[k].clear();
      for (std::size_t j = 0; j < birds_.size(); ++j)
        if (j != k)
          others_[k].insert(others_[k].end(), birds_[j]->bound().begin(), birds_[j]->bound().end());
    }
  for (std::size_t k = 0; k < birds_.size(); ++k) {
    const StepReport& rk = birds_[k]->step_lines();
    if (rk.status != Status::ok) {
      res_.status = rk.status;
      res_.status_detail = (birds_.size() > 1 ? flying_[k].name + ": " : "") + rk.status_detail;
      ended_ = true;
      return false;
    }
  }
  CoupledBird::advance_flow(bird_ptrs_);
  const StepReport r = bird_.report();
  auto t_io = std::chrono::steady_clock::now();
  if (frozen_) frozen_->add_snapshot(bird_.flow().time(), bird_.flow().vorticity());
  res_.frozen_wake_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_io).count();
  if (cv_) {
    cv_->after_step(bird_, r.t);
    cv_->flush(true, csv_);
  }
  const double tT = r.t / T_;
  if (i == 0) reference_geometry(bird_, r, res_);
  count(bird_, r, res_.health);
  VecX f(11);
  f << r.force_line.x(), r.force_line.z(), r.moment_cog.y(), r.power, r.moment_weight_cog.y(),
      r.power_aero, r.power_dampers, r.drag_body.x(), r.v_cg.x(), r.v_cg.z(), r.pitch;
  period_.push_held(i * o_.dt, (i + 1) * o_.dt, f);  // step i's interval: steps tile time
  if ((i + 1) % spp_ == 0) {
    const VecX m = period_.mean();
    res_.periods.push_back({m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10]});
  }
  const bool last = i >= nsteps_ - spp_;
  for (std::size_t k = 0; k < res_.birds.size(); ++k) record_bird(k, birds_[k]->report(), i, last);
  if (last) {
    res_.last.t_over_T.push_back(tT);
    res_.last.FX.push_back(r.force_line.x());
    res_.last.FZ.push_back(r.force_line.z());
    res_.last.x_cg.push_back(r.x_cg.x());
    res_.last.z_cg.push_back(r.x_cg.z());
    res_.last.pitch.push_back(r.pitch);
  }
  t_io = std::chrono::steady_clock::now();
  if (pts_csv_ && last) write_line_points(bird_, tT, *pts_csv_);
  std::vector<double> row = timeseries_row(r, tT, bird_.flow().diagnostics().lcfl);
  if (cv_)
    cv_->hold(i, std::move(row), bird_);
  else
    csv_->row(row);
  const bool phases = os.field_phases > 0;
  if (full && (phases ? at_phase(i) : os.vtk_every > 0 && i % os.vtk_every == 0)) {
    for (std::size_t k = 0; k < birds_.size(); ++k) {
      const CoupledBird& b = *birds_[k];
      const std::string sfx = k == 0 ? "" : "_" + flying_[k].name;
      out_.poly("lines" + sfx, i, r.t, lines_poly(b));
      out_.poly("skeleton" + sfx, i, r.t, skeleton_poly(b.bird(), b.data_at_lines()));
      out_.poly("feathers" + sfx, i, r.t, feathers_poly(b.bird(), b.data_at_lines()));
    }
  }
  if (full && (phases ? at_phase(i + 1) : os.field_every > 0 && (i + 1) % os.field_every == 0)) {
    vpm::VpmSolver& fl = bird_.flow();
    const vpm::VectorField u = total_velocity(fl);
    out_.field("wake", i + 1, r.t + o_.dt, wake_image(fl.grid(), fl.vorticity(), &u));
  }
  if (full && last && (i - (nsteps_ - spp_)) % snap_every_ == 0)
    snaps_.push_back(wing_snapshot(bird_, tT));
  res_.output_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_io).count();
  i_ = i + 1;
  res_.steps = i_;
  if (i_ >= nsteps_) ended_ = true;
  const int every = spec_.output.checkpoint_every;
  const bool checkpoint =
      every > 0 && i_ % spp_ == 0 && ((i_ / spp_) % every == 0 || i_ >= nsteps_);
  if (checkpoint) write_checkpoint();
  try {
    progress_.update(i_, r.t + o_.dt);
  } catch (const io::Interrupted&) {  // SIGINT/SIGTERM: a checkpoint of the step reached
    if (every > 0 && !checkpoint) write_checkpoint();
    throw;
  }
  return true;
}

bool CoupledRun::at_phase(long n) const {
  const long n0 = nsteps_ - spp_;
  const int k_max = spec_.output.field_phases;
  for (int k = 0; k <= k_max; ++k)
    if (n == n0 + std::lround(double(k) * double(spp_) / k_max)) return true;
  return false;
}

RunResult CoupledRun::finish() {
  if (finished_) throw std::logic_error("CoupledRun::finish called twice");
  finished_ = true;
  ended_ = true;
  res_.times = bird_.times();
  for (std::size_t k = 1; k < birds_.size(); ++k) add_times(res_.times, birds_[k]->times());
  for (FormationRecord& rec : res_.birds) finish_line_sample(rec);
  // The control volume's last row needs the next step's impulse: one extra step, not part of
  // the run (its time is not counted; a failed extra step leaves the row without its force).
  bool closed = false;
  if (cv_ && res_.status == Status::ok) {
    cv_->before_step(bird_);
    const StepReport r = bird_.step();
    if (r.status == Status::ok) {
      if (frozen_) frozen_->add_snapshot(bird_.flow().time(), bird_.flow().vorticity());
      cv_->after_step(bird_, r.t);
      cv_->flush(true, csv_);
      closed = true;
    }
  }
  progress_.finish();
  if (cv_) {
    if (!closed) cv_->flush(false, csv_);
    cv_->finish(res_.periods.size());
  }
  res_.particles = bird_.flow().particles().size();
  res_.health.cfl_violations = bird_.flow().cfl_violations();
  res_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0_).count();
  const bool full = spec_.output.full;
  if (frozen_ && frozen_->snapshots() > 0) {  // the computed wake and the frozen one, same time
    vpm::VpmSolver& f = bird_.flow();
    const vpm::VectorField fz = frozen_->assemble(f.time());
    const long step = f.step_count();
    const vpm::VectorField u = total_velocity(f);
    out_.field("wake_final", step, f.time(), wake_image(f.grid(), f.vorticity(), &u));
    out_.field("wake_frozen", step, f.time(), wake_image(f.grid(), fz, nullptr));
    write_projection(
        f.grid(), f.vorticity(), fz, 2,
        out_.timeseries({"x_m", "y_m", "omega_max_real_1_s", "omega_max_frozen_1_s"}, "wake_top"));
    write_projection(
        f.grid(), f.vorticity(), fz, 1,
        out_.timeseries({"x_m", "z_m", "omega_max_real_1_s", "omega_max_frozen_1_s"}, "wake_side"));
  }
  if (full) write_wing_snapshots(out_, snaps_);
  return res_;
}

RunResult run_coupled(const RunSpec& spec, io::Output& out, io::Progress& progress) {
  CoupledRun run(spec, out, progress);
  while (run.step()) {
  }
  return run.finish();
}

}  // namespace flapsim::coupling
