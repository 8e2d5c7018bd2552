#pragma once
/// @file The moving average of the issue's measures ("10 ms moving average of the ground-truth
/// contact force"): the run's `f_z_avg10ms` column and the coupling matrix's responses.

#include <algorithm>
#include <cmath>
#include <vector>

namespace taskframe::sim {

/// s, the window of the moving average.
inline constexpr double kContactAverageWindow = 0.010;

/// Mean of the last `window` samples pushed (of all of them until there are that many).
/// Allocates once, at construction.
class MovingAverage {
 public:
  explicit MovingAverage(int window) : ring_(std::max(1, window), 0.0) {}
  /// The samples in `window_s` seconds at the period `dt` (at least one).
  static int samplesIn(double window_s, double dt) {
    return std::max(1, static_cast<int>(std::lround(window_s / dt)));
  }

  /// Adds a sample; returns the mean.
  double push(double x) {
    const int n = static_cast<int>(ring_.size());
    sum_ += x - ring_[count_ % n];
    ring_[count_ % n] = x;
    ++count_;
    return sum_ / std::min(count_, n);
  }
  /// True once `window` samples have been pushed.
  bool full() const { return count_ >= static_cast<int>(ring_.size()); }

 private:
  std::vector<double> ring_;
  double sum_ = 0;
  int count_ = 0;
};

}  // namespace taskframe::sim
