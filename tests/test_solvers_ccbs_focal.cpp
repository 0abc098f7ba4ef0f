// Bounded-suboptimal CCBS (--param w=W, lib/mapf/solvers/ccbs.hpp): every plan goes through
// the independent validator (mapf::validate), its cost is within w of the optimal ccbs cost,
// and its reported lower bound is at most the optimum and at most its cost. Also the parts:
// the focal list (lib/mapf/search/focal_list.hpp) and the continuous conflict avoidance
// table (lib/mapf/continuous/conflict_avoidance.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "io_test_util.hpp"
#include "random_instances.hpp"
#include "scratch_path.hpp"
#include "tool_runner.hpp"
#include <mapf/api/validate.hpp>
#include <mapf/continuous/conflict_avoidance.hpp>
#include <mapf/geometry/register.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/search/focal_list.hpp>
#include <mapf/solvers/ccbs_group_bound.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/solver.hpp>

using namespace mapf;
using mapf::testing::benchmarkData;

namespace {

// A safety net, not a measure: the searches take seconds at most, and a loaded machine under
// the sanitizers must never fail them for want of time.
constexpr double kEnough = 300;  // seconds
constexpr double kEps = 1e-6;
const double kRadius = std::sqrt(2.0) / 4;

SolveResult runCcbs(const Problem& p, const std::string& w,
                    std::vector<std::pair<std::string, std::string>> params = {}) {
  registerBuiltinSolvers();
  geometry::registerShapedAgents();
  auto s = makeSolver("ccbs");
  EXPECT_TRUE(s != nullptr);
  if (!w.empty()) s->setParam("w", w);
  for (auto& [k, v] : params) s->setParam(k, v);
  return s->solve(p, Deadline::in(kEnough));
}

// `r` (run with bound w) is valid and within the bounds of the optimal run `opt`.
void expectBounded(const Problem& p, double w, const SolveResult& opt, const SolveResult& r) {
  ASSERT_EQ(opt.status, SolveStatus::Solved) << opt.message;
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  const ValidationReport report = validate(p, r.plan);
  EXPECT_TRUE(report.valid) << (report.errors.empty() ? "collisions" : report.errors.front());
  const Objective obj = p.rules.objective;
  const double optimum = opt.costs.value(obj), cost = r.costs.value(obj);
  EXPECT_NEAR(obj == Objective::Makespan ? report.makespan : report.soc, cost, kEps)
      << "the solver's own costs";
  EXPECT_GE(cost, optimum - kEps) << "better than the optimum";
  EXPECT_LE(cost, w * optimum + kEps) << "w = " << w;
  ASSERT_TRUE(std::isfinite(r.stats.lowerBound));
  EXPECT_LE(r.stats.lowerBound, optimum + kEps) << "w = " << w;
  EXPECT_LE(r.stats.lowerBound, cost + kEps) << "w = " << w;
  EXPECT_LE(cost, w * r.stats.lowerBound + kEps) << "w = " << w;
}

// The optimal run, checked itself: valid, its lower bound its cost.
SolveResult optimalRun(const Problem& p) {
  SolveResult opt = runCcbs(p, "");
  if (opt.status == SolveStatus::Solved) {
    EXPECT_TRUE(validate(p, opt.plan).valid);
    EXPECT_NEAR(opt.stats.lowerBound, opt.costs.value(p.rules.objective), kEps);
  }
  return opt;
}

// Every bound in `ws` against the optimum; true when the problem has a plan. A problem that
// has none (random ones may overlap at their ends) has none under any bound either.
bool expectBoundedForAll(const Problem& p, std::vector<double> ws = {1.05, 1.5, 3}) {
  const SolveResult opt = optimalRun(p);
  EXPECT_TRUE(opt.status == SolveStatus::Solved || opt.status == SolveStatus::Infeasible)
      << statusName(opt.status) << ": " << opt.message;
  // The prioritized root with and without its LNS incumbent, and ECBS's root.
  const std::vector<std::vector<std::pair<std::string, std::string>>> roots = {
      {}, {{"incumbent", "off"}}, {{"prioritized_root", "off"}}};
  for (double w : ws)
    for (const auto& root : roots) {
      SCOPED_TRACE("w = " + std::to_string(w) + (root.empty() ? "" : ", " + root[0].first + "=off"));
      const SolveResult r = runCcbs(p, std::to_string(w), root);
      if (opt.status == SolveStatus::Solved)
        expectBounded(p, w, opt, r);
      else
        EXPECT_EQ(r.status, opt.status) << r.message;
    }
  return opt.status == SolveStatus::Solved;
}

Problem denseGrid(int agents, int neighborhood, Objective obj = Objective::SumOfCosts) {
  Problem p = loadGridProblem(benchmarkData("movingai/maps/random-32-32-10.map"),
                              benchmarkData("movingai/scen-random/random-32-32-10-random-1.scen"),
                              agents, neighborhood);
  for (Agent& a : p.agents) a.radius = kRadius;
  p.rules.objective = obj;
  return p;
}

}  // namespace

