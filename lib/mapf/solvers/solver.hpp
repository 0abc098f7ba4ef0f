#pragma once
// One entry point for every solver (OMPL's idea): solve(problem, deadline) returns a status,
// a plan and statistics. Solvers are registered by name and declare their parameters by
// name, so the tool and the benchmark set them from strings (--param key=value).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

enum class SolveStatus { Solved, Timeout, Infeasible, Error };
const char* statusName(SolveStatus s);

struct SolveStats {
  long long expanded = 0;   // high-level nodes expanded (low-level for single-level solvers)
  long long generated = 0;  // high-level nodes generated
  long long lowLevelExpanded = 0;
  long long lowLevelSearches = 0;
  double runtimeSeconds = 0;
};

struct SolveResult {
  SolveStatus status = SolveStatus::Error;
  Plan plan;            // set when status == Solved
  PlanCosts costs;      // of `plan`, as the solver computed them
  SolveStats stats;
  std::string message;  // why, when not solved (refused rules, unreachable target, ...)
};

/// The result of a solver that refuses the problem (status Error) with this message.
inline SolveResult refusal(std::string message) {
  SolveResult r;
  r.message = std::move(message);
  return r;
}

/// A named parameter a solver declares: name, default, a one-line description.
struct ParamSpec {
  std::string name;
  std::string defaultValue;
  std::string description;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// Whether this solver returns optimal plans for the problem's objective.
  virtual bool optimal() const = 0;
  virtual SolveResult solve(const Problem& problem, const Deadline& deadline) = 0;

  const std::vector<ParamSpec>& params() const { return specs_; }
  /// Sets a declared parameter; throws std::invalid_argument for unknown names or values.
  void setParam(const std::string& name, const std::string& value);
  std::string param(const std::string& name) const;

 protected:
  void declareParam(std::string name, std::string defaultValue, std::string description);
  bool boolParam(const std::string& name) const;
  double doubleParam(const std::string& name) const;

 private:
  std::vector<ParamSpec> specs_;
  std::map<std::string, std::string> values_;
};

using SolverFactory = std::function<std::unique_ptr<Solver>()>;

/// The registry: every solver registers itself once (see registerBuiltinSolvers).
void registerSolver(const std::string& name, SolverFactory factory);
std::unique_ptr<Solver> makeSolver(const std::string& name);  // null when unknown
std::vector<std::string> solverNames();

}  // namespace mapf
