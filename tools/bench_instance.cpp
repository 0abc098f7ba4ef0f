#include "bench_instance.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "bench_check.hpp"
#include <mapf/solvers/solver.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf::bench {

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

std::atomic<bool> cpuTimeUp{false};
extern "C" void onCpuTimeUp(int) { cpuTimeUp.store(true); }

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Arms a timer on this process's CPU clock (the clock runtime_s is measured with) that
/// sets cpuTimeUp after `seconds`, and a hard limit (SIGXCPU) a little later in case the
/// solver never looks. (ITIMER_PROF would be simpler but runs on a coarser clock that can
/// fire a few percent early.)
void armCpuLimit(double seconds) {
  struct sigaction sa {};
  sa.sa_handler = onCpuTimeUp;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGPROF, &sa, nullptr);
  sigevent ev{};
  ev.sigev_notify = SIGEV_SIGNAL;
  ev.sigev_signo = SIGPROF;
  timer_t timer{};
  if (timer_create(CLOCK_PROCESS_CPUTIME_ID, &ev, &timer) == 0) {  // ends with the child
    itimerspec t{};
    const double at = cpuSeconds() + seconds;
    t.it_value.tv_sec = static_cast<time_t>(at);
    t.it_value.tv_nsec = static_cast<long>((at - std::floor(at)) * 1e9);
    timer_settime(timer, TIMER_ABSTIME, &t, nullptr);
  }
  // SIGXCPU at the soft limit ends the child (reported as timeout). The hard limit stays
  // unlimited so that liftCpuLimit() may lift the soft one again.
  rlimit cpu{};
  getrlimit(RLIMIT_CPU, &cpu);
  const rlim_t soft =
      static_cast<rlim_t>(std::ceil(cpuSeconds() + seconds + cpuGracePeriod(seconds)));
  cpu.rlim_cur = std::min(soft, cpu.rlim_max);
  setrlimit(RLIMIT_CPU, &cpu);
}

/// After the solver has returned: validating its plan is not part of its time.
void liftCpuLimit() {
  rlimit cpu{};
  getrlimit(RLIMIT_CPU, &cpu);
  cpu.rlim_cur = cpu.rlim_max;
  setrlimit(RLIMIT_CPU, &cpu);
}

}  // namespace

double cpuGracePeriod(double timeLimit) { return 0.5 + 0.1 * timeLimit; }

InstanceResult solveInstance(const InstanceSpec& spec) {
  InstanceResult out;
  try {
    std::unique_ptr<Solver> solver = makeSolver(spec.solver);
    if (!solver) {
      out.message = "unknown solver '" + spec.solver + "'";
      return out;
    }
    for (const auto& [k, v] : spec.params) solver->setParam(k, v);
    Problem problem = makeGridProblem(spec.grid, spec.agents, spec.rules);
    problem.mapName = spec.mapName;
    problem.scenName = spec.scenName;

    SolveResult r;
    if (spec.cpuClock) {
      armCpuLimit(spec.timeLimit);
      const double start = cpuSeconds();
      r = solver->solve(problem, Deadline::in(0, &cpuTimeUp));  // no wall limit: CPU only
      out.runtimeSeconds = cpuSeconds() - start;
      liftCpuLimit();
    } else {
      const double start = monotonicSeconds();
      r = solver->solve(problem, Deadline::in(spec.timeLimit));
      out.runtimeSeconds = monotonicSeconds() - start;
    }
    out.expanded = r.stats.expanded;
    out.status = statusName(r.status);
    out.message = r.message;
    if (r.status == SolveStatus::Solved && out.runtimeSeconds > spec.timeLimit) {
      out.status = "timeout";
      out.message = "solved, but after the time limit";
    } else if (r.status == SolveStatus::Solved) {
      PlanCosts costs = r.costs;
      std::optional<std::string> rejected;
      if (spec.validate) rejected = checkSolvedPlan(problem, r, costs);
      if (rejected) {
        out.status = "error";
        out.message = *rejected;
      } else {
        out.soc = costs.soc;
        out.makespan = costs.makespan;
      }
    }
  } catch (const std::exception& e) {
    out.status = "error";
    out.message = e.what();
  }
  return out;
}

