// sipp-pp (lib/solvers/sipp_pp.hpp): prioritized planning in continuous time. Every plan goes
// through the independent validator (mapf::validate, which shares no conflict code with the
// solver), discs also through dense sampling (tests/continuous_plan_check.hpp), on 2^k grids,
// roadmaps and scenes, with discs, points, boxes and polygons; then what the priority order
// means (resting agents, restarts), limits, refusals and bad parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fleet_problems.hpp"
#include "continuous_plan_check.hpp"
#include "io_test_util.hpp"
#include "tool_runner.hpp"
#include <mapf/api/solve.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/geometry/ccbs_shapes.hpp>
#include <mapf/geometry/register.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_problem.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/solver.hpp>

using namespace mapf;
using mapf::testing::movingAi;
using mapf::testing::roadmap;
using mapf::testing::benchmarkData;

namespace {

using Params = std::vector<std::pair<std::string, std::string>>;

SolveResult runSippPp(const Problem& p, const Params& params = {}, double seconds = 30) {
  registerBuiltinSolvers();
  geometry::registerShapedAgents();
  auto s = makeSolver("sipp-pp");
  EXPECT_TRUE(s != nullptr);
  for (const auto& [k, v] : params) s->setParam(k, v);
  return runSolver(*s, p, Deadline::in(seconds));
}

bool allPoints(const Problem& p) {
  for (const Agent& a : p.agents)
    if (a.radius != 0 || !a.shape.empty()) return false;
  return true;
}

bool anyShape(const Problem& p) {
  for (const Agent& a : p.agents)
    if (!a.shape.empty()) return true;
  return false;
}

// Solved, and the validator (continuous time, also for points) finds no error, no collision,
// and the costs the solver reports; discs are also sampled (every 0.001 with a few agents,
// 0.02 with many: the validator is the exact check), points' headway checked.
void expectValid(const Problem& p, const SolveResult& r) {
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  ASSERT_EQ(r.plan.paths.size(), p.agents.size());
  ValidateOptions options;
  options.continuous = true;
  const ValidationReport v = validate(p, r.plan, options);
  EXPECT_TRUE(v.valid) << (v.errors.empty() ? "collision" : v.errors.front()) << " ("
                       << v.collisions.size() << " collisions)";
  EXPECT_NEAR(v.soc, r.costs.soc, 1e-6 * std::max(1.0, v.soc));
  EXPECT_NEAR(v.makespan, r.costs.makespan, 1e-6 * std::max(1.0, v.makespan));
  if (!anyShape(p) && !allPoints(p)) {
    EXPECT_EQ(mapf::testing::densePlanCheck(p, r.plan, p.numAgents() <= 10 ? 1e-3 : 2e-2), "");
  }
  if (allPoints(p)) {
    for (size_t i = 0; i < r.plan.paths.size(); ++i)
      for (size_t j = i + 1; j < r.plan.paths.size(); ++j) {
        EXPECT_EQ(mapf::testing::pointHeadwayCheck(r.plan.paths[i], r.plan.paths[j],
                                                   kPointHeadway, 1e-9),
                  "")
            << "agents " << i << ", " << j;
      }
  }
}



const double kDisc = std::sqrt(2.0) / 4;

}  // namespace

TEST(SolversSippPp, GridsOfEveryNeighbourhood) {
  for (int k : {4, 8, 16, 32}) {
    SCOPED_TRACE("neighbourhood " + std::to_string(k));
    const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 60, k, kDisc);
    const SolveResult r = runSippPp(p);
    expectValid(p, r);
    EXPECT_EQ(r.stats.lowLevelSearches >= p.numAgents(), true);
  }
}

TEST(SolversSippPp, ContinuousCbsRoadmaps) {
  for (const std::string set : {"sparse", "dense"}) {
    SCOPED_TRACE(set);
    const std::string dir = "ccbs/Instances/roadmaps/" + set + "/";
    Problem p = loadRoadmapProblem(benchmarkData(dir + "map.xml"), benchmarkData(dir + "1_task.xml"),
                                   set == "sparse" ? 40 : 60);
    for (Agent& a : p.agents) a.radius = kDisc;
    expectValid(p, runSippPp(p));
  }
}

