#include "flapsim/control/trim_controller.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace flapsim::control {

TrimController::TrimController(const MatX& S, int held, const VecX& F_target,
                               const TrimControllerOptions& o)
    : J_(S), held_(held), F_target_(F_target), o_(o) {
  if (S.cols() != S.rows() + 1 || held < 0 || held >= S.cols())
    throw std::invalid_argument("TrimController: S must have one column more than rows");
  if (F_target.size() != S.rows() || o.tolerance.size() != S.rows())
    throw std::invalid_argument("TrimController: target and tolerance need one value per row");
}

bool TrimController::converged(const VecX& F) const {
  return ((F - F_target_).cwiseAbs().array() <= o_.tolerance.array()).all();
}

VecX TrimController::free_step(const VecX& residual) const {
  const int n = int(J_.rows());
  MatX Jf(n, n);
  for (int c = 0, k = 0; c < J_.cols(); ++c)
    if (c != held_) Jf.col(k++) = J_.col(c);
  VecX dq = Jf.fullPivLu().solve(residual);
  // The trust region: scale the whole step (its direction is the Newton one).
  const double big = dq.cwiseAbs().maxCoeff();
  if (big > o_.max_step_rad) dq *= o_.max_step_rad / big;
  VecX full = VecX::Zero(J_.cols());
  for (int c = 0, k = 0; c < J_.cols(); ++c)
    if (c != held_) full[c] = dq[k++];
  return full;
}

void TrimController::observe(const VecX& q, const VecX& F) {
  if (o_.broyden && have_last_) {
    // Broyden's rank-one update: the secant condition J dq = dF along the last step.
    const VecX dq = q - q_last_, dF = F - F_last_;
    if (dq.norm() > o_.broyden_min_rad) {
      J_ += (dF - J_ * dq) * dq.transpose() / dq.squaredNorm();
      ++updates_;
    }
  }
  q_last_ = q, F_last_ = F, have_last_ = true;
}

VecX TrimController::next() const {
  if (!have_last_) throw std::logic_error("TrimController::next before any observation");
  return q_last_ + free_step(F_target_ - F_last_);
}

VecX TrimController::move_held(const VecX& q, double value) const {
  VecX next = q;
  next[held_] = value;
  if (!have_last_) return next;
  // F at the new held value to first order, then the free parameters that cancel the rest.
  const VecX F_pred = F_last_ + J_ * (next - q_last_);
  return next + free_step(F_target_ - F_pred);
}

void TrimController::restore(const State& s) {
  const bool sized =
      s.J.rows() == J_.rows() && s.J.cols() == J_.cols() &&
      (!s.have_last || (s.q_last.size() == J_.cols() && s.F_last.size() == J_.rows()));
  if (!sized) throw std::invalid_argument("TrimController::restore: a state of other sizes");
  J_ = s.J, have_last_ = s.have_last, q_last_ = s.q_last, F_last_ = s.F_last, updates_ = s.updates;
}

}  // namespace flapsim::control
