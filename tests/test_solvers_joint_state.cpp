#include <gtest/gtest.h>

#include "plan_check.hpp"
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/joint_state_search.hpp>
#include "tiny_grids.hpp"

using namespace mapf;
using test::gridProblem;
using test::rulesOf;

namespace {
SolveResult brute(const Problem& p) { return solveJointState(p, Deadline::in(5)); }
}  // namespace

TEST(SolversJointState, SwapInACorridorNeedsSwappingAllowed) {
  // agent 0 at (0,0) -> (1,0), agent 1 at (1,0) -> (0,0)
  Problem p = gridProblem({".."}, rulesOf("vertex,edge,swapping"));
  test::setAgent(p, 0, 0, 0, 1, 0);
  test::setAgent(p, 1, 1, 0, 0, 0);
  EXPECT_EQ(brute(p).status, SolveStatus::Infeasible);
  p.rules = rulesOf("vertex");
  const SolveResult r = brute(p);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.soc, 2);
  EXPECT_TRUE(test::checkPlan(p, r.plan).valid());
}

TEST(SolversJointState, FollowingCostsAWaitWhenForbidden) {
  // B follows A along a corridor: B at (0,0) -> (1,0), A at (1,0) -> (2,0)
  Problem p = gridProblem({"..."}, rulesOf("vertex,edge,swapping"));
  test::setAgent(p, 0, 1, 0, 2, 0);
  test::setAgent(p, 1, 0, 0, 1, 0);
  SolveResult r = brute(p);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.soc, 2);
  p.rules = rulesOf("vertex,following");
  r = brute(p);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.soc, 3);
  EXPECT_EQ(r.costs.makespan, 2);
  p.rules.objective = Objective::SumOfFuel;
  r = brute(p);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.fuel, 2);
  EXPECT_TRUE(test::checkPlan(p, r.plan).valid());
}

TEST(SolversJointState, RotationNeedsCyclesAllowed) {
  // four agents on a 2x2 block, each to the next cell clockwise: only a rotation moves them
  Problem p = gridProblem({"AB", "DC"}, rulesOf("vertex,edge,swapping"));
  test::setAgent(p, 0, 0, 0, 1, 0);
  test::setAgent(p, 1, 1, 0, 1, 1);
  test::setAgent(p, 2, 1, 1, 0, 1);
  test::setAgent(p, 3, 0, 1, 0, 0);
  SolveResult r = brute(p);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.soc, 4);
  EXPECT_EQ(r.costs.makespan, 1);
  p.rules = rulesOf("vertex,cycle");
  EXPECT_EQ(brute(p).status, SolveStatus::Infeasible);
}

TEST(SolversJointState, DisappearAtTargetFreesTheWay) {
  // A goes one step right and disappears; B then passes through A's target to the far end
  Problem p = gridProblem({"..."}, rulesOf("vertex,edge,swapping", AtTarget::Stay));
  test::setAgent(p, 0, 0, 0, 1, 0);
  test::setAgent(p, 1, 2, 0, 0, 0);
  EXPECT_EQ(brute(p).status, SolveStatus::Infeasible);
  p.rules.atTarget = AtTarget::Disappear;
  const SolveResult r = brute(p);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.soc, 4);  // A: 1, B: waits once, then 2 moves after A has gone
  EXPECT_TRUE(test::checkPlan(p, r.plan).valid());
}

TEST(SolversJointState, RegisteredAsJointAstar) {
  registerBuiltinSolvers();
  auto s = makeSolver("joint-astar");
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->optimal());
  Problem p = gridProblem({"A.a"});
  const SolveResult r = s->solve(p, Deadline::in(5));
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_EQ(r.costs.soc, 2);
}