TEST(SolversSippPp, GraphMlLatticeWithTasks) {
  Problem p = loadRoadmapProblem(std::string(MAPF_SOURCE_DIR) + "/data/roadmaps/lattice.graphml",
                                 std::string(MAPF_SOURCE_DIR) + "/data/roadmaps/lattice_tasks.xml");
  ASSERT_GT(p.numAgents(), 1);
  for (double r : {0.0, 0.2}) {
    for (Agent& a : p.agents) a.radius = r;
    expectValid(p, runSippPp(p));
  }
}

TEST(SolversSippPp, ScenesWithTheirShapesAndSpeeds) {
  for (const std::string name : {"warehouse.yaml", "crossing_corridors.yaml", "shelves_3d.yaml"}) {
    SCOPED_TRACE(name);
    const roadmaps::Scene scene =
        roadmaps::readScene(std::string(MAPF_SOURCE_DIR) + "/data/scenes/" + name);
    roadmaps::RoadmapOptions o;
    o.vertices = 200;
    o.seed = 1;
    auto graph = std::make_shared<const Graph>(roadmaps::buildRoadmap(scene, o).graph);
    const Problem p = roadmaps::makeSceneProblem(scene, graph);
    const SolveResult r = runSippPp(p);
    expectValid(p, r);
    if (r.status == SolveStatus::Solved) {
      EXPECT_TRUE(roadmaps::checkObstacles(scene, *graph, r.plan).empty());
    }
  }
}

TEST(SolversSippPp, DiscsOfMixedRadiiAndSpeeds) {
  const double radii[] = {0.15, kDisc, 0.45, 0.25};
  const double speeds[] = {1, 0.5, 2, 1.3};
  for (int k : {8, 16}) {
    Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 40, k, 0);
    for (int a = 0; a < p.numAgents(); ++a) {
      p.agents[a].radius = radii[a % 4];
      p.agents[a].speed = speeds[(a / 4) % 4];
    }
    expectValid(p, runSippPp(p));
  }
  Problem q = loadRoadmapProblem(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
                                 benchmarkData("ccbs/Instances/roadmaps/sparse/1_task.xml"), 30);
  for (int a = 0; a < q.numAgents(); ++a) {
    q.agents[a].radius = 0.5 * radii[a % 4];
    q.agents[a].speed = speeds[(a + 1) % 4];
  }
  expectValid(q, runSippPp(q));
}

TEST(SolversSippPp, BoxesPolygonsAndDiscs) {
  // On a grid (footprints against the blocked cells by the geometry module) and on a roadmap.
  const char* shapes[] = {"box:0.8x0.5", "polygon:-0.3,-0.3;0.4,-0.2;0.1,0.35", "", "box:0.6x0.6@0.7"};
  Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 24, 8, 0.3);
  for (int a = 0; a < p.numAgents(); ++a) p.agents[a].shape = shapes[a % 4];
  for (int a = 0; a < p.numAgents(); ++a) p.agents[a].speed = a % 3 == 0 ? 1.5 : 1;
  expectValid(p, runSippPp(p));

  Problem q = loadRoadmapProblem(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
                                 benchmarkData("ccbs/Instances/roadmaps/sparse/1_task.xml"), 16);
  const char* small[] = {"box:0.5x0.3", "polygon:-0.2,-0.2;0.3,-0.1;0,0.25", "", "box:0.4x0.4@0.3"};
  for (int a = 0; a < q.numAgents(); ++a) {
    q.agents[a].shape = small[a % 4];
    q.agents[a].radius = 0.2;
  }
  expectValid(q, runSippPp(q));
}

TEST(SolversSippPp, PointAgentsKeepTheHeadway) {
  for (int k : {4, 8}) {
    const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 60, k, 0);
    expectValid(p, runSippPp(p));
  }
  // Points beside discs: the headway holds between points, overlap between the others.
  Problem q = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 40, 8, 0);
  for (int a = 0; a < q.numAgents(); a += 3) q.agents[a].radius = 0.3;
  expectValid(q, runSippPp(q));
}

