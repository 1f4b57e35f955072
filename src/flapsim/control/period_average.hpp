// Period averaging of eq. 7: the mean of a sampled signal over the last flapping period,
//   f_bar(t) = (1/T) * integral_{t-T}^{t} f(t') dt'
// (the paper writes the integral; its "mean value over the last flapping period" is this mean).
// Samples arrive one by one (time in s, any vector of quantities), in one of two forms:
//   push(t, f)                 point samples of a continuous signal: the integral is the
//                              trapezoidal rule, with the value at t - T interpolated linearly,
//                              so a signal linear in time is averaged exactly and a periodic one
//                              sampled uniformly over a whole period to spectral accuracy;
//   push_held(t0, t1, f)       a value held over [t0, t1] (a load applied over a time step, as
//                              the coupled bird's are): the integral is exact for that signal.
// One average takes one form only.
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
  /// Adds the value f held over [t_begin_s, t_end_s] (s); each interval starts where the
  /// previous one ended (to 1e-9 T).
  void push_held(double t_begin_s, double t_end_s, const VecX& f);
  /// True once the samples span a whole period (mean() is then eq. 7).
  bool full() const;
  /// Mean over [t_last - T, t_last] (t_last: the last point, or the end of the last held
  /// interval); before full(), the mean over the samples so far. Needs at least two point
  /// samples or one held interval.
  VecX mean() const;
  double period() const { return period_; }
  void clear() {
    samples_.clear();
    form_ = Form::kNone;
  }

  struct Sample {
    double t;  ///< point time, or the end of a held interval
    VecX f;
    double t_begin;  ///< start of a held interval (= t for point samples)
  };
  enum class Form { kNone, kPoint, kHeld };
  /// The samples in the window (checkpoints): restore(form(), samples()) on an average of the
  /// same period continues exactly like this one.
  Form form() const { return form_; }
  const std::deque<Sample>& samples() const { return samples_; }
  void restore(Form form, std::deque<Sample> samples) {
    form_ = form;
    samples_ = std::move(samples);
  }

 private:
  double period_;
  Form form_ = Form::kNone;
  std::deque<Sample> samples_;
};

/// One-shot eq. 7 on a whole record: mean of f over [t_end - period_s, t_end] where t_end is the
/// last time. t (s) increasing, f[i] the sample at t[i].
VecX period_mean(const std::vector<double>& t_s, const std::vector<VecX>& f, double period_s);

}  // namespace flapsim::control
