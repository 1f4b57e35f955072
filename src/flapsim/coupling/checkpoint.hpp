// What a checkpoint of a coupled run holds of each object (the file format: io/checkpoint.hpp;
// the run's save and resume: CoupledRun in run.hpp; README "Checkpoint and resume").
//
// The small state of an object (a line's points, the multibody state, the gait's transitions,
// a period's samples) is flattened by one visit(Archive&, T&) per type into a list of doubles,
// the same function writing and reading, so that the two cannot disagree; counts, flags and
// integers are stored as doubles (exact below 2^53). Large arrays (particles, grid fields, the
// frozen wake's slabs) are blocks of their own (save/load below).
// Only what a step carries over to the next is saved; the buffers a step overwrites before
// reading them are not, nor the model built from the scenario (the resumed run builds it again).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "flapsim/bird/gait.hpp"
#include "flapsim/control/longitudinal.hpp"
#include "flapsim/control/period_average.hpp"
#include "flapsim/control/trim_controller.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/geometry/lifting_line.hpp"
#include "flapsim/geometry/wing_contour.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/liftingline/solve.hpp"
#include "flapsim/multibody/state.hpp"
#include "flapsim/vpm/solver.hpp"
#include "flapsim/wake/frozen_wake.hpp"

namespace flapsim::coupling {

struct StepReport;
struct StageTimes;
struct PeriodMean;
struct SolverHealth;

/// Packs (writing) or unpacks (reading) a list of doubles, field by field.
class Archive {
 public:
  Archive() = default;  ///< writing
  /// Reading the values of block `name` of r.
  Archive(const io::CheckpointReader& r, const std::string& name);
  /// Reading values taken from a checkpoint earlier; where names them in errors.
  Archive(std::vector<double> values, std::string where);
  bool reading() const { return reading_; }

  void operator()(double& x);
  void operator()(int& x);
  void operator()(long& x);
  void operator()(bool& x);
  void operator()(std::size_t& x);
  void operator()(Vec3& x);
  void operator()(Mat3& x);
  void operator()(VecX& x);  ///< with its size
  void operator()(MatX& x);  ///< with its shape
  void operator()(std::vector<double>& x);
  void operator()(std::vector<Vec3>& x);
  void operator()(std::vector<Mat3>& x);
  template <std::size_t N>
  void operator()(std::array<double, N>& a) {
    for (double& x : a) (*this)(x);
  }
  /// A list of T, each element visited by visit(*this, element).
  template <class T>
  void list(std::vector<T>& v) {
    std::size_t n = v.size();
    size(n);
    if (reading_) v.resize(n);
    for (T& e : v) visit(*this, e);
  }
  /// A count that is about to be read as that many values: checked against what is left.
  void size(std::size_t& n, std::size_t values_each = 1);

  /// Writing: the values, as block `name` of w.
  void save(io::CheckpointWriter& w, const std::string& name) const { w.f64(name, v_); }
  /// Writing: the values so far.
  const std::vector<double>& values() const { return v_; }
  /// Reading: throws InputError unless every value was used.
  void done() const;

 private:
  double next();
  [[noreturn]] void fail(const std::string& what) const;
  bool reading_ = false;
  std::vector<double> v_;
  std::size_t i_ = 0;
  std::string where_;
};

void visit(Archive& a, liftingline::LinePoint& p);
void visit(Archive& a, liftingline::LineState& s);
/// What a Line carries from one step to the next: geometry, moment point, `before`, the last
/// circulation and attachment (its sheet and results are rebuilt by the next solve).
void visit(Archive& a, liftingline::Line& L);
void visit(Archive& a, geometry::LinePoint& p);
void visit(Archive& a, geometry::LiftingLine& L);
void visit(Archive& a, geometry::Polyline& p);
void visit(Archive& a, geometry::WingContour& c);
void visit(Archive& a, multibody::State& s);
/// The kinematics, dynamics outputs and mass matrix of a Data (not its solver scratch).
void visit(Archive& a, multibody::Data& d);
void visit(Archive& a, multibody::Loads& l);
void visit(Archive& a, multibody::PointLoad& p);
void visit(Archive& a, bird::GaitParams& p);
void visit(Archive& a, bird::Gait::Event& e);
void visit(Archive& a, bird::Gait::State& s);
void visit(Archive& a, control::PeriodAverage::Sample& s);
/// A PeriodAverage's window (its period is the run's).
void visit(Archive& a, control::PeriodAverage& p);
/// The controllers' states (control/): what their updates change, not their gains.
void visit(Archive& a, control::Pid::State& s);
void visit(Archive& a, control::LongitudinalController::State& s);
void visit(Archive& a, control::TrimController::State& s);
void visit(Archive& a, control::PidGains& g);
void visit(Archive& a, control::LongitudinalModel& m);
void visit(Archive& a, control::LongitudinalState& s);
void visit(Archive& a, vpm::Diagnostics& d);
/// The numbers of a step's report (not its status text).
void visit(Archive& a, StepReport& r);
void visit(Archive& a, vpm::VpmTimes& t);
void visit(Archive& a, StageTimes& t);
void visit(Archive& a, PeriodMean& m);
void visit(Archive& a, SolverHealth& h);

/// The flow's state (VpmSolver::save_state) as blocks under prefix.
void save(io::CheckpointWriter& w, const std::string& prefix, const vpm::VpmState& s);
vpm::VpmState load_vpm(const io::CheckpointReader& r, const std::string& prefix);
/// A frozen wake's snapshots as blocks under prefix.
void save(io::CheckpointWriter& w, const std::string& prefix, const wake::FrozenWake& f);
void load(const io::CheckpointReader& r, const std::string& prefix, wake::FrozenWake& f);

}  // namespace flapsim::coupling
