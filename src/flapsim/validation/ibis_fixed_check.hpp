// The acceptance of the coupled bird with its body held fixed (scenario kind ibis-fixed;
// docs/VALIDATION.md, "Coupling"): what a flapping bird in its own wake must show.
//   periodicity  the last two period means of (F_X, F_Z) differ by < periodic x |F|;
//   lift peak    the largest lift (-F_Z) of the last period lies within +-peak_phase of
//                mid-downstroke (t/T = 0 mod 1, the gait's phase origin);
//   thrust       the mean F_X over the downstroke (t/T in [-1/4, 1/4] mod 1) is > 0 (section 5.1);
//   resolution   a run at h / refine_factor: the last-period F_X, F_Z and M_Y each differ by
//                < resolution x their value at h.
#pragma once

#include <string>
#include <vector>

#include "flapsim/coupling/run.hpp"

namespace flapsim::validation {

struct FlappingTolerances {
  double periodic = 0;    ///< relative
  double peak_phase = 0;  ///< t/T
  double resolution = 0;  ///< relative
};

/// |dF| / |F| of the (X, Z) force between two period means (b the reference).
double relative_difference(const coupling::PeriodMean& a, const coupling::PeriodMean& b);

struct FlappingChecks {
  double periodicity_rel = 1e300;  ///< last two periods
  double lift_peak_phase = 1.0;    ///< t/T of the last period's lift peak, in [-0.5, 0.5)
  double FX_mean_downstroke = 0;   ///< N
  bool completed = false;          ///< the run ended ok (not tumbled, not out of the grid)
  bool enough_periods = false;     ///< >= 5 periods ran (2 to compare, 3 to settle)
  bool periodic = false, lift_peak = false, thrust = false;  ///< the criteria
  bool passed = false;                                       ///< all of them
};
FlappingChecks check_flapping(const coupling::RunResult& a, const FlappingTolerances& tol);

struct ResolutionChecks {
  double FX = 0, FZ = 0, MY = 0, P = 0;  ///< |a - b| / |a| of the last period means
  double force = 0;                      ///< |dF| / |F| of (F_X, F_Z)
  bool passed = false;
};
/// a at h, b at h / refine_factor.
ResolutionChecks check_resolution(const coupling::RunResult& a, const coupling::RunResult& b,
                                  const FlappingTolerances& tol);

}  // namespace flapsim::validation