TEST(SolversCcbsFocal, WithinTheBoundOnAGridOfEightNeighbours) {
  for (Objective obj : {Objective::SumOfCosts, Objective::Makespan}) {
    SCOPED_TRACE(objectiveName(obj));
    expectBoundedForAll(denseGrid(14, 8, obj));
  }
}

TEST(SolversCcbsFocal, WithinTheBoundOnRandomGridsWithSpeedsAndRadii) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> speed(0.5, 2), radius(0.1, 0.45);
  int solved = 0;
  for (int round = 0; round < 8; ++round) {
    const int k = round % 2 ? 16 : 8;
    Problem p = test::randomGridProblem(rng, 7, 7, 6, 5, Rules{}, k);
    for (Agent& a : p.agents) a.radius = radius(rng), a.speed = speed(rng);
    if (round == 3) p.agents[0].radius = 0;  // a point among discs
    SCOPED_TRACE("round " + std::to_string(round));
    solved += expectBoundedForAll(p);
  }
  EXPECT_GE(solved, 5);
}

TEST(SolversCcbsFocal, WithinTheBoundOnRandomRoadmaps) {
  std::mt19937 rng(77);
  int solved = 0;
  for (int round = 0; round < 8; ++round) {
    Problem p = test::randomRoadmapProblem(rng, 14, 10, 5, Rules{}, round == 7 ? 3 : 2, 5);
    for (Agent& a : p.agents) a.radius = 0.25;
    if (round % 3 == 1) p.rules.objective = Objective::Makespan;
    SCOPED_TRACE("round " + std::to_string(round));
    solved += expectBoundedForAll(p);
  }
  EXPECT_GE(solved, 4);
}

TEST(SolversCcbsFocal, WithinTheBoundOnContinuousCbsFiles) {
  const std::string dir = benchmarkData("ccbs/Examples/");
  expectBoundedForAll(loadCcbsProblem(dir + "roadmap.xml", dir + "roadmap_task.xml"));
  expectBoundedForAll(loadCcbsProblem(dir + "grid_map.xml", dir + "grid_task.xml", 8));
}

TEST(SolversCcbsFocal, WithinTheBoundWithShapes) {
  std::mt19937 rng(9);
  const char* shapes[] = {"box:0.8x0.5@0.3", "polygon:-0.3,-0.3;0.35,-0.2;0,0.4", "disc:0.3",
                          "box:0.6x0.6"};
  int solved = 0;
  for (int round = 0; round < 4; ++round) {
    Problem p = test::randomGridProblem(rng, 6, 6, 4, 4, Rules{}, round % 2 ? 16 : 8);
    for (size_t a = 0; a < p.agents.size(); ++a) {
      p.agents[a].shape = shapes[(a + round) % 4];
      p.agents[a].speed = 1 + 0.25 * static_cast<double>(a);
    }
    SCOPED_TRACE("round " + std::to_string(round));
    solved += expectBoundedForAll(p, {1.2, 2});
  }
  EXPECT_GE(solved, 2);
}

