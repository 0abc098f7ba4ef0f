#pragma once
// One benchmark instance (a map, the first N agents of a scenario, a solver) solved in a
// forked child process: a crash only loses that instance (status error), a solver that
// overruns its time limit by more than a grace period is killed (status timeout), and
// wait4's rusage gives the instance's peak resident memory.
#include <sys/types.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/model/rules.hpp>

namespace mapf::bench {

struct InstanceSpec {
  std::shared_ptr<const Grid> grid;
  std::vector<Agent> agents;  // exactly the instance's agents
  Rules rules;
  std::string mapName, scenName;
  std::string solver;
  std::vector<std::pair<std::string, std::string>> params;  // --param k=v, in order
  double timeLimit = 0;                                     // seconds
  /// Measure the time limit and runtime in CPU time of the child (user + system) instead
  /// of wall-clock time: results then depend far less on other load on the machine.
  bool cpuClock = false;
  /// Check a returned plan with the independent validator (bench_check.hpp); a plan it
  /// rejects makes the instance an error.
  bool validate = true;
};

struct InstanceResult {
  std::string status = "error";  // solved | timeout | infeasible | error
  std::optional<double> soc, makespan;
  double runtimeSeconds = 0;
  long long expanded = 0;
  double peakMemoryMb = 0;
  std::string message;  // why, when not solved
};

/// Solves the instance in this process (the child's work). A Solved result that took
/// longer than the time limit counts as timeout: the protocol asks "solved within"; one
/// whose plan the validator rejects counts as error.
/// With cpuClock, the solver's Deadline is cancelled by a CPU-time timer (ITIMER_PROF,
/// so call this only in a child process that owns that timer).
InstanceResult solveInstance(const InstanceSpec& spec);

/// The result as one line for the pipe, and back. decodeResult returns nullopt on
/// anything malformed (a child that died while writing).
std::string encodeResult(const InstanceResult& r);
std::optional<InstanceResult> decodeResult(const std::string& text);

/// A child process solving one instance.
class ChildInstance {
 public:
  /// Forks; the child runs solveInstance and writes its result to a pipe.
  /// Throws std::runtime_error when fork or pipe fails.
  explicit ChildInstance(const InstanceSpec& spec);
  ~ChildInstance();  // kills and reaps the child if still running
  ChildInstance(const ChildInstance&) = delete;
  ChildInstance& operator=(const ChildInstance&) = delete;

  int fd() const { return fd_; }  // read end of the result pipe
  double elapsedSeconds() const;
  /// Reads what is available; returns true at end of file (the child has exited or
  /// closed the pipe).
  bool readAvailable();
  /// Kills the child (SIGKILL), for an overrun.
  void kill();
  /// Reaps the child (blocking) and returns its result, with peak memory from rusage.
  InstanceResult finish();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  bool killed_ = false;
  double timeLimit_ = 0;
  bool cpuClock_ = false;
  double startSeconds_ = 0;
  std::string received_;
};

/// With cpuClock: CPU seconds after the limit before the kernel stops the child (SIGXCPU;
/// RLIMIT_CPU counts whole seconds, so the limit + this is rounded up): 0.5 s + 10 %.
double cpuGracePeriod(double timeLimit);

/// Seconds on a monotonic clock.
double monotonicSeconds();

}  // namespace mapf::bench
