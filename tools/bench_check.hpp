#pragma once
// Every plan a solver returns under `mapf bench` is checked by the independent validator
// (lib/validate) before its instance counts as solved: a benchmark must not count wrong
// plans. The costs written to the CSV are the validator's, and they must agree with the
// solver's own.
#include <optional>
#include <string>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf::bench {

/// Validates `result.plan` for `problem` (discrete plans with the discrete validator, others
/// with the continuous one). Returns why it is rejected (invalid plan, or costs that differ
/// from the solver's by more than 1e-6 relative), or nullopt and the validated costs.
std::optional<std::string> checkSolvedPlan(const Problem& problem, const SolveResult& result,
                                           PlanCosts& validated);

}  // namespace mapf::bench
