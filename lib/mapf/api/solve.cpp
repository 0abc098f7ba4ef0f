#include <mapf/api/solve.hpp>

#include <stdexcept>

#include <mapf/api/confirm.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/validate/shaped_validator.hpp>

namespace mapf {

std::vector<SolverInfo> solvers() {
  registerBuiltinSolvers();
  std::vector<SolverInfo> out;
  for (const std::string& name : solverNames()) {
    const auto s = makeSolver(name);
    out.push_back({name, s->description(), s->optimal(), s->params()});
  }
  return out;
}

std::unique_ptr<Solver> makeSolver(const std::string& name, const SolverParams& params) {
  registerBuiltinSolvers();
  auto solver = makeSolver(name);
  if (!solver) {
    std::string known;
    for (const std::string& n : solverNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown solver '" + oneLine(name) + "' (known: " + known + ")");
  }
  for (const auto& [key, value] : params) solver->setParam(key, value);
  return solver;
}

SolveResult solve(const Problem& problem, const std::string& solver, double timeLimitSeconds,
                  const SolverParams& params, double memoryLimitMegabytes,
                  const SolveProgressCallback& progress) {
  if (!(timeLimitSeconds > 0)) throw std::invalid_argument("the time limit must be > 0 seconds");
  if (!(memoryLimitMegabytes >= 0))
    throw std::invalid_argument("the memory limit must be >= 0 MB (0: unlimited)");
  auto s = makeSolver(solver, params);
  s->setProgressCallback(progress);
  const Deadline deadline = Deadline::in(timeLimitSeconds).withMemoryLimit(memoryLimitMegabytes);
  SolveResult result = runSolver(*s, problem, deadline);
  // Shapes are validated by the geometry module; without it the plan stays unvalidated.
  if (result.status == SolveStatus::Solved && (!anyShapedAgent(problem) || shapedValidator()))
    confirmWithValidator(result, validate(problem, result.plan));
  return result;
}

}  // namespace mapf
