#pragma once
// What the property tests need to know of a listed solver beyond mapf::SolverInfo, and how
// they run it.
#include <string>

#include <mapf/api/solve.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf::test {

/// Runs the listed solver `name` (default parameters) on `problem` for at most `seconds`, as
/// the solver returns it: not through mapf::solve, which may check the plan itself, so that
/// the tests see every plan a solver makes. An anytime solver (sipp-lns) is bounded by its
/// iterations instead of using the whole time.
inline SolveResult runListed(const std::string& name, const Problem& problem, double seconds) {
  SolverParams params;
  if (name == "sipp-lns") params["iterations"] = "20";
  const auto solver = makeSolver(name, params);
  return runSolver(*solver, problem, Deadline::in(seconds));
}

/// Solvers whose plans are timed by the edges' lengths over the agents' speeds (continuous
/// time), not by unit steps: their optimum is not the discrete one (ccbs:
/// lib/mapf/solvers/ccbs.hpp; sipp-pp: lib/mapf/solvers/sipp_pp.hpp; sipp-lns:
/// lib/mapf/solvers/sipp_lns.hpp). Every other solver
/// plans unit steps.
inline bool continuousTimeSolver(const std::string& solver) {
  return solver == "ccbs" || solver == "sipp-pp" || solver == "sipp-lns";
}

}  // namespace mapf::test
