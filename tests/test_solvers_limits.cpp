// Limits that hold: every solver stops near its time limit, preprocessing included (distance
// tables, MDDs, usable subgraphs, conflict tables, the root node), on large bundled maps;
// absurd agent sizes do not hang; cheap proofs of infeasibility (corridors, tiny joint
// spaces); the memory limit stops a search with status OutOfMemory.
//
// Time is never the thing tested, only that the limit holds: each margin is seconds beyond
// the 0.5 s limit, far above what a slow machine needs.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>
#include <utility>

#include <mapf/api/solve.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/joint_state_search.hpp>
#include <mapf/solvers/preflight.hpp>
#include <mapf/solvers/solver.hpp>
#include "tiny_grids.hpp"

using namespace mapf;

namespace {

constexpr double kLimit = 0.5;   // seconds
constexpr double kMargin = 2.0;  // seconds past the limit that still count as stopping at it
// Infeasibility proofs take milliseconds; a loaded machine gets far more for them, so that a
// test of what is proven never fails for want of time.
constexpr double kProofLimit = 20;  // seconds

std::string data(const std::string& rel) { return std::string(MAPF_SOURCE_DIR) + "/" + rel; }

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs `solver` under a kLimit deadline; the wall-clock seconds of the whole call go to
// `seconds` (the solver's own runtime may leave out what it does before looking at its clock).
SolveResult timedSolve(const std::string& solver, const Problem& p, double& seconds,
                       double memoryLimitMb = 0, double limit = kLimit) {
  registerBuiltinSolvers();
  auto s = makeSolver(solver);
  const auto t0 = std::chrono::steady_clock::now();
  const SolveResult r = runSolver(*s, p, Deadline::in(limit).withMemoryLimit(memoryLimitMb));
  seconds = secondsSince(t0);
  ::testing::Test::RecordProperty(solver + "_seconds", std::to_string(seconds));  // in --gtest_output
  return r;
}

// brc202d (481 x 530, 43151 open cells) with 32 neighbours and every agent of its three
// bundled random scenarios whose source and target no earlier agent has: 2583 agents, whose
// distance tables alone take seconds to build.
const Problem& largeProblem() {
  static const Problem p = [] {
    const auto grid = loadGrid(data("data/benchmarks/movingai/maps/brc202d.map"), 32);
    std::vector<Agent> agents;
    std::set<VertexId> sources, targets;
    for (int k = 1; k <= 3; ++k) {
      const std::string scen =
          data("data/benchmarks/movingai/scen-random/brc202d-random-" + std::to_string(k) + ".scen");
      for (const Agent& a : agentsFromScenario(*grid, readMovingAiScenario(scen), scen, -1))
        if (sources.insert(a.start).second && targets.insert(a.goal).second) agents.push_back(a);
    }
    return makeGridProblem(grid, agents, Rules{});
  }();
  return p;
}

class EverySolver : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(EverySolver, StopsNearItsTimeLimitOnALargeMap) {
  const Problem& p = largeProblem();
  ASSERT_GT(p.numAgents(), 2500);
  double seconds = 0;
  const SolveResult r = timedSolve(GetParam(), p, seconds);
  EXPECT_LT(seconds, kLimit + kMargin) << GetParam() << ": " << statusName(r.status);
  // joint-astar refuses so many agents (error); the others run out of time.
  EXPECT_EQ(r.status, GetParam() == "joint-astar" ? SolveStatus::Error : SolveStatus::Timeout)
      << r.message;
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver,
                         ::testing::Values("cbs", "icbs", "cbsh", "icts", "pp", "joint-astar",
                                           "ccbs"));

TEST(SolverLimits, JointAstarLooksAtItsDeadlineWithinOneExpansion) {
  // Eight agents on an 8 x 8 grid: one joint state has up to 6^8 successors.
  Problem p = loadGridProblem(data("data/maps/empty-8-8.map"),
                              data("data/scen/empty-8-8-random-1.scen"), 8);
  p.rules.objective = Objective::SumOfFuel;
  double seconds = 0;
  const SolveResult r = timedSolve("joint-astar", p, seconds);
  EXPECT_EQ(r.status, SolveStatus::Timeout) << r.message;
  EXPECT_LT(seconds, kLimit + kMargin);
}

TEST(SolverLimits, HugeDiscsAreRefusedWithoutScanningTheirCells) {
  // A disc of radius 1e9 fits at no cell: every solver that plans large agents proves at once
  // that no plan exists (before, each clearance test scanned (2e9)^2 cells).
  Problem p = loadGridProblem(data("data/benchmarks/movingai/maps/den520d.map"),
                              data("data/benchmarks/movingai/scen-random/den520d-random-1.scen"),
                              50);
  for (Agent& a : p.agents) a.radius = 1e9;
  for (const std::string solver : {"cbs", "pp", "ccbs"}) {
    // Scanning the cells would take hours.
    double seconds = 0;
    const SolveResult r = timedSolve(solver, p, seconds, 0, kProofLimit);
    EXPECT_EQ(r.status, SolveStatus::Infeasible) << solver << ": " << r.message;
  }
}

TEST(SolverLimits, LargeDiscsStopAtTheDeadlineWhileTheirUsableGraphIsBuilt) {
  // Radius 40 fits in most of an empty 512 x 512 map; each clearance test there scans about
  // 6,900 cells, so the usable subgraph alone takes several seconds.
  GridMap map(512, 512);
  auto grid = std::make_shared<const Grid>(map, 4);
  std::vector<Agent> agents(2);
  agents[0].start = grid->vertexAt(200, 256), agents[0].goal = grid->vertexAt(300, 256);
  agents[1].start = grid->vertexAt(256, 200), agents[1].goal = grid->vertexAt(256, 300);
  for (Agent& a : agents) a.radius = 40;
  const Problem p = makeGridProblem(grid, agents, Rules{});
  for (const std::string solver : {"cbs", "pp", "ccbs"}) {
    double seconds = 0;
    const SolveResult r = timedSolve(solver, p, seconds);
    EXPECT_LT(seconds, kLimit + kMargin) << solver << ": " << statusName(r.status);
  }
}

TEST(SolverLimits, CorridorSwapsAreProvenInfeasible) {
  // 1 x 2: the two agents swap; 1 x 7: they must pass each other. Vertex and swapping
  // conflicts are forbidden (the default), so no plan exists, which CBS alone cannot prove.
  Problem two = test::gridProblem({".."});
  test::setAgent(two, 0, 0, 0, 1, 0);
  test::setAgent(two, 1, 1, 0, 0, 0);
  Problem seven = test::gridProblem({"AB..ba."});
  for (const Problem* p : {&two, &seven})
    for (const std::string solver : {"cbs", "icbs", "cbsh", "icts", "pp", "joint-astar"}) {
      double seconds = 0;
      const SolveResult r = timedSolve(solver, *p, seconds, 0, kProofLimit);
      EXPECT_EQ(r.status, SolveStatus::Infeasible) << solver << ": " << r.message;
    }
  EXPECT_NE(corridorPassing(seven, StepGraph(seven.g())).find("agents 0 and 1"), std::string::npos);
}

TEST(SolverLimits, TheCorridorArgumentKeepsSolvableInstances) {
  auto passing = [](const Problem& p) { return corridorPassing(p, StepGraph(p.g())); };
  auto cbs = [](const Problem& p) {
    double seconds = 0;
    return timedSolve("cbs", p, seconds, 0, kProofLimit).status;
  };
  // Same order at sources and targets.
  const Problem sameOrder = test::gridProblem({"AB..ab"});
  EXPECT_EQ(passing(sameOrder), "");
  EXPECT_EQ(cbs(sameOrder), SolveStatus::Solved);
  // Swapping allowed: they swap.
  const Problem swapping = test::gridProblem({"ba.AB"}, test::rulesOf("vertex,edge"));
  EXPECT_EQ(passing(swapping), "");
  EXPECT_EQ(cbs(swapping), SolveStatus::Solved);
  // A side pocket makes room: the component is not a simple path.
  const Problem pocket = test::gridProblem({"bA..Ba.", "@@@.@@@"});
  EXPECT_EQ(passing(pocket), "");
  EXPECT_EQ(cbs(pocket), SolveStatus::Solved);
  // Disappear-at-target: the agent arriving first leaves the corridor.
  const Problem disappear =
      test::gridProblem({"AB..ba."}, test::rulesOf("vertex,edge,swapping", AtTarget::Disappear));
  EXPECT_EQ(passing(disappear), "");
  EXPECT_EQ(cbs(disappear), SolveStatus::Solved);
  // Agents on two separate corridors are not compared.
  const Problem apart = test::gridProblem({"A.a", "@@@", "b.B"});
  EXPECT_EQ(passing(apart), "");
  EXPECT_EQ(cbs(apart), SolveStatus::Solved);
}

TEST(SolverLimits, TinyJointSpacesAreSearchedWhole) {
  // Under disappear-at-target the corridor argument does not apply; 2 agents on 2 cells have
  // 16 joint states, all searched: no plan.
  Problem p = test::gridProblem({".."}, test::rulesOf("vertex,edge,swapping", AtTarget::Disappear));
  test::setAgent(p, 0, 0, 0, 1, 0);
  test::setAgent(p, 1, 1, 0, 0, 0);
  EXPECT_NE(tinyJointSpaceInfeasible(p, Deadline::in(5)).find("16 joint states"), std::string::npos);
  double seconds = 0;
  EXPECT_EQ(timedSolve("cbs", p, seconds, 0, kProofLimit).status, SolveStatus::Infeasible);
  // A solvable tiny instance is not called infeasible.
  Problem q = test::gridProblem({"A.a"});
  EXPECT_EQ(tinyJointSpaceInfeasible(q, Deadline::in(5)), "");
}

TEST(SolverLimits, MemoryLimitStopsJointAstarWithOutOfMemory) {
  Problem p = loadGridProblem(data("data/maps/empty-8-8.map"),
                              data("data/scen/empty-8-8-random-1.scen"), 8);
  p.rules.objective = Objective::SumOfFuel;  // millions of joint states
  const SolveResult r = mapf::solve(p, "joint-astar", 60, {}, 64);
  EXPECT_EQ(r.status, SolveStatus::OutOfMemory) << r.message;
  EXPECT_STREQ(statusName(r.status), "out_of_memory");
  EXPECT_NE(r.message.find("memory limit of 64 MB"), std::string::npos) << r.message;
  EXPECT_THROW(mapf::solve(p, "joint-astar", 60, {}, -1), std::invalid_argument);
}

TEST(SolverLimits, AMemoryLimitAboveWhatTheSearchNeedsChangesNothing) {
  Problem p = loadGridProblem(data("data/maps/empty-8-8.map"),
                              data("data/scen/empty-8-8-random-1.scen"), 4);
  const SolveResult r = mapf::solve(p, "cbs", 60, {}, 1e6);
  EXPECT_EQ(r.status, SolveStatus::Solved) << r.message;
}

TEST(SolverLimits, DeadlineMemoryBudget) {
  EXPECT_FALSE(Deadline::in(10).withMemoryLimit(1e6).expired());
  const Deadline tiny = Deadline::in(10).withMemoryLimit(1);  // 1 MB: below any process
  EXPECT_TRUE(tiny.expired());
  EXPECT_TRUE(tiny.outOfMemory());
  EXPECT_FALSE(Deadline::in(10).withMemoryLimit(0).outOfMemory());  // 0: no limit
  EXPECT_GT(residentBytes(), 0);
}
