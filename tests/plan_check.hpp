#pragma once
// The tests' independent check of a solver's discrete plan: the project's validator
// (lib/validate/discrete_validator.hpp) and, as a second opinion, a plain loop of the tests'
// own. Both must find the plan valid and agree on its costs; it returns the problems found
// ("" when the plan is valid) and the plan's costs.
#include <string>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>

namespace mapf::test {

struct PlanCheck {
  std::string problems;  // empty: valid
  PlanCosts costs;
  bool valid() const { return problems.empty(); }
};

PlanCheck checkDiscretePlan(const Problem& problem, const DiscretePlan& plan);
/// Same, for a solver's (timed) plan; a plan that is not discrete is a problem.
PlanCheck checkPlan(const Problem& problem, const Plan& plan);

}  // namespace mapf::test
