#include "flapsim/control/period_average.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::control {

PeriodAverage::PeriodAverage(double period_s) : period_(period_s) {
  FLAPSIM_CHECK(std::isfinite(period_s) && period_s > 0, "averaging period must be > 0 s");
}

void PeriodAverage::push(double t_s, const VecX& f) {
  FLAPSIM_CHECK(std::isfinite(t_s), "sample time must be finite");
  FLAPSIM_CHECK(form_ != Form::kHeld, "period average: point sample after held ones");
  form_ = Form::kPoint;
  if (!samples_.empty()) {
    FLAPSIM_CHECK(t_s > samples_.back().t, "sample times must increase strictly");
    FLAPSIM_CHECK(f.size() == samples_.back().f.size(), "sample size changed");
  }
  samples_.push_back({t_s, f, t_s});
  // Keep exactly one sample at or before the window start (needed for the interpolation).
  const double start = t_s - period_;
  while (samples_.size() > 2 && samples_[1].t <= start) samples_.pop_front();
}

void PeriodAverage::push_held(double t_begin_s, double t_end_s, const VecX& f) {
  FLAPSIM_CHECK(std::isfinite(t_begin_s) && std::isfinite(t_end_s) && t_end_s > t_begin_s,
                "held interval must be finite and of positive length");
  FLAPSIM_CHECK(form_ != Form::kPoint, "period average: held value after point samples");
  form_ = Form::kHeld;
  if (!samples_.empty()) {
    FLAPSIM_CHECK(std::abs(t_begin_s - samples_.back().t) <= 1e-9 * period_,
                  "held intervals must follow each other");
    FLAPSIM_CHECK(f.size() == samples_.back().f.size(), "sample size changed");
  }
  samples_.push_back({t_end_s, f, t_begin_s});
  const double start = t_end_s - period_;
  while (samples_.size() > 1 && samples_.front().t <= start) samples_.pop_front();
}

bool PeriodAverage::full() const {
  if (form_ == Form::kHeld)
    return !samples_.empty() &&
           samples_.back().t - samples_.front().t_begin >= period_ * (1 - 1e-12);
  return samples_.size() >= 2 && samples_.back().t - samples_.front().t >= period_ * (1 - 1e-12);
}

VecX PeriodAverage::mean() const {
  if (form_ == Form::kHeld) {  // exact integral of the held values over the window
    FLAPSIM_CHECK(!samples_.empty(), "period average needs a held interval");
    const double t_end = samples_.back().t;
    const double start = std::max(samples_.front().t_begin, t_end - period_);
    VecX integral = VecX::Zero(samples_.back().f.size());
    for (const Sample& s : samples_)
      if (s.t > start) integral += s.f * (s.t - std::max(s.t_begin, start));
    return integral / (t_end - start);
  }
  FLAPSIM_CHECK(samples_.size() >= 2, "period average needs at least two samples");
  const double t_end = samples_.back().t;
  const double start = std::max(samples_.front().t, t_end - period_);
  VecX integral = VecX::Zero(samples_.back().f.size());
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    const Sample& a = samples_[i];
    const Sample& b = samples_[i + 1];
    if (b.t <= start) continue;
    // Clip [a.t, b.t] to the window; the value at the clipped start is interpolated linearly.
    const double t0 = std::max(a.t, start);
    const VecX f0 = a.t >= start ? a.f : VecX(a.f + (b.f - a.f) * ((t0 - a.t) / (b.t - a.t)));
    integral += 0.5 * (f0 + b.f) * (b.t - t0);
  }
  return integral / (t_end - start);
}

VecX period_mean(const std::vector<double>& t_s, const std::vector<VecX>& f, double period_s) {
  FLAPSIM_CHECK(t_s.size() == f.size(), "period_mean: one sample per time");
  PeriodAverage avg(period_s);
  for (std::size_t i = 0; i < t_s.size(); ++i) avg.push(t_s[i], f[i]);
  FLAPSIM_CHECK(avg.full(), "period_mean: the record is shorter than one period");
  return avg.mean();
}

}  // namespace flapsim::control
