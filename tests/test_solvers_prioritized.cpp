#include <gtest/gtest.h>

#include <random>

#include "plan_check.hpp"
#include "random_instances.hpp"
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/joint_state_search.hpp>
#include <mapf/solvers/prioritized.hpp>
#include "tiny_grids.hpp"

using namespace mapf;

namespace {

// A corridor with a pocket under its middle: agent 0 must step into the pocket to let agent 1
// pass. In index order agent 0 goes straight to its target and blocks the corridor for ever.
Problem pocketCorridor() {
  Problem p = test::gridProblem({".....", "@@.@@"});
  test::setAgent(p, 0, 1, 0, 3, 0);
  test::setAgent(p, 1, 4, 0, 0, 0);
  return p;
}

}  // namespace

TEST(SolversPrioritized, IndexOrderCanFailWhereAnotherOrderSucceeds) {
  const Problem p = pocketCorridor();
  const SolveResult first = planPrioritized(p, {0, 1}, Deadline::in(5));
  EXPECT_EQ(first.status, SolveStatus::Error);
  EXPECT_EQ(first.message, "prioritized planning found no plan for agent 1");
  const SolveResult second = planPrioritized(p, {1, 0}, Deadline::in(5));
  ASSERT_EQ(second.status, SolveStatus::Solved) << second.message;
  const test::PlanCheck check = test::checkPlan(p, second.plan);
  EXPECT_TRUE(check.valid()) << check.problems;
  EXPECT_EQ(check.costs.soc, second.costs.soc);
}

TEST(SolversPrioritized, RegisteredWithOrderParameter) {
  registerBuiltinSolvers();
  auto pp = makeSolver("pp");
  ASSERT_TRUE(pp);
  EXPECT_FALSE(pp->optimal());
  const Problem p = pocketCorridor();
  EXPECT_EQ(pp->solve(p, Deadline::in(5)).status, SolveStatus::Error);
  pp->setParam("order", "random");
  bool solvedOnce = false;
  for (int seed = 0; seed < 8 && !solvedOnce; ++seed) {
    pp->setParam("seed", std::to_string(seed));
    const SolveResult r = pp->solve(p, Deadline::in(5));
    if (r.status == SolveStatus::Solved) {
      solvedOnce = true;
      EXPECT_TRUE(test::checkPlan(p, r.plan).valid());
    }
  }
  EXPECT_TRUE(solvedOnce);
  EXPECT_THROW(pp->setParam("order", "backwards"), std::invalid_argument);  // refused when set
  EXPECT_EQ(pp->param("order"), "random");
}

TEST(SolversPrioritized, UnreachableTargetIsInfeasible) {
  const Problem p = test::gridProblem({"A@a", "@@@", "B.b"});
  const SolveResult r = planPrioritized(p, {0, 1}, Deadline::in(5));
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
}

// Every plan PP returns is valid under the rules and never beats the optimum.
TEST(SolversPrioritized, PlansAreValidForEveryRuleCombination) {
  std::mt19937 rng(11);
  int solved = 0;
  for (const ConflictSet& forbid : test::allClosedConflictSets())
    for (AtTarget at : {AtTarget::Stay, AtTarget::Disappear})
      for (Objective obj : {Objective::SumOfCosts, Objective::Makespan, Objective::SumOfFuel}) {
        Rules rules;
        rules.forbidden = forbid;
        rules.atTarget = at;
        rules.objective = obj;
        for (int k = 0; k < 4; ++k) {
          const int agents = 2 + k % 3;
          const Problem p = test::randomGridProblem(rng, 4, 3 + k % 2, 2, agents, rules);
          const std::string what = "forbid=" + forbid.toString() + " at_target=" +
                                   atTargetName(at) + " objective=" + objectiveName(obj) +
                                   " instance " + std::to_string(k);
          std::vector<int> order(agents);
          for (int i = 0; i < agents; ++i) order[i] = i;
          const SolveResult r = planPrioritized(p, order, Deadline::in(2));
          ASSERT_NE(r.status, SolveStatus::Timeout) << what;
          if (r.status != SolveStatus::Solved) continue;
          ++solved;
          const test::PlanCheck check = test::checkPlan(p, r.plan);
          EXPECT_TRUE(check.valid()) << what << ": " << check.problems;
          EXPECT_EQ(check.costs.value(obj), r.costs.value(obj)) << what;
          const SolveResult best = solveJointState(p, Deadline::in(2), 300'000);
          if (best.status == SolveStatus::Solved)
            EXPECT_GE(r.costs.value(obj), best.costs.value(obj)) << what;
          else
            EXPECT_NE(best.status, SolveStatus::Infeasible) << what;
        }
      }
  EXPECT_GE(solved, 150);
}
