#include <mapf/util/memory_budget.hpp>

#include <cstdio>

#include <fcntl.h>
#include <unistd.h>

namespace mapf {

long long residentBytes() {
  // /proc/self/statm: "size resident shared ..." in pages.
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buf[128];
  const ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (n <= 0) return 0;
  buf[n] = '\0';
  long long size = 0, resident = 0;
  if (std::sscanf(buf, "%lld %lld", &size, &resident) != 2) return 0;
  return resident * static_cast<long long>(::sysconf(_SC_PAGESIZE));
}

MemoryBudget::MemoryBudget(double megabytes)
    : megabytes_(megabytes), limitBytes_(static_cast<long long>(megabytes * 1024 * 1024)) {}

bool MemoryBudget::exceededAt(Clock::time_point now) const {
  if (exceeded_.load(std::memory_order_relaxed)) return true;
  const Clock::rep t = now.time_since_epoch().count();
  Clock::rep next = nextCheck_.load(std::memory_order_relaxed);
  if (t < next) return false;
  // One caller measures per millisecond, even when several threads share the budget.
  const Clock::rep after =
      t + std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(1)).count();
  if (!nextCheck_.compare_exchange_strong(next, after, std::memory_order_relaxed)) return false;
  if (residentBytes() > limitBytes_) exceeded_.store(true, std::memory_order_relaxed);
  return exceeded_.load(std::memory_order_relaxed);
}

}  // namespace mapf