namespace {

// A line 0 - 1 - 2 - 3 - 4 along x, and a bypass 1 - 5 - 6 - 3 above it (y = 1), unit edges
// but the bypass's diagonals.
Problem lineWithBypass(std::vector<Agent> agents) {
  return roadmap({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {1.5, 1}, {2.5, 1}},
                 {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {1, 5}, {5, 6}, {6, 3}}, std::move(agents));
}

}  // namespace

TEST(SolversSippPp, AnAgentRestingAtItsTargetIsAvoided) {
  // Agent 0 goes 4 -> 2 and rests there from t = 2 on; agent 1 goes 0 -> 4, whose shortest
  // path passes vertex 2 at t = 2: planned after agent 0 it takes the bypass.
  const Problem p = lineWithBypass({Agent{4, 2, 0.3, 1}, Agent{0, 4, 0.3, 1}});
  const SolveResult r = runSippPp(p, {{"order", "given"}, {"restarts", "off"}});
  expectValid(p, r);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_DOUBLE_EQ(r.plan.paths[0].back().t, 2);
  std::set<VertexId> visited;
  for (const Waypoint& w : r.plan.paths[1]) visited.insert(w.v);
  EXPECT_EQ(visited.count(2), 0u);
  EXPECT_TRUE(visited.count(5) && visited.count(6));
  EXPECT_GT(r.plan.paths[1].back().t, 4);  // the bypass is longer than the line
}

TEST(SolversSippPp, AnAgentEndsItsPlanOnlyWhenNoEarlierAgentPassesLater) {
  // Agent 0 (planned first) goes 0 -> 4 along the line and passes vertex 3 at t = 3; agent 1
  // goes from 6 (above the line) to 3, which it could reach at t = 1.12. Resting at 3 from
  // then on would meet agent 0 (discs of radius 0.3: in contact while agent 0 is within 0.6
  // of vertex 3, during (2.4, 3.6)), so agent 1 waits and arrives for good at 3.6 or later.
  const Problem p = lineWithBypass({Agent{0, 4, 0.3, 1}, Agent{6, 3, 0.3, 1}});
  const SolveResult r = runSippPp(p, {{"order", "given"}, {"restarts", "off"}});
  expectValid(p, r);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_DOUBLE_EQ(r.plan.paths[0].back().t, 4);
  const double arrival = r.plan.paths[1].back().t;
  EXPECT_GE(arrival, 3.6 - 1e-9);
  // Earliest arrival: moving 6 -> 3 to arrive 0.001 sooner, the discs would meet (sampled).
  const Point a = p.g().position(6), b = p.g().position(3);
  const double d = p.g().distance(6, 3), sooner = arrival - 1e-3;
  bool meet = false;
  for (double t = sooner - d; t <= sooner + 2; t += 1e-4) {
    const double u = std::clamp((sooner - t) / d, 0.0, 1.0);  // fraction of the move left
    const double x1 = b.x + u * (a.x - b.x), y1 = b.y + u * (a.y - b.y);
    const double x0 = std::clamp(t, 0.0, 4.0);  // agent 0 on the line at speed 1
    meet = meet || (x1 - x0) * (x1 - x0) + y1 * y1 < 0.36 - 1e-9;
  }
  EXPECT_TRUE(meet) << "arrival " << arrival;
}

TEST(SolversSippPp, AnAgentAtItsTargetStepsAsideForAnEarlierOne) {
  // Agent 1 starts at its target, vertex 2 of the line, which agent 0 (planned first) passes
  // at t = 2: it steps aside to vertex 7 above it and comes back once agent 0 has gone by
  // (agent 0 is within 0.6 of vertex 2 until t = 2.6).
  const Problem p = roadmap({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {1.5, 1}, {2.5, 1}, {2, 1}},
                            {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {1, 5}, {5, 6}, {6, 3}, {2, 7}},
                            {Agent{0, 4, 0.3, 1}, Agent{2, 2, 0.3, 1}});
  const SolveResult r = runSippPp(p, {{"order", "given"}, {"restarts", "off"}});
  expectValid(p, r);
  ASSERT_EQ(r.status, SolveStatus::Solved);
  bool aside = false;
  for (const Waypoint& w : r.plan.paths[1]) aside = aside || w.v == 7;
  EXPECT_TRUE(aside);
  EXPECT_GE(r.plan.paths[1].back().t, 2.6 - 1e-9);
  EXPECT_GT(r.costs.soc, 4);  // agent 0 alone costs 4, agent 1 alone 0
}

