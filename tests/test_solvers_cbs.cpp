#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include <mapf/io/grid_problem.hpp>
#include "io_test_util.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/cbs.hpp>
#include <mapf/solvers/joint_state_search.hpp>
#include <mapf/search/distance_table.hpp>
#include "tiny_grids.hpp"

using namespace mapf;
using mapf::testing::benchmarkData;

namespace {

SolveResult runCbs(const Problem& p, double seconds) {
  CbsSolver cbs;
  return cbs.solve(p, Deadline::in(seconds));
}

// CBS against the joint-state brute force on random small instances of one rule combination.
void compareWithBruteForce(AtTarget atTarget, Objective objective, unsigned seed) {
  std::mt19937 rng(seed);
  int compared = 0, timeouts = 0;
  for (const ConflictSet& forbid : test::allClosedConflictSets()) {
    Rules rules;
    rules.forbidden = forbid;
    rules.atTarget = atTarget;
    rules.objective = objective;
    for (int k = 0; k < 8; ++k) {
      const int agents = 2 + k % 3;
      const int w = agents == 4 ? 3 + k % 2 : 3 + k % 3, h = 3 + (k / 2) % 2;
      Problem p = test::randomGridProblem(rng, w, h, (w * h) / 5, agents, rules);
      // with vertex conflicts allowed, agents may share a source or a target
      if (!forbid.forbids(ConflictKind::Vertex) && k % 4 == 2) p.agents[1].start = p.agents[0].start;
      if (!forbid.forbids(ConflictKind::Vertex) && k % 4 == 3) p.agents[1].goal = p.agents[0].goal;
      const std::string what = "forbid=" + forbid.toString() + " at_target=" +
                               atTargetName(atTarget) + " objective=" + objectiveName(objective) +
                               " instance " + std::to_string(k);
      const SolveResult best = solveJointState(p, Deadline::in(2), 300'000);
      if (best.status == SolveStatus::Error || best.status == SolveStatus::Timeout) continue;
      const SolveResult cbs = runCbs(p, best.status == SolveStatus::Solved ? 0.5 : 0.05);
      if (best.status == SolveStatus::Infeasible) {
        // CBS cannot always prove it: it may only run out of time.
        EXPECT_NE(cbs.status, SolveStatus::Solved) << what;
        continue;
      }
      // Plain CBS is exponential in the gap between the optimum and the root's cost: a rare
      // instance where agents must pass each other in a corridor may exceed the limit.
      if (cbs.status == SolveStatus::Timeout) {
        ++timeouts;
        continue;
      }
      ASSERT_EQ(cbs.status, SolveStatus::Solved) << what << ": " << cbs.message;
      const test::PlanCheck check = test::checkPlan(p, cbs.plan);
      EXPECT_TRUE(check.valid()) << what << ": " << check.problems;
      EXPECT_EQ(check.costs.value(objective), best.costs.value(objective)) << what;
      EXPECT_EQ(cbs.costs.value(objective), best.costs.value(objective)) << what;
      const test::PlanCheck bruteCheck = test::checkPlan(p, best.plan);
      EXPECT_TRUE(bruteCheck.valid()) << what << " (brute force): " << bruteCheck.problems;
      ++compared;
    }
  }
  EXPECT_GE(compared, 80);
  EXPECT_LE(timeouts, 2);
}

}  // namespace

TEST(SolversCbs, MatchesBruteForceStaySoc) {
  compareWithBruteForce(AtTarget::Stay, Objective::SumOfCosts, 1);
}
TEST(SolversCbs, MatchesBruteForceDisappearSoc) {
  compareWithBruteForce(AtTarget::Disappear, Objective::SumOfCosts, 2);
}
TEST(SolversCbs, MatchesBruteForceStayMakespan) {
  compareWithBruteForce(AtTarget::Stay, Objective::Makespan, 3);
}
TEST(SolversCbs, MatchesBruteForceDisappearMakespan) {
  compareWithBruteForce(AtTarget::Disappear, Objective::Makespan, 4);
}

namespace {

SolveResult cbsOn(const Problem& p, double seconds = 5) {
  registerBuiltinSolvers();
  auto s = makeSolver("cbs");
  return s->solve(p, Deadline::in(seconds));
}

void expectSolvedValid(const Problem& p, const SolveResult& r) {
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  const test::PlanCheck check = test::checkPlan(p, r.plan);
  EXPECT_TRUE(check.valid()) << check.problems;
  EXPECT_EQ(check.costs.soc, r.costs.soc);
  EXPECT_EQ(check.costs.makespan, r.costs.makespan);
}

}  // namespace

TEST(SolversCbs, HandMadeRuleCases) {
  // following: B behind A in a corridor waits one step only when following is forbidden
  Problem p = test::gridProblem({"..."}, test::rulesOf("vertex,edge,swapping"));
  test::setAgent(p, 0, 1, 0, 2, 0);
  test::setAgent(p, 1, 0, 0, 1, 0);
  SolveResult r = cbsOn(p);
  expectSolvedValid(p, r);
  EXPECT_EQ(r.costs.soc, 2);
  p.rules = test::rulesOf("vertex,following");
  r = cbsOn(p);
  expectSolvedValid(p, r);
  EXPECT_EQ(r.costs.soc, 3);
  p.rules.objective = Objective::Makespan;
  r = cbsOn(p);
  expectSolvedValid(p, r);
  EXPECT_EQ(r.costs.makespan, 2);

  // rotation of four agents on a 2x2 block: allowed unless cycles are forbidden
  Problem q = test::gridProblem({"..", ".."}, test::rulesOf("vertex,edge,swapping"));
  test::setAgent(q, 0, 0, 0, 1, 0);
  test::setAgent(q, 1, 1, 0, 1, 1);
  test::setAgent(q, 2, 1, 1, 0, 1);
  test::setAgent(q, 3, 0, 1, 0, 0);
  r = cbsOn(q);
  expectSolvedValid(q, r);
  EXPECT_EQ(r.costs.soc, 4);

  // disappear at target lets B pass through A's target
  Problem d = test::gridProblem({"..."}, test::rulesOf("vertex,edge,swapping", AtTarget::Disappear));
  test::setAgent(d, 0, 0, 0, 1, 0);
  test::setAgent(d, 1, 2, 0, 0, 0);
  r = cbsOn(d);
  expectSolvedValid(d, r);
  EXPECT_EQ(r.costs.soc, 4);

  // vertex conflicts allowed (forbid edge only): two agents may share a vertex
  Problem v = test::gridProblem({"A.b", "..."}, test::rulesOf("edge"));
  test::setAgent(v, 1, 2, 1, 0, 0);
  v.agents[0].goal = v.grid->vertexAt(2, 0);
  r = cbsOn(v);
  expectSolvedValid(v, r);
  EXPECT_EQ(r.costs.soc, 2 + 3);
}

TEST(SolversCbs, UnreachableTargetIsInfeasibleAtOnce) {
  Problem p = test::gridProblem({"A@a", "@@@", "B.b"});
  const SolveResult r = cbsOn(p, 30);
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_NE(r.message.find("agent 0"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("unreachable"), std::string::npos) << r.message;
  EXPECT_LT(r.stats.runtimeSeconds, 1.0);
  EXPECT_EQ(r.stats.expanded, 0);
}

TEST(SolversCbs, SharedTargetUnderStayIsInfeasible) {
  Problem p = test::gridProblem({"A.B"});
  p.agents[0].goal = p.agents[1].goal = p.grid->vertexAt(1, 0);
  EXPECT_EQ(cbsOn(p).status, SolveStatus::Infeasible);
  p.rules.atTarget = AtTarget::Disappear;  // the first to arrive leaves: fine
  expectSolvedValid(p, cbsOn(p));
}

TEST(SolversCbs, TimeLimitOnAnUnsolvableInstance) {
  // Four agents reversing their order in a corridor with one side pocket: no plan (joint-astar
  // exhausts the reachable joint states), but CBS cannot prove it: the corridor with the
  // pocket is not a simple path, and its 38416 joint states are beyond the preflight's search.
  Problem p = test::gridProblem({"......", "@@.@@@"});
  for (int i = 0; i < 4; ++i) test::setAgent(p, i, i, 0, 5 - i, 0);
  ASSERT_EQ(solveJointState(p, Deadline::in(10)).status, SolveStatus::Infeasible);
  const Deadline deadline = Deadline::in(0.2);
  const SolveResult r = cbsOn(p, 0.2);
  EXPECT_EQ(r.status, SolveStatus::Timeout);
  EXPECT_GT(r.stats.expanded, 0);
  EXPECT_LT(deadline.elapsedSeconds(), 1.5);  // it stops near its limit
}

TEST(SolversCbs, RefusesFuelObjective) {
  Problem p = test::gridProblem({"A.a"}, test::rulesOf("vertex,edge,swapping", AtTarget::Stay,
                                                       Objective::SumOfFuel));
  const SolveResult r = cbsOn(p);
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.message.find("fuel"), std::string::npos);
}

TEST(SolversCbs, StatisticsAreFilled) {
  Problem p = test::gridProblem({"A..", ".@.", "B.a"});
  p.agents[1].goal = p.grid->vertexAt(2, 0);
  const SolveResult r = cbsOn(p);
  expectSolvedValid(p, r);
  EXPECT_GE(r.stats.generated, 1);
  EXPECT_GE(r.stats.lowLevelSearches, 2);
  EXPECT_GT(r.stats.lowLevelExpanded, 0);
  EXPECT_GE(r.stats.runtimeSeconds, 0);
}

TEST(SolversCbs, SolvesRandom32x32With20Agents) {
  const std::string data = benchmarkData("movingai/");
  const Problem p = loadGridProblem(data + "maps/random-32-32-10.map",
                                    data + "scen-random/random-32-32-10-random-1.scen", 20);
  const SolveResult r = cbsOn(p, 30);
  expectSolvedValid(p, r);
  // each agent needs at least its shortest-path length
  StepGraph g(p.g());
  long long lb = 0;
  for (const Agent& a : p.agents) lb += stepsToTarget(g, a.goal)[a.start];
  EXPECT_GE(r.costs.soc, lb);
}

TEST(SolversCbs, NoAgentsAndOneAgent) {
  Problem none = test::gridProblem({"..."});
  const SolveResult r0 = cbsOn(none);
  ASSERT_EQ(r0.status, SolveStatus::Solved);
  EXPECT_TRUE(r0.plan.paths.empty());
  EXPECT_EQ(r0.costs.soc, 0);
  Problem one = test::gridProblem({"A.a"});
  const SolveResult r1 = cbsOn(one);
  expectSolvedValid(one, r1);
  EXPECT_EQ(r1.costs.soc, 2);
  EXPECT_EQ(r1.stats.expanded, 0);
}

TEST(SolversCbs, TinyTimeLimitOnAHardInstance) {
  const std::string data = benchmarkData("movingai/");
  const Problem p = loadGridProblem(data + "maps/random-32-32-10.map",
                                    data + "scen-random/random-32-32-10-random-1.scen", 150);
  const Deadline deadline = Deadline::in(0.1);
  const SolveResult r = cbsOn(p, 0.1);
  EXPECT_EQ(r.status, SolveStatus::Timeout) << r.message;
  EXPECT_LT(deadline.elapsedSeconds(), 1.0);
}

// Sum of costs against the published optima (SAT encodings; vertex, edge and swapping
// forbidden, stay at target): the rows with at most 10 agents of scenarios 1-3.
TEST(SolversCbs, MatchesPublishedOptimaOnMovingAiSample) {
  const std::string data = benchmarkData("");
  std::ifstream csv(data + "reference/svancaj_sat_optimal_soc_movingai.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);  // header
  std::map<std::string, std::shared_ptr<const Grid>> grids;
  int checked = 0;
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string map, scen, agents, lowerBound, optimum;
    std::getline(fields, map, ',');
    std::getline(fields, scen, ',');
    std::getline(fields, agents, ',');
    std::getline(fields, lowerBound, ',');
    std::getline(fields, optimum, ',');
    const int k = std::stoi(agents);
    const bool sampled = scen.find("-random-1.") != std::string::npos ||
                         scen.find("-random-2.") != std::string::npos ||
                         scen.find("-random-3.") != std::string::npos;
    if (k > 10 || !sampled) continue;
    auto& grid = grids[map];
    if (!grid) grid = loadGrid(data + "movingai/maps/" + map + ".map");
    const std::string scenPath = data + "movingai/scen-random/" + scen;
    const Problem p = makeGridProblem(
        grid, agentsFromScenario(*grid, readMovingAiScenario(scenPath), scenPath, k));
    const SolveResult r = cbsOn(p, 30);
    ASSERT_EQ(r.status, SolveStatus::Solved) << scen << " " << k;
    EXPECT_EQ(r.costs.soc, std::stod(optimum)) << scen << " " << k;
    EXPECT_TRUE(test::checkPlan(p, r.plan).valid()) << scen << " " << k;
    ++checked;
  }
  EXPECT_EQ(checked, 18);
}
