#pragma once
// A termination condition for every search loop: a wall-clock time limit, optionally
// combined with an external cancellation flag (OMPL's PlannerTerminationCondition idea) and
// a memory budget (util/memory_budget.hpp). Searches check it in their main loops and in
// their preprocessing (distance tables, MDDs, usable subgraphs), every so many iterations.
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>

#include <mapf/util/memory_budget.hpp>

namespace mapf {

/// When a search must stop: a wall-clock time limit, an optional cancellation flag and an
/// optional memory limit.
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

  /// This deadline, also expiring once the process's resident memory exceeds `megabytes`
  /// MiB (a non-positive or infinite value: no memory limit). Copies share the budget.
  Deadline withMemoryLimit(double megabytes) const {
    Deadline d = *this;
    d.memory_.reset();
    if (megabytes > 0 && megabytes < 1e15) d.memory_ = std::make_shared<MemoryBudget>(megabytes);
    return d;
  }

  /// Whether the time is up, the cancellation flag is set or the memory budget is exceeded.
  bool expired() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) return true;
    if (end_ == Clock::time_point::max() && !memory_) return false;
    const Clock::time_point now = Clock::now();
    if (memory_ && memory_->exceededAt(now)) return true;
    return now >= end_;
  }
  /// Whether the memory budget was found exceeded (then the search stopped for memory).
  bool outOfMemory() const { return memory_ && memory_->exceeded(); }
  /// The memory limit in MiB (infinite without one).
  double memoryLimitMegabytes() const {
    return memory_ ? memory_->megabytes() : std::numeric_limits<double>::infinity();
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
  std::shared_ptr<const MemoryBudget> memory_;
};

}  // namespace mapf
