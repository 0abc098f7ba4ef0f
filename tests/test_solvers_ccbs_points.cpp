// CCBS with point agents under the headway rule of model/point_agents.hpp: the two instances
// that ran for ever when points were kept apart by a tiny distance (a T-shaped grid and a
// head-on swap on a lattice roadmap), against hand-derived optima; and, on random 4-neighbour
// grids at speed 1, ccbs never costing more than cbs (every CBS plan keeps the headway).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "continuous_plan_check.hpp"
#include "io_test_util.hpp"
#include <mapf/geometry/ccbs_shapes.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/io/instance.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/solver.hpp>
#include <mapf/validate/continuous_validator.hpp>

using namespace mapf;
using mapf::testing::sourceDir;

// The optima below are worked out for a headway of one time unit.
static_assert(kPointHeadway == 1, "tests/test_solvers_ccbs_points.cpp assumes kPointHeadway = 1");

namespace {

// Generous limits: the tests check what is solved, never how fast.
constexpr double kLimit = 30;

SolveResult run(const std::string& solver, const Problem& p,
                std::vector<std::pair<std::string, std::string>> params = {}) {
  registerBuiltinSolvers();
  auto s = makeSolver(solver);
  EXPECT_TRUE(s != nullptr);
  for (auto& [k, v] : params) s->setParam(k, v);
  return s->solve(p, Deadline::in(kLimit));
}

void expectValid(const Problem& p, const SolveResult& r) {
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  const ValidationReport v = validateTimedPlan(p, r.plan);
  EXPECT_TRUE(v.valid) << (v.errors.empty() ? "collision" : v.errors.front());
  EXPECT_NEAR(v.soc, r.costs.soc, 1e-9);
  EXPECT_EQ(mapf::testing::densePlanCheck(p, r.plan), "");
}

const std::vector<std::vector<std::pair<std::string, std::string>>> kConfigs = {
    {},
    {{"disjoint_splitting", "off"}, {"bypass", "off"}},
    {{"cardinal", "off"}, {"heuristic", "off"}},
    {{"target", "off"}, {"full_delay", "off"}},
};

}  // namespace

// tests/data/points/t_grid.map: the top row a - b - c and below b a dead end d. Agent 0 goes
// a -> c, agent 1 c -> a. Optimum 7 = 6 + kPointHeadway, derived by hand: each must leave its
// source before the other arrives there to stay, so they cannot both stay in the top row (on
// a - b or b - c they would meet head-on, or one would reach its target while the other is
// still there); one of them, D, steps into d: D walks its source - b - d - b - target, at
// least 4. The other, O, cannot pass b before D does (D would then have to come up the edge
// O is on, or wait at its source, which is O's target), so O is at b at least kPointHeadway
// after D's first visit there (at 1 or later): O arrives at b at 2 or later and at its target
// at 3 or later. 4 + 3 = 7, and D = agent 1 with agent 0 waiting 1 at a attains it.
TEST(SolversCcbsPoints, TShapedGridSwap) {
  const Problem p = readInstance(sourceDir() + "/tests/data/points/t_grid.json");
  ASSERT_EQ(p.agents.size(), 2u);
  for (const auto& params : kConfigs) {
    const SolveResult r = run("ccbs", p, params);
    expectValid(p, r);
    EXPECT_NEAR(r.costs.soc, 6 + kPointHeadway, 1e-9);
  }
  // The same optimum as discrete CBS's (its unit steps keep the headway; see the last test).
  const SolveResult cbs = run("cbs", p);
  ASSERT_EQ(cbs.status, SolveStatus::Solved);
  EXPECT_NEAR(cbs.costs.soc, 7, 1e-9);
}

// data/roadmaps/lattice.graphml (a 4 x 3 unit lattice) with agents 4 -> 7 and 7 -> 4, the two
// ends of the middle row. Optimum 8, by hand: two points that both stay in the middle row
// (a path) meet, so one leaves it: its walk goes up or down and back, at least 3 + 2 = 5;
// the other walks at least 3. A detour along the bottom row (7 - 3 - 2 - 1 - 0 - 4) and the
// straight row meet only at the ends, 3 and 5 apart in time: 8 is attained.
TEST(SolversCcbsPoints, LatticeHeadOnSwap) {
  const Problem p = loadRoadmapProblem(sourceDir() + "/data/roadmaps/lattice.graphml",
                                       sourceDir() + "/tests/data/points/lattice_swap_tasks.xml");
  ASSERT_EQ(p.agents.size(), 2u);
  for (const auto& params : kConfigs) {
    const SolveResult r = run("ccbs", p, params);
    expectValid(p, r);
    EXPECT_NEAR(r.costs.soc, 8, 1e-9);
  }
}