TEST(SolversCcbsFocal, WOneIsTheOptimalSearchUnchanged) {
  // Setting w = 1 is the default: the same plan, found with the same effort.
  const Problem p = denseGrid(12, 8);
  const SolveResult byDefault = runCcbs(p, ""), one = runCcbs(p, "1");
  ASSERT_EQ(byDefault.status, SolveStatus::Solved);
  ASSERT_EQ(one.status, SolveStatus::Solved);
  EXPECT_EQ(one.stats.expanded, byDefault.stats.expanded);
  EXPECT_EQ(one.stats.generated, byDefault.stats.generated);
  EXPECT_EQ(one.stats.lowLevelExpanded, byDefault.stats.lowLevelExpanded);
  EXPECT_EQ(one.costs.soc, byDefault.costs.soc);
  ASSERT_EQ(one.plan.paths.size(), byDefault.plan.paths.size());
  for (size_t a = 0; a < one.plan.paths.size(); ++a) {
    ASSERT_EQ(one.plan.paths[a].size(), byDefault.plan.paths[a].size());
    for (size_t k = 0; k < one.plan.paths[a].size(); ++k) {
      EXPECT_EQ(one.plan.paths[a][k].v, byDefault.plan.paths[a][k].v);
      EXPECT_EQ(one.plan.paths[a][k].t, byDefault.plan.paths[a][k].t);
    }
  }
  EXPECT_EQ(one.stats.lowerBound, one.costs.soc);
}

TEST(SolversCcbsFocal, ABoundAboveOneExpandsFewerNodes) {
  // Behaviour, not speed: the high-level nodes each search expands, from ECBS's root (the
  // prioritized one expands none here: the next test), against the optimal search with the
  // low level's plain tie-breaking.
  const Problem p = denseGrid(29, 8);
  const SolveResult opt = runCcbs(p, "", {{"conflict_avoidance", "off"}});
  const SolveResult focal = runCcbs(p, "1.5", {{"prioritized_root", "off"}});
  expectBounded(p, 1.5, opt, focal);
  EXPECT_GT(opt.stats.expanded, 30);
  EXPECT_LT(focal.stats.expanded * 5, opt.stats.expanded);
}

TEST(SolversCcbsFocal, APrioritizedPlanWithinTheBoundIsTheAnswer) {
  // 29 discs on random-32-32-10: prioritized planning's plan costs less than 1.5 times the
  // agents' shortest times, so the search returns it without expanding a node, with that sum
  // as its bound; ECBS's root (prioritized_root=off) has conflicts to split.
  const Problem p = denseGrid(29, 8);
  const SolveResult opt = runCcbs(p, "");
  const SolveResult whole = runCcbs(p, "1.5"), ecbs = runCcbs(p, "1.5", {{"prioritized_root", "off"}});
  expectBounded(p, 1.5, opt, whole);
  expectBounded(p, 1.5, opt, ecbs);
  EXPECT_EQ(whole.stats.expanded, 0);
  EXPECT_GT(ecbs.stats.expanded, 0);
  double shortest = 0;  // each agent alone
  for (const Agent& a : p.agents) {
    Problem alone = p;
    alone.agents = {a};
    const SolveResult r = runCcbs(alone, "");
    ASSERT_EQ(r.status, SolveStatus::Solved);
    shortest += r.costs.soc;
  }
  EXPECT_NEAR(whole.stats.lowerBound, shortest, kEps);
  EXPECT_LT(whole.stats.lowerBound, opt.costs.soc);
}

