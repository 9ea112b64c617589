#include "hydrobem/unsteady/summary.hpp"

#include <algorithm>

namespace hydrobem {

void WindowStats::add(double t, double y) {
  if (t < t0_ || t > t1_ || std::isnan(y)) return;
  ++n_;
  const double d = y - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (y - mean_);
  min_ = std::min(min_, y);
  max_ = std::max(max_, y);
}

ChannelStats WindowStats::stats() const {
  ChannelStats s;
  s.samples = n_;
  if (n_ == 0) return s;
  s.mean = mean_;
  s.std = std::sqrt(std::max(m2_ / static_cast<double>(n_), 0.0));
  s.min = min_;
  s.max = max_;
  return s;
}

ResponseTracker::ResponseTracker(double t_event, double t_end, bool include_end, double target)
    : t_event_(t_event), t_end_(t_end), include_end_(include_end) {
  r_.target = target;
}

void ResponseTracker::add(double t, double y) {
  if (t < t_event_) {
    r_.before = y;
    return;
  }
  if (t > t_end_ || (t == t_end_ && !include_end_) || std::isnan(y)) return;
  if (!seen_) {
    seen_ = true;
    r_.value_after = y;
    if (std::isnan(r_.before)) r_.before = y;  // a start-up: the change is measured from the first sample
  }
  peak_hi_ = std::max(peak_hi_, y);
  peak_lo_ = std::min(peak_lo_, y);
  const double err = std::fabs(y - r_.target), scale = std::fabs(r_.target);
  const auto band = [&](double tol, bool& out, double& last_out, double& after_out) {
    if (err > tol * scale) {
      out = true;
      last_out = t;
    } else if (out) {
      out = false;
      after_out = t;
    }
  };
  band(0.05, out_5_, last_out_5_, after_out_5_);
  band(0.01, out_1_, last_out_1_, after_out_1_);
}

Response ResponseTracker::result() const {
  Response r = r_;
  if (!seen_ || std::isnan(r.target)) return r;
  // Settled: inside the band from some sample on to the end of the interval.
  r.settle_5 = out_5_ ? std::nan("") : std::isnan(last_out_5_) ? 0.0 : after_out_5_ - t_event_;
  r.settle_1 = out_1_ ? std::nan("") : std::isnan(last_out_1_) ? 0.0 : after_out_1_ - t_event_;
  const double change = r.target - r.before;
  r.overshoot = std::max(0.0, change >= 0.0 ? peak_hi_ - r.target : r.target - peak_lo_);
  r.overshoot_fraction = change != 0.0 ? r.overshoot / std::fabs(change) : std::nan("");
  return r;
}

}  // namespace hydrobem