TEST(SolversCcbsPoints, PointsKeepTheHeadwayBesideAShapedAgent) {
  // The lattice swap with a 0.4 x 0.4 box crossing the top row (8 -> 11) at the same time:
  // with a shape in the problem the pairs of points go through the shapes' geometry, and keep
  // their headway there too. The points detour along the bottom row (8 as above) and the box
  // goes straight (3), a unit from the middle row: 11.
  geometry::registerCcbsShapes();
  Problem p = loadRoadmapProblem(sourceDir() + "/data/roadmaps/lattice.graphml",
                                 sourceDir() + "/tests/data/points/lattice_swap_tasks.xml");
  Agent box{8, 11, geometry::parseShapeSpec("box:0.4x0.4").boundingRadius(), 1};
  box.shape = "box:0.4x0.4";
  p.agents.push_back(box);
  const SolveResult r = run("ccbs", p);
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  const ValidationReport v = geometry::validateShapedPlan(p, r.plan);
  EXPECT_TRUE(v.valid) << (v.errors.empty() ? "collision" : v.errors.front());
  EXPECT_EQ(
      mapf::testing::pointHeadwayCheck(r.plan.paths[0], r.plan.paths[1], kPointHeadway, 1e-9), "");
  EXPECT_NEAR(r.costs.soc, 11, 1e-9);
}

TEST(SolversCcbsPoints, FollowingAtTheHeadwayIsAllowed) {
  // A corridor 0 - 1 - 2 - 3 - 4: agent 0 from 1 to 4, agent 1 from 0 to 3, same direction.
  // Both go at once: they are one unit (one time unit) apart everywhere, exactly the
  // headway, so soc 3 + 3 = 6 without a wait.
  auto g = std::make_shared<Graph>(2);
  for (int x = 0; x < 5; ++x) g->addVertex({double(x), 0, 0});
  for (int x = 0; x + 1 < 5; ++x) g->addEdge(x, x + 1), g->addEdge(x + 1, x);
  Problem p = makeGraphProblem(g, {Agent{1, 4, 0, 1}, Agent{0, 3, 0, 1}});
  SolveResult r = run("ccbs", p);
  expectValid(p, r);
  EXPECT_NEAR(r.costs.soc, 6, 1e-9);
  // At speed 2 the follower would catch up: started at s it is at x in [1, 3] at s + x / 2,
  // the leader at x - 1, so the gap s + 1 - x / 2 is smallest at vertex 3 (where the leader
  // passes at t = 2): s >= 1.5, and the follower still arrives at t = 3.
  p.agents[1].speed = 2;
  r = run("ccbs", p);
  expectValid(p, r);
  EXPECT_NEAR(r.costs.soc, 3 + 3, 1e-9);
}

TEST(SolversCcbsPoints, NeverWorseThanCbsOnFourNeighbourGrids) {
  // Point agents at speed 1 on 4-neighbour grids: every CBS plan (unit moves, no vertex, edge
  // or swapping conflict) keeps the headway of 1, so the continuous optimum is at most the
  // discrete one. Random 5 x 5 maps with 20% obstacles and 4 agents.
  std::mt19937 rng(12);
  int compared = 0;
  for (int inst = 0; inst < 12; ++inst) {
    GridMap m(5, 5);
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 5; ++x)
        m.setBlocked(x, y, std::uniform_int_distribution<int>(0, 99)(rng) < 20);
    auto grid = std::make_shared<const Grid>(m, 4);
    if (grid->graph().numVertices() < 10) continue;
    std::uniform_int_distribution<int> pick(0, grid->graph().numVertices() - 1);
    std::vector<Agent> agents;
    std::vector<VertexId> used;
    for (int tries = 0; agents.size() < 4 && tries < 100; ++tries) {
      Agent a{pick(rng), pick(rng), 0, 1};
      bool clash = a.start == a.goal;
      for (VertexId u : used) clash = clash || u == a.start || u == a.goal;
      if (clash) continue;
      used.push_back(a.start);
      used.push_back(a.goal);
      agents.push_back(a);
    }
    const Problem p = makeGridProblem(grid, agents);
    const SolveResult cbs = run("cbs", p);
    if (cbs.status != SolveStatus::Solved) continue;  // infeasible (a walled-in agent)
    // The CBS plan is valid in continuous time.
    EXPECT_TRUE(validateTimedPlan(p, cbs.plan).valid) << "instance " << inst;
    const SolveResult ccbs = run("ccbs", p);
    expectValid(p, ccbs);
    EXPECT_LE(ccbs.costs.soc, cbs.costs.soc + 1e-9) << "instance " << inst;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}