TEST(SolversCcbsFocal, TheIncumbentReachesTheBoundBeforeTheSearch) {
  // 15 discs on Continuous-CBS's sparse roadmap at w = 1.02: prioritized planning's plan costs
  // more than 1.02 times the agents' shortest times, LNS improves it in turns with the search,
  // and after a few steps it costs less than 1.02 times the search's lower bound; without the
  // incumbent the search expands more nodes to find a plan within the bound.
  const std::string dir = benchmarkData("ccbs/Instances/roadmaps/sparse/");
  Problem p = loadCcbsProblem(dir + "map.xml", dir + "1_task.xml");
  p.agents.resize(15);
  for (Agent& a : p.agents) a.radius = kRadius;
  const SolveResult opt = optimalRun(p);
  const SolveResult lns = runCcbs(p, "1.02"), search = runCcbs(p, "1.02", {{"incumbent", "off"}});
  expectBounded(p, 1.02, opt, lns);
  expectBounded(p, 1.02, opt, search);
  EXPECT_GT(lns.stats.iterations, 0);
  EXPECT_GE(lns.stats.initialSoc, lns.costs.soc - kEps);  // (the prioritized plan, improved)
  EXPECT_LT(lns.stats.expanded, search.stats.expanded);
  // Each step replans a neighbourhood from a fixed seed: the same run twice.
  const SolveResult again = runCcbs(p, "1.02");
  EXPECT_EQ(again.costs.soc, lns.costs.soc);
  EXPECT_EQ(again.stats.iterations, lns.stats.iterations);
}

TEST(SolversCcbsFocal, TheGroupBoundOfTwoAgentsIsTheirOptimum) {
  // Agents 1 and 10 of the sparse roadmap's task 1 need about 18.4 more together than their
  // shortest times. With w barely above 1 the prioritized plan is above the bound, so the
  // incumbent and the group bound run: the pair's own optimum is the root's bound, so the
  // reported lower bound is the optimum itself, reached sooner than by the search alone
  // (which needs more nodes to raise its bound to where the plan is within it).
  const std::string dir = benchmarkData("ccbs/Instances/roadmaps/sparse/");
  Problem p = loadCcbsProblem(dir + "map.xml", dir + "1_task.xml");
  p.agents = {p.agents[1], p.agents[10]};
  for (Agent& a : p.agents) a.radius = kRadius;
  const SolveResult opt = optimalRun(p);
  const SolveResult groups = runCcbs(p, "1.0001"),
                    plain = runCcbs(p, "1.0001", {{"group_bound", "off"}});
  expectBounded(p, 1.0001, opt, groups);
  expectBounded(p, 1.0001, opt, plain);
  EXPECT_GE(groups.stats.iterations, 0) << "the incumbent ran";
  EXPECT_NEAR(groups.stats.lowerBound, opt.costs.soc, 1e-6);
  EXPECT_LT(groups.stats.expanded, plain.stats.expanded);
}

TEST(SolversCcbsFocal, TheGroupBoundIsAtMostTheOptimum) {
  // The first agents of the two pinned sparse-roadmap tasks, w near 1: the incumbent and the
  // group bound run on every one, and the bound each run reports (the root's at least) is
  // never above the optimum.
  const std::string dir = benchmarkData("ccbs/Instances/roadmaps/sparse/");
  struct Case {
    std::string task;
    int agents;
    double w;
  };
  for (const Case& c : std::vector<Case>{{"1_task.xml", 10, 1.0001},
                                         {"1_task.xml", 12, 1.0001},
                                         {"1_task.xml", 15, 1.0001},
                                         {"3_task.xml", 20, 1.01}}) {
    SCOPED_TRACE(c.task + ", " + std::to_string(c.agents) + " agents");
    Problem p = loadCcbsProblem(dir + "map.xml", dir + c.task);
    p.agents.resize(c.agents);
    for (Agent& a : p.agents) a.radius = kRadius;
    const SolveResult opt = optimalRun(p);
    const SolveResult r = runCcbs(p, std::to_string(c.w));
    expectBounded(p, c.w, opt, r);
    EXPECT_GE(r.stats.iterations, 0) << "the incumbent ran";
  }
}