namespace {

std::string numberText(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

std::string encodeResult(const InstanceResult& r) {
  std::string message = r.message;
  for (char& c : message)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return r.status + "\t" + (r.soc ? numberText(*r.soc) : "") + "\t" +
         (r.makespan ? numberText(*r.makespan) : "") + "\t" + numberText(r.runtimeSeconds) + "\t" +
         std::to_string(r.expanded) + "\t" + message + "\n";
}

std::optional<InstanceResult> decodeResult(const std::string& text) {
  if (text.empty() || text.back() != '\n') return std::nullopt;
  std::vector<std::string> f;
  std::string cur;
  for (size_t i = 0; i + 1 < text.size(); ++i) {
    if (text[i] == '\t') {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += text[i];
    }
  }
  f.push_back(cur);
  if (f.size() != 6) return std::nullopt;
  InstanceResult r;
  r.status = f[0];
  if (r.status != "solved" && r.status != "timeout" && r.status != "infeasible" &&
      r.status != "error")
    return std::nullopt;
  double v = 0;
  if (!f[1].empty()) {
    if (!parseDouble(f[1], v)) return std::nullopt;
    r.soc = v;
  }
  if (!f[2].empty()) {
    if (!parseDouble(f[2], v)) return std::nullopt;
    r.makespan = v;
  }
  if ((r.status == "solved") != (r.soc && r.makespan)) return std::nullopt;
  if (!parseDouble(f[3], r.runtimeSeconds)) return std::nullopt;
  if (!parseDouble(f[4], v)) return std::nullopt;
  r.expanded = static_cast<long long>(v);
  r.message = f[5];
  return r;
}

ChildInstance::ChildInstance(const InstanceSpec& spec)
    : timeLimit_(spec.timeLimit), cpuClock_(spec.cpuClock) {
  int p[2];
  if (pipe(p) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered may be written twice
  const pid_t parent = getpid();
  startSeconds_ = monotonicSeconds();
  pid_ = fork();
  if (pid_ < 0) {
    close(p[0]);
    close(p[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // die with the benchmark (e.g. on Ctrl-C)
#endif
    if (getppid() != parent) _exit(3);
    const rlimit noCore{0, 0};  // a crashing solver must not litter the sweep with core files
    setrlimit(RLIMIT_CORE, &noCore);
    close(p[0]);
    const std::string line = encodeResult(solveInstance(spec));
    size_t done = 0;
    while (done < line.size()) {
      const ssize_t n = write(p[1], line.data() + done, line.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(4);
      done += static_cast<size_t>(n);
    }
    _exit(0);  // no atexit handlers, no flushing of the parent's buffers
  }
  close(p[1]);
  fd_ = p[0];
  fcntl(fd_, F_SETFD, FD_CLOEXEC);
}

ChildInstance::~ChildInstance() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (fd_ >= 0) close(fd_);
}

double ChildInstance::elapsedSeconds() const { return monotonicSeconds() - startSeconds_; }

bool ChildInstance::readAvailable() {
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;  // end of file, or an error: nothing more will come
    received_.append(buf, static_cast<size_t>(n));
    return false;
  }
}

void ChildInstance::kill() {
  if (pid_ > 0 && !killed_) {
    ::kill(pid_, SIGKILL);
    killed_ = true;
  }
}

InstanceResult ChildInstance::finish() {
  int status = 0;
  struct rusage usage {};
  pid_t got;
  do {
    got = wait4(pid_, &status, 0, &usage);
  } while (got < 0 && errno == EINTR);
  const double elapsed = elapsedSeconds();
  pid_ = -1;
  // The child is gone: whatever it wrote is in the pipe. Non-blocking, in case something
  // the solver started still holds the pipe open.
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
  while (got > 0 && !readAvailable()) {
  }
  const std::optional<InstanceResult> decoded = decodeResult(received_);
  const double cpuUsed =
      static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
      1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  InstanceResult r;
  if (got < 0) {
    r.message = std::string("wait4: ") + std::strerror(errno);
  } else if (decoded && (killed_ || (WIFEXITED(status) && WEXITSTATUS(status) == 0))) {
    r = *decoded;  // (a child killed just after writing its result still counts)
  } else if (killed_) {
    r.status = "timeout";
    r.runtimeSeconds = cpuClock_ ? cpuUsed : elapsed;
    char buf[96];
    std::snprintf(buf, sizeof buf, "killed: still running %.2f s after the time limit",
                  elapsed - timeLimit_);
    r.message = buf;
  } else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) {
    r.status = "timeout";
    r.runtimeSeconds = cpuUsed;
    r.message = "killed: CPU time limit";
  } else if (WIFSIGNALED(status)) {
    r.runtimeSeconds = elapsed;
    r.message = std::string("crashed: ") + strsignal(WTERMSIG(status));
  } else {
    r.runtimeSeconds = elapsed;
    r.message = "the solver process exited with code " +
                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + " without a result";
  }
  // Linux reports ru_maxrss in kilobytes.
  if (got > 0) r.peakMemoryMb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return r;
}

}  // namespace mapf::bench
