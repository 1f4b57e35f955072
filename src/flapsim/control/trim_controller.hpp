// The fixed-body trim controller (the paper's "dedicated controller" of section 4.2): inside one
// running simulation, after each measured period,
//   q_free <- q_free + J_ff^-1 (F_target - F_bar)
// on the free gait parameters (one parameter held, as A_sY in figure 7), with F_bar the period
// mean (eq. 7) of a period flown at constant gait, J (outputs x parameters) started from the
// sensitivity matrix S (eq. 8) and corrected by Broyden's rank-one update from successive
// measurements. A change of the held parameter is predicted by J's column of it, so the next
// point of a sweep starts from a first-order equilibrium. Steps are limited per parameter (a
// trust region: S is a local slope). It knows no solver: gaits and forces come in as numbers;
// the caller flies the gait it returns and reports the next period mean.
#pragma once

#include "flapsim/core/types.hpp"

namespace flapsim::control {

struct TrimControllerOptions {
  VecX tolerance;              ///< per output, |F_bar - F_target| <= this (outputs' units)
  double max_step_rad = 0.1;   ///< largest change of one parameter per update (rad)
  bool broyden = true;         ///< update J from successive measurements
  double broyden_min_rad = 0;  ///< skip the update when |dq| is below this (noise, rad)
};

class TrimController {
 public:
  /// S: initial Jacobian (n_out x n_par); held: index of the held parameter; the others are
  /// free and must be n_out many. Throws std::invalid_argument on sizes.
  TrimController(const MatX& S, int held, const VecX& F_target, const TrimControllerOptions& o);

  /// True when every |F - F_target| is within the tolerance.
  bool converged(const VecX& F) const;
  /// The period mean F measured at the (constant) gait q: updates J from the previous
  /// measurement (Broyden) and keeps it for next() and move_held().
  void observe(const VecX& q, const VecX& F);
  /// The corrected gait after the last observation (its held value kept): a Newton step.
  VecX next() const;
  /// observe(q, F), then next().
  VecX correct(const VecX& q, const VecX& F) {
    observe(q, F);
    return next();
  }
  /// Sets the held parameter of the gait q to value, the free ones moved by the first-order
  /// prediction of J from the last observation so as to stay at equilibrium.
  VecX move_held(const VecX& q, double value) const;

  const MatX& jacobian() const { return J_; }
  const VecX& target() const { return F_target_; }
  int held() const { return held_; }
  int broyden_updates() const { return updates_; }

  /// What observe() changes (checkpoints): restore(state()) on a controller built from the same
  /// S, held parameter, target and options continues exactly like this one.
  struct State {
    MatX J;  ///< the Jacobian, as corrected so far
    bool have_last = false;
    VecX q_last, F_last;  ///< the last observation (rad; the outputs' units)
    int updates = 0;      ///< Broyden updates made
  };
  State state() const { return {J_, have_last_, q_last_, F_last_, updates_}; }
  /// Throws std::invalid_argument if the sizes are not this controller's.
  void restore(const State& s);

 private:
  VecX free_step(const VecX& residual) const;  // J_ff^-1 residual, limited to the trust region
  MatX J_;
  int held_;
  VecX F_target_;
  TrimControllerOptions o_;
  bool have_last_ = false;
  VecX q_last_, F_last_;
  int updates_ = 0;
};

}  // namespace flapsim::control