TEST(SolversCcbsFocal, GroupsArePairsMatchedHeaviestFirstThenUnions) {
  // Pair deltas: (0,1) 5, (1,2) 7, (2,3) 4, (0,3) 1, (4,5) not found. Matching: (1,2), then
  // (0,3). Unions, heaviest pair first: (1,2) is one group; (0,1) joins {0,3} and {1,2},
  // whose delta (given: 20 for four agents) beats 7 + 1.
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {4, 5}};
  std::vector<std::vector<int>> asked;
  const auto delta = [&](const std::vector<int>& g) {
    asked.push_back(g);
    if (g.size() > 2) return g.size() == 4 ? 20.0 : -1.0;
    const int a = g[0], b = g[1];
    if (a == 4) return -1.0;
    return a == 0 && b == 1 ? 5.0 : a == 1 ? 7.0 : a == 2 ? 4.0 : 1.0;
  };
  const Deadline d = Deadline::in(kEnough);
  GroupBoundOptions o;
  EXPECT_DOUBLE_EQ(groupBound(6, pairs, delta, d, o), 20.0);
  // With groups of at most 2 agents, the matching alone.
  o.maxGroup = 2;
  asked.clear();
  EXPECT_DOUBLE_EQ(groupBound(6, pairs, delta, d, o), 8.0);
  EXPECT_EQ(asked.size(), pairs.size());
  // No group is solved once the time for them has passed.
  o.untilSeconds = 0;
  EXPECT_DOUBLE_EQ(groupBound(6, pairs, delta, d, o), 0.0);
}

TEST(SolversCcbsFocal, OptimalOnlyWhenWIsOne) {
  registerBuiltinSolvers();
  auto s = makeSolver("ccbs");
  EXPECT_TRUE(s->optimal());
  s->setParam("w", "1.1");
  EXPECT_FALSE(s->optimal());
  for (const char* bad : {"0.99", "0", "-2", "nan", "inf", "abc", ""})
    EXPECT_THROW(s->setParam("w", bad), std::invalid_argument) << bad;
}

TEST(SolversCcbsFocal, ToolReportsTheLowerBound) {
  const std::string base = "solve -m data/benchmarks/movingai/maps/random-32-32-10.map -a "
                           "data/benchmarks/movingai/scen-random/random-32-32-10-random-1.scen "
                           "-k 10 --neighborhood 8 --radius 0.35 -s ccbs --stats-json";
  const auto field = [](const std::string& json, const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key << " in " << json;
    return at == std::string::npos ? std::nan("") : std::stod(json.substr(at + key.size() + 4));
  };
  const auto opt = mapf::testing::runTool(base, "focal_opt");
  ASSERT_EQ(opt.exitCode, 0) << opt.err;
  EXPECT_DOUBLE_EQ(field(opt.out, "lower_bound"), field(opt.out, "soc"));
  const auto focal = mapf::testing::runTool(base + " --param w=2", "focal_w2");
  ASSERT_EQ(focal.exitCode, 0) << focal.err;
  const double soc = field(opt.out, "soc"), lb = field(focal.out, "lower_bound");
  EXPECT_LE(lb, soc + kEps);
  EXPECT_LE(field(focal.out, "soc"), 2 * lb + kEps);
  EXPECT_NE(focal.out.find("\"validated\": true"), std::string::npos) << focal.out;
  // Solvers that report no bound write null.
  const auto pp = mapf::testing::runTool(
      "solve -m data/benchmarks/movingai/maps/random-32-32-10.map -a "
      "data/benchmarks/movingai/scen-random/random-32-32-10-random-1.scen -k 3 -s pp --stats-json",
      "focal_pp");
  ASSERT_EQ(pp.exitCode, 0) << pp.err;
  EXPECT_NE(pp.out.find("\"lower_bound\": null"), std::string::npos) << pp.out;
}

TEST(SolversCcbsFocal, ToolSolvesAScene) {
  const std::string scene = "data/scenes/crossing_corridors.yaml";
  const std::string roadmap = mapf::testing::scratchPath("mapf_focal_roadmap.graphml");
  ASSERT_EQ(mapf::testing::runTool("roadmap build " + scene + " --seed 1 -o " + roadmap, "focal_rm")
                .exitCode,
            0);
  const std::string solve = "solve --scene " + scene + " --roadmap " + roadmap + " -s ccbs --stats-json";
  const auto opt = mapf::testing::runTool(solve, "focal_scene1");
  const auto focal = mapf::testing::runTool(solve + " --param w=1.5", "focal_scene2");
  ASSERT_EQ(opt.exitCode, 0) << opt.err;
  ASSERT_EQ(focal.exitCode, 0) << focal.err;
  EXPECT_NE(focal.out.find("\"validated\": true"), std::string::npos) << focal.out;
  const auto soc = [](const std::string& json) {
    return std::stod(json.substr(json.find("\"soc\": ") + 7));
  };
  EXPECT_LE(soc(focal.out), 1.5 * soc(opt.out) + kEps);
  EXPECT_GE(soc(focal.out), soc(opt.out) - kEps);
  std::remove(roadmap.c_str());
}