namespace {

// Agent 0 goes from a side vertex 3 above vertex 1 to vertex 1, agent 1 along the line
// 0 -> 1 -> 2. Agent 0 first rests at 1 from t = 1 on, and agent 1 can never pass; agent 1
// first passes 1 at t = 1 and agent 0 follows once it is clear.
Problem blockedByAnEarlyRest() {
  return roadmap({{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {{0, 1}, {1, 2}, {1, 3}},
                 {Agent{3, 1, 0.25, 1}, Agent{0, 2, 0.25, 1}});
}

}  // namespace

TEST(SolversSippPp, RestartsFindAPlanWhenTheGivenOrderFails) {
  const Problem p = blockedByAnEarlyRest();
  const SolveResult fails = runSippPp(p, {{"order", "given"}, {"restarts", "off"}});
  EXPECT_EQ(fails.status, SolveStatus::Error);  // not a proof: another order succeeds
  EXPECT_NE(fails.message.find("agent 1"), std::string::npos) << fails.message;
  EXPECT_NE(fails.message.find("restarts=on"), std::string::npos) << fails.message;
  for (const std::string seed : {"0", "1", "7"}) {
    const SolveResult r = runSippPp(p, {{"order", "given"}, {"restarts", "on"}, {"seed", seed}});
    expectValid(p, r);
    // The given order, then one with the agent that failed (1) first, whatever the seed.
    EXPECT_EQ(r.stats.generated, 2);
  }
  // The longer agent first: longest-first succeeds at once, shortest-first needs a restart.
  const SolveResult longest = runSippPp(p, {{"order", "longest-first"}, {"restarts", "off"}});
  expectValid(p, longest);
  EXPECT_EQ(longest.stats.generated, 1);
  EXPECT_EQ(runSippPp(p, {{"order", "shortest-first"}, {"restarts", "off"}}).status,
            SolveStatus::Error);
  expectValid(p, runSippPp(p));  // the defaults: shortest-first, then restarts
}

TEST(SolversSippPp, OrdersAndSeeds) {
  const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 40, 8, kDisc);
  for (const std::string order : {"given", "shortest-first", "longest-first", "random"})
    expectValid(p, runSippPp(p, {{"order", order}}));
  // A seed fixes the random order: the same plan twice, another seed another order.
  const SolveResult a = runSippPp(p, {{"order", "random"}, {"seed", "3"}});
  const SolveResult b = runSippPp(p, {{"order", "random"}, {"seed", "3"}});
  ASSERT_EQ(a.status, SolveStatus::Solved);
  ASSERT_EQ(b.status, SolveStatus::Solved);
  EXPECT_EQ(a.costs.soc, b.costs.soc);
  ASSERT_EQ(a.plan.paths.size(), b.plan.paths.size());
  for (size_t i = 0; i < a.plan.paths.size(); ++i) {
    ASSERT_EQ(a.plan.paths[i].size(), b.plan.paths[i].size());
    for (size_t k = 0; k < a.plan.paths[i].size(); ++k) {
      EXPECT_EQ(a.plan.paths[i][k].v, b.plan.paths[i][k].v);
      EXPECT_EQ(a.plan.paths[i][k].t, b.plan.paths[i][k].t);
    }
  }
}

TEST(SolversSippPp, InfeasibleOnlyWhenProven) {
  // A target the agent's disc cannot reach: a wall with a gap narrower than the disc.
  GridMap m(5, 3);
  for (int y = 0; y < 3; ++y) m.setBlocked(2, y, y != 1);
  auto grid = std::make_shared<const Grid>(m, 8);
  Problem wall = makeGridProblem(grid, {Agent{grid->vertexAt(0, 1), grid->vertexAt(4, 1), 0.6, 1}});
  SolveResult r = runSippPp(wall);
  EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.message;
  EXPECT_NE(r.message.find("cannot reach"), std::string::npos) << r.message;
  wall.agents[0].radius = 0.4;  // fits through
  expectValid(wall, runSippPp(wall));
  // Overlapping targets, overlapping sources.
  const Problem targets = lineWithBypass({Agent{0, 2, 0.6, 1}, Agent{4, 3, 0.6, 1}});
  r = runSippPp(targets);
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_NE(r.message.find("targets"), std::string::npos) << r.message;
  const Problem sources = lineWithBypass({Agent{0, 4, 0.6, 1}, Agent{1, 6, 0.6, 1}});
  r = runSippPp(sources);
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_NE(r.message.find("sources"), std::string::npos) << r.message;
}

TEST(SolversSippPp, AFleetNoOrderCanPlanEndsAtTheTimeLimit) {
  // Two agents swap the ends of a single edge: every order fails, none is a proof. With two
  // agents both orders are tried, then the run ends (status error).
  std::vector<Point> points{{0, 0}, {1, 0}};
  std::vector<std::pair<int, int>> edges{{0, 1}};
  std::vector<Agent> agents{Agent{0, 1, 0.2, 1}, Agent{1, 0, 0.2, 1}};
  const SolveResult two = runSippPp(roadmap(points, edges, agents));
  EXPECT_EQ(two.status, SolveStatus::Error) << two.message;
  EXPECT_NE(two.message.find("every one of the 2 priority orders failed"), std::string::npos)
      << two.message;
  EXPECT_EQ(two.stats.generated, 2);
  // With six more agents, each resting alone on its own vertex, there are too many orders to
  // try them all: restarts run until the time limit.
  for (int k = 0; k < 6; ++k) {
    points.push_back({10.0 + 3 * k, 10});
    agents.push_back(Agent{2 + k, 2 + k, 0.2, 1});
  }
  const Problem p = roadmap(points, edges, agents);
  const auto t0 = std::chrono::steady_clock::now();
  const SolveResult r = runSippPp(p, {}, 0.5);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, SolveStatus::Timeout) << r.message;
  EXPECT_LT(seconds, 0.5 + 2.0);
  EXPECT_GT(r.stats.generated, 1);
  EXPECT_EQ(runSippPp(p, {{"restarts", "off"}}).status, SolveStatus::Error);
}

