#pragma once
// mapf::solve: pick a solver by name, set its parameters, solve under a time limit (the
// tool's `mapf solve --solver NAME --param KEY=VALUE -t SEC`).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

/// Solver parameters by name, as `--param KEY=VALUE` (values are text: "on", "2", "1.5").
using SolverParams = std::map<std::string, std::string>;

/// What a registered solver is, for listings and user interfaces.
struct SolverInfo {
  std::string name;         ///< what mapf::solve takes ("cbs", "cbsh", "ccbs", ...)
  std::string description;  ///< one line
  bool optimal = false;     ///< returns optimal plans for the problem's objective
  std::vector<ParamSpec> params;  ///< its parameters, with defaults
};

/// Every registered solver (the built-in ones are registered on the first call).
std::vector<SolverInfo> solvers();

/// A solver by name with `params` set. Throws std::invalid_argument for an unknown solver,
/// an unknown parameter or a bad value.
std::unique_ptr<Solver> makeSolver(const std::string& name, const SolverParams& params);

/// Solves `problem` with the named solver within `timeLimitSeconds` (> 0) of wall-clock time
/// (preprocessing included) and, when `memoryLimitMegabytes` > 0, within that much resident
/// memory of the process (MiB; 0: unlimited). The result's status says what happened (solved,
/// timeout, infeasible, out_of_memory, error with a message: e.g. the solver refuses a rule
/// or agent it cannot honour). Throws std::invalid_argument for an unknown solver or
/// parameter, a time limit that is not > 0 or a negative memory limit. Agents with shapes
/// need the geometry module registered (mapf::geometry::registerShapedAgents()).
/// A solved plan is checked by the independent validator (mapf::validate) before it is
/// returned: result.validated says it passed; a plan the validator rejects comes back as
/// status error with the finding as its message. Shaped agents are validated only when the
/// geometry module is registered. `progress`, when set, is called with the sum of costs each
/// time an anytime solver (sipp-lns) improves its plan, and once with the final cost for the
/// other solvers (Solver::setProgressCallback).
SolveResult solve(const Problem& problem, const std::string& solver = "cbs",
                  double timeLimitSeconds = 60, const SolverParams& params = {},
                  double memoryLimitMegabytes = 0, const SolveProgressCallback& progress = {});

}  // namespace mapf