// The focal list alone: FOCAL holds exactly the items within w of the least f.
TEST(FocalList, PopsTheFewestConflictsWithinTheBound) {
  struct Item {
    int conflicts;
    double f;
  };
  struct Fewer {
    bool operator()(const Item& a, const Item& b) const { return a.conflicts < b.conflicts; }
  };
  FocalList<Item, Fewer> list(1.5);
  list.push(10, 10, {5, 10});
  list.push(14, 14, {1, 14});
  list.push(16, 16, {0, 16});  // outside 1.5 * 10
  const auto never = [](const Item&) { return false; };
  Item x{};
  ASSERT_TRUE(list.pop(x, never));
  EXPECT_EQ(x.f, 14);  // fewest conflicts within 15
  EXPECT_EQ(list.lowerBound(), 10);
  ASSERT_TRUE(list.pop(x, never));
  EXPECT_EQ(x.f, 10);  // 16 is still outside
  ASSERT_TRUE(list.pop(x, never));
  EXPECT_EQ(x.f, 16);  // the least f now 16
  EXPECT_EQ(list.lowerBound(), 16);
  EXPECT_FALSE(list.pop(x, never));
  // Stale items at OPEN's front are dropped and do not hold the bound down.
  list.push(1, 1, {0, 1});
  list.push(20, 20, {0, 20});
  ASSERT_TRUE(list.pop(x, [](const Item& i) { return i.f == 1; }));
  EXPECT_EQ(x.f, 20);
  // popLeast takes OPEN's front, whatever FOCAL prefers.
  list.push(30, 30, {9, 30});
  list.push(31, 31, {0, 31});
  ASSERT_TRUE(list.popLeast(x, never));
  EXPECT_EQ(x.f, 30);
  ASSERT_TRUE(list.pop(x, never));
  EXPECT_EQ(x.f, 31);
}

// The conflict avoidance table counts each other agent once, with CCBS's disc geometry.
TEST(ConflictAvoidance, CountsTheAgentsAMotionCollidesWith) {
  auto g = std::make_shared<Graph>(2);
  for (int x = 0; x < 6; ++x) g->addVertex({double(x), 0, 0});
  for (int x = 0; x < 6; ++x) g->addVertex({double(x), 3, 0});
  const DiscPairGeometry discs({0.4, 0.4, 0.4});
  ConflictAvoidance table(*g, discs, 3);
  const TimedPath one{{0, 0}, {1, 1}, {2, 2}};          // east along y = 0, resting at x = 2
  const TimedPath two{{0, 6}, {1, 7}, {5, 7}, {6, 8}};  // along y = 3
  table.setPath(1, &one);
  table.setPath(2, &two);
  EXPECT_EQ(table.count(0, 2, 1, 3, 4), 1);   // x 2 -> 1 runs into agent 1 resting at 2
  EXPECT_EQ(table.count(0, 4, 4, 0, 10), 0);  // far from both
  EXPECT_EQ(table.count(0, 7, 7, 0, 100), 1); // waits where agent 2 waits until t = 5
  EXPECT_EQ(table.count(1, 2, 2, 0, 1e9), 0); // its own path does not count
  EXPECT_EQ(table.count(0, 1, 1, 0, kInf), 1); // agent 1 passes x = 1 at t = 1
  table.setPath(1, nullptr);
  EXPECT_EQ(table.count(0, 1, 1, 0, kInf), 0);
}
