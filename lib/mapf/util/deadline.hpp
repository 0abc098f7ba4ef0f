#pragma once
// A termination condition for every search loop: a wall-clock time limit, optionally
// combined with an external cancellation flag (OMPL's PlannerTerminationCondition idea).
#include <atomic>
#include <chrono>
#include <limits>

namespace mapf {

/// When a search must stop: a wall-clock time limit and an optional cancellation flag.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;  ///< monotonic wall clock

  /// A deadline `seconds` from now; a non-positive or infinite limit never expires.
  static Deadline in(double seconds, const std::atomic<bool>* cancel = nullptr) {
    Deadline d;
    d.start_ = Clock::now();
    if (seconds > 0 && seconds < 1e9)
      d.end_ = d.start_ + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(seconds));
    else
      d.end_ = Clock::time_point::max();
    d.cancel_ = cancel;
    return d;
  }
  /// A deadline that never expires.
  static Deadline never() { return in(0); }

  /// Whether the time is up or the cancellation flag is set.
  bool expired() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) return true;
    return end_ != Clock::time_point::max() && Clock::now() >= end_;
  }
  /// Seconds since the deadline was made.
  double elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }
  /// Seconds left (negative once expired; infinite without a limit).
  double remainingSeconds() const {
    if (end_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(end_ - Clock::now()).count();
  }

 private:
  Clock::time_point start_{};
  Clock::time_point end_{Clock::time_point::max()};
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace mapf
