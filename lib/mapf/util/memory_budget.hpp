#pragma once
// A memory limit for searches, checked where their deadline is: the process's resident
// memory (what the kernel counts when it kills a process for want of memory), measured at
// most once a millisecond, since reading it costs a system call.
#include <atomic>
#include <chrono>

namespace mapf {

/// Bytes of memory the process holds in RAM now (0 where the system does not tell).
long long residentBytes();

/// A budget of resident memory. Once exceeded it stays exceeded.
class MemoryBudget {
 public:
  using Clock = std::chrono::steady_clock;
  /// A budget of `megabytes` (MiB, > 0).
  explicit MemoryBudget(double megabytes);

  double megabytes() const { return megabytes_; }
  /// Whether the budget is exceeded, measuring at `now` when a millisecond has passed since
  /// the last measurement.
  bool exceededAt(Clock::time_point now) const;
  /// Whether a measurement found the budget exceeded.
  bool exceeded() const { return exceeded_.load(std::memory_order_relaxed); }

 private:
  double megabytes_;
  long long limitBytes_;
  mutable std::atomic<Clock::rep> nextCheck_{0};  // time of the next measurement
  mutable std::atomic<bool> exceeded_{false};
};

}  // namespace mapf