TEST(SolversSippPp, StopsNearItsTimeLimitOnALargeMap) {
  // brc202d with 32 neighbours and every agent of its three bundled scenarios whose source
  // and target no earlier agent has (as test_solvers_limits.cpp): far more than 0.5 s of work.
  const auto grid = loadGrid(benchmarkData("movingai/maps/brc202d.map"), 32);
  std::vector<Agent> agents;
  std::set<VertexId> sources, targets;
  for (int k = 1; k <= 3; ++k) {
    const std::string scen = benchmarkData("movingai/scen-random/brc202d-random-" + std::to_string(k) + ".scen");
    for (const Agent& a : agentsFromScenario(*grid, readMovingAiScenario(scen), scen, -1))
      if (sources.insert(a.start).second && targets.insert(a.goal).second) agents.push_back(a);
  }
  for (Agent& a : agents) a.radius = kDisc;
  const Problem p = makeGridProblem(grid, agents, Rules{});
  ASSERT_GT(p.numAgents(), 2500);
  const auto t0 = std::chrono::steady_clock::now();
  const SolveResult r = runSippPp(p, {}, 0.5);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 0.5 + 2.0) << statusName(r.status);
  EXPECT_TRUE(r.status == SolveStatus::Timeout || r.status == SolveStatus::Infeasible)
      << statusName(r.status) << ": " << r.message;
}

