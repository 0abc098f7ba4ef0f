#include "bench_check.hpp"

#include <algorithm>
#include <cmath>

#include <mapf/validate/continuous_validator.hpp>
#include <mapf/validate/discrete_validator.hpp>

namespace mapf::bench {

namespace {

std::string agentList(const std::vector<int>& agents) {
  std::string s;
  for (int a : agents) s += (s.empty() ? "" : ", ") + std::to_string(a);
  return s;
}

/// The first thing the validator found, and how many more.
std::string firstProblem(const ValidationReport& r) {
  const size_t total = r.errors.size() + r.conflicts.size() + r.collisions.size();
  std::string first;
  if (!r.errors.empty()) {
    first = r.errors.front();
  } else if (!r.conflicts.empty()) {
    const ConflictReport& c = r.conflicts.front();
    first = std::string(conflictKindName(c.kind)) + " conflict of agents " + agentList(c.agents) +
            " at t = " + std::to_string(c.t);
  } else if (!r.collisions.empty()) {
    const CollisionReport& c = r.collisions.front();
    first = c.kind + " collision of agents " + agentList(c.agents) +
            " from t = " + std::to_string(c.tEnter);
  } else {
    first = "rejected by the validator";
  }
  if (total > 1) first += " (and " + std::to_string(total - 1) + " more)";
  return first;
}

bool near(double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b)); }

}  // namespace

std::optional<std::string> checkSolvedPlan(const Problem& problem, const SolveResult& result,
                                           PlanCosts& validated) {
  const std::optional<DiscretePlan> discrete = toDiscretePlan(result.plan);
  const ValidationReport report =
      discrete ? validateDiscretePlan(problem, *discrete) : validateTimedPlan(problem, result.plan);
  if (!report.valid) return "invalid plan: " + firstProblem(report);
  validated.soc = report.soc;
  validated.makespan = report.makespan;
  validated.fuel = report.fuel;
  if (!near(result.costs.soc, report.soc) || !near(result.costs.makespan, report.makespan))
    return "the solver's costs (soc " + std::to_string(result.costs.soc) + ", makespan " +
           std::to_string(result.costs.makespan) + ") differ from the validator's (soc " +
           std::to_string(report.soc) + ", makespan " + std::to_string(report.makespan) + ")";
  return std::nullopt;
}

}  // namespace mapf::bench
