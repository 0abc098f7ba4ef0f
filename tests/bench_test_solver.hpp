#pragma once
// A stand-in solver for the benchmark tests: it "solves" an instance of up to
// `solve_up_to` agents, reporting as sum of costs and makespan the sum and the maximum of
// the agents' Manhattan distances, without a plan (so run it with --no-validate). It returns
// timeout above that, crashes (abort) at `crash_at` agents, ignores its deadline at
// `hang_at` agents (asleep) and at `busy_at` agents (computing), reports infeasible at
// `infeasible_at` agents, and computes until its deadline expires at `spin_at` agents. With
// `plan=stay` it returns the plan "every agent stays at its source" (invalid); with
// `plan=cbs-lying` CBS's plan with a sum of costs one too high.
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <string>

#include <mapf/solvers/solver.hpp>

namespace mapf::testing {

class BenchTestSolver : public Solver {
 public:
  BenchTestSolver() {
    const ParamDomain count = ParamDomain::integer(0, 1e6);
    declareParam("solve_up_to", "1000", count, "largest agent count solved");
    declareParam("crash_at", "0", count, "abort() at this agent count");
    declareParam("hang_at", "0", count, "ignore the deadline at this agent count");
    declareParam("infeasible_at", "0", count, "report infeasible at this agent count");
    declareParam("spin_at", "0", count, "compute until the deadline at this agent count");
    declareParam("plan", "none", ParamDomain::oneOf({"none", "stay", "cbs-lying"}),
                 "none | stay | cbs-lying");
    declareParam("busy_at", "0", count, "compute forever, ignoring the deadline, at this agent count");
  }
  std::string name() const override { return "bench-test"; }
  std::string description() const override { return "test stand-in"; }
  bool optimal() const override { return false; }

  SolveResult solve(const Problem& p, const Deadline& deadline) override {
    SolveResult r;
    const int n = p.numAgents();
    if (n == static_cast<int>(doubleParam("crash_at"))) std::abort();
    if (n == static_cast<int>(doubleParam("hang_at")))
      for (;;) sleep(1);
    if (n == static_cast<int>(doubleParam("busy_at"))) {
      volatile unsigned long long work = 0;
      for (;;) work = work + 1;  // never looks at the deadline
    }
    if (n == static_cast<int>(doubleParam("spin_at"))) {
      volatile unsigned long long work = 0;
      while (!deadline.expired()) work = work + 1;
      r.status = SolveStatus::Timeout;
      return r;
    }
    if (param("plan") == "cbs-lying") {
      r = makeSolver("cbs")->solve(p, deadline);
      r.costs.soc += 1;
      return r;
    }
    r.stats.expanded = 10 * n;
    if (n == static_cast<int>(doubleParam("infeasible_at"))) {
      r.status = SolveStatus::Infeasible;
      r.message = "test: unreachable target";
      return r;
    }
    if (n > static_cast<int>(doubleParam("solve_up_to")) || deadline.expired()) {
      r.status = SolveStatus::Timeout;
      return r;
    }
    for (const Agent& a : p.agents) {
      const Cell s = p.grid->cellOf(a.start), g = p.grid->cellOf(a.goal);
      const int d = std::abs(s.x - g.x) + std::abs(s.y - g.y);
      r.costs.soc += d;
      if (d > r.costs.makespan) r.costs.makespan = d;
    }
    if (param("plan") == "stay")
      for (const Agent& a : p.agents) r.plan.paths.push_back({Waypoint{0, a.start}});
    r.status = SolveStatus::Solved;
    return r;
  }
};

inline void registerBenchTestSolver() {
  registerSolver("bench-test", [] { return std::make_unique<BenchTestSolver>(); });
}

}  // namespace mapf::testing