TEST(SolversSippPp, RefusesRulesItCannotHonour) {
  Problem p = lineWithBypass({Agent{4, 2, 0.3, 1}, Agent{0, 4, 0.3, 1}});
  p.rules.atTarget = AtTarget::Disappear;
  SolveResult r = runSippPp(p);
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.message.find("stay-at-target"), std::string::npos) << r.message;
  p.rules = Rules{};
  p.rules.forbidden = ConflictSet::parse("vertex,edge");
  r = runSippPp(p);
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.message.find("forbidden conflicts"), std::string::npos) << r.message;
  p.rules = Rules{};
  p.rules.objective = Objective::SumOfFuel;
  r = runSippPp(p);
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.message.find("soc or makespan"), std::string::npos) << r.message;
  p.rules.objective = Objective::Makespan;
  expectValid(p, runSippPp(p));
  p.agents[0].speed = 0;
  EXPECT_EQ(runSippPp(p).status, SolveStatus::Error);
}

TEST(SolversSippPp, ShapesNeedTheGeometryModule) {
  Problem p = lineWithBypass({Agent{4, 2, 0.3, 1}, Agent{0, 4, 0.3, 1}});
  p.agents[1].shape = "box:0.4x0.3";
  registerBuiltinSolvers();
  registerShapedGeometry(nullptr);  // as in a program that does not link the geometry module
  auto s = makeSolver("sipp-pp");
  const SolveResult r = s->solve(p, Deadline::in(5));
  geometry::registerShapedAgents();
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.message.find("geometry module"), std::string::npos) << r.message;
  expectValid(p, runSippPp(p));
}

TEST(SolversSippPp, BadParametersAreRefused) {
  const Problem p = lineWithBypass({Agent{4, 2, 0.3, 1}, Agent{0, 4, 0.3, 1}});
  registerBuiltinSolvers();
  // Refused when set, before anything is solved.
  for (const auto& [key, value] : Params{{"order", "fastest"}, {"order", ""}, {"seed", "-1"},
                                         {"seed", "1.5"}, {"seed", "x"}, {"restarts", "maybe"}}) {
    auto s = makeSolver("sipp-pp");
    EXPECT_THROW(s->setParam(key, value), std::invalid_argument) << key << "=" << value;
  }
  EXPECT_THROW(makeSolver("sipp-pp")->setParam("weight", "2"), std::invalid_argument);
  EXPECT_THROW(mapf::solve(p, "sipp-pp", 5, {{"order", "fastest"}}), std::invalid_argument);
}

TEST(SolversSippPp, ListedAndSolvedByTheTool) {
  bool listed = false;
  for (const SolverInfo& s : solvers())
    if (s.name == "sipp-pp") {
      listed = true;
      EXPECT_FALSE(s.optimal);
      EXPECT_NE(s.description.find("prioritized"), std::string::npos);
      EXPECT_EQ(s.params.size(), 3u);
    }
  EXPECT_TRUE(listed);
  const auto help = mapf::testing::runTool("solve --help", "sipppp_help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("  sipp-pp "), std::string::npos);
  EXPECT_NE(help.out.find("--param order=... (default shortest-first;"), std::string::npos);
  const std::string grid = "-m data/benchmarks/movingai/maps/random-32-32-10.map -a "
                           "data/benchmarks/movingai/scen-random/random-32-32-10-random-1.scen -k 30 "
                           "--neighborhood 16 --radius 0.3 --solver sipp-pp";
  const auto ok = mapf::testing::runTool("solve " + grid + " --stats-json", "sipppp_ok");
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"status\": \"solved\""), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("\"validated\": true"), std::string::npos) << ok.out;
  for (const std::string bad : {"--param order=fastest", "--param seed=-2", "--param restarts=2",
                                "--param colour=red"}) {
    const auto r = mapf::testing::runTool("solve " + grid + " " + bad, "sipppp_bad");
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("parameter"), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(r.out, "") << bad;
  }
  // A scene, with the roadmap the tool builds for it.
  const auto scene = mapf::testing::runTool(
      "solve --scene data/scenes/warehouse.yaml --solver sipp-pp --stats-json", "sipppp_scene");
  EXPECT_EQ(scene.exitCode, 0) << scene.err;
  EXPECT_NE(scene.out.find("\"validated\": true"), std::string::npos) << scene.out;
}
