// Period averaging of eq. 7: the mean of a sampled signal over the last flapping period,
//   f_bar(t) = (1/T) * integral_{t-T}^{t} f(t') dt'
// (the paper writes the integral; its "mean value over the last flapping period" is this mean).
// Samples arrive one by one (time in s, any vector of quantities); the integral is the
// trapezoidal rule on the samples, with the sample at t - T obtained by linear interpolation,
// so a signal linear in time is averaged exactly and a periodic one sampled uniformly over a
// whole period to spectral accuracy.
#pragma once

#include <deque>
#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::control {

class PeriodAverage {
 public:
  /// period_s: the averaging window T (s), > 0.
  explicit PeriodAverage(double period_s);

  /// Adds the sample f at time t_s (s); times must increase strictly and sizes stay the same.
  void push(double t_s, const VecX& f);
  /// True once the samples span a whole period (mean() is then eq. 7).
  bool full() const;
  /// Mean over [t_last - T, t_last]; before full(), the mean over the samples so far.
  /// Needs at least two samples.
  VecX mean() const;
  double period() const { return period_; }
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    double t;
    VecX f;
  };
  double period_;
  std::deque<Sample> samples_;
};

/// One-shot eq. 7 on a whole record: mean of f over [t_end - period_s, t_end] where t_end is the
/// last time. t (s) increasing, f[i] the sample at t[i].
VecX period_mean(const std::vector<double>& t_s, const std::vector<VecX>& f, double period_s);

}  // namespace flapsim::control
