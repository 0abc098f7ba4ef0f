// sipp-lns (lib/solvers/sipp_lns.hpp): anytime large neighbourhood search in continuous time.
// Every plan goes through the independent validator (mapf::validate), discs also through
// dense sampling, on 2^k grids, Continuous-CBS roadmaps, a GraphML roadmap and scenes, with
// discs of mixed radii and speeds, points, boxes and polygons; the improvement never raises
// the sum of costs, a seed and a bound on iterations give one plan, the repair of a first
// plan whose order fails (up to 80 discs on a roadmap), the progress reports (library and
// tool), limits, refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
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
#include <mapf/geometry/register.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/io/task_problem.hpp>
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

// sipp-lns with `params`, bounded by 40 iterations unless they say otherwise (so that the
// tests do not depend on the machine's speed), with its progress reports.
struct LnsRun {
  SolveResult result;
  std::vector<SolveProgress> reports;
};

LnsRun runLns(const Problem& p, Params params = {}, double seconds = 60) {
  registerBuiltinSolvers();
  geometry::registerShapedAgents();
  auto s = makeSolver("sipp-lns");
  EXPECT_TRUE(s != nullptr);
  bool bounded = false;
  for (const auto& kv : params) bounded = bounded || kv.first == "iterations";
  if (!bounded) params.push_back({"iterations", "40"});
  for (const auto& [k, v] : params) s->setParam(k, v);
  LnsRun run;
  s->setProgressCallback([&run](const SolveProgress& r) { run.reports.push_back(r); });
  run.result = runSolver(*s, p, Deadline::in(seconds));
  return run;
}

bool anyShape(const Problem& p) {
  for (const Agent& a : p.agents)
    if (!a.shape.empty()) return true;
  return false;
}

// Solved and valid (the validator in continuous time; discs also sampled), with the costs it
// reports, no worse than the first plan, the reports falling from the first plan's cost to
// the final one.
void expectValid(const Problem& p, const LnsRun& run) {
  const SolveResult& r = run.result;
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  ASSERT_EQ(r.plan.paths.size(), p.agents.size());
  ValidateOptions options;
  options.continuous = true;
  const ValidationReport v = validate(p, r.plan, options);
  EXPECT_TRUE(v.valid) << (v.errors.empty() ? "collision" : v.errors.front()) << " ("
                       << v.collisions.size() << " collisions)";
  EXPECT_NEAR(v.soc, r.costs.soc, 1e-6 * std::max(1.0, v.soc));
  bool points = true;
  for (const Agent& a : p.agents) points = points && a.radius == 0 && a.shape.empty();
  if (!anyShape(p) && !points) {
    EXPECT_EQ(mapf::testing::densePlanCheck(p, r.plan, p.numAgents() <= 10 ? 1e-3 : 2e-2), "");
  }
  EXPECT_LE(r.costs.soc, r.stats.initialSoc + 1e-6 * std::max(1.0, r.costs.soc));
  EXPECT_GE(r.stats.initialRuntimeSeconds, 0);
  EXPECT_GE(r.stats.iterations, 0);
  ASSERT_FALSE(run.reports.empty());
  EXPECT_DOUBLE_EQ(run.reports.front().soc, r.stats.initialSoc);
  EXPECT_NEAR(run.reports.back().soc, r.costs.soc, 1e-6 * std::max(1.0, r.costs.soc));
  for (size_t k = 1; k < run.reports.size(); ++k) {
    EXPECT_LT(run.reports[k].soc, run.reports[k - 1].soc);
    EXPECT_GE(run.reports[k].elapsedSeconds, run.reports[k - 1].elapsedSeconds);
  }
}




const double kDisc = std::sqrt(2.0) / 4;

}  // namespace

TEST(SolversSippLns, GridsOfEveryNeighbourhood) {
  for (int k : {4, 8, 16, 32}) {
    SCOPED_TRACE("neighbourhood " + std::to_string(k));
    const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 60, k, kDisc);
    const LnsRun run = runLns(p);
    expectValid(p, run);
    // The bound on iterations is reached (with time to spare) unless the plan is optimal.
    EXPECT_TRUE(run.result.stats.iterations == 40 || run.reports.size() > 1)
        << run.result.stats.iterations;
    EXPECT_GT(run.result.stats.iterations, 0);
    EXPECT_EQ(run.result.stats.repairIterations, 0);
  }
}

TEST(SolversSippLns, ImprovesTheFirstPlan) {
  // 100 agents on a 32 x 32 grid: sipp-pp's order leaves delays that neighbourhoods remove.
  const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 100, 8, kDisc);
  for (const std::string kind : {"adaptive", "agent", "random", "map"}) {
    SCOPED_TRACE(kind);
    const LnsRun run = runLns(p, {{"neighborhood_kind", kind}, {"iterations", "150"}});
    expectValid(p, run);
    EXPECT_LT(run.result.costs.soc, run.result.stats.initialSoc);
    EXPECT_GT(run.reports.size(), 1u);
    EXPECT_EQ(run.result.stats.iterations, 150);
  }
}

TEST(SolversSippLns, ContinuousCbsRoadmaps) {
  for (const std::string set : {"sparse", "dense"}) {
    SCOPED_TRACE(set);
    const std::string dir = "ccbs/Instances/roadmaps/" + set + "/";
    Problem p = loadRoadmapProblem(benchmarkData(dir + "map.xml"), benchmarkData(dir + "1_task.xml"),
                                   set == "sparse" ? 40 : 60);
    for (Agent& a : p.agents) a.radius = kDisc;
    expectValid(p, runLns(p));
  }
}

TEST(SolversSippLns, GraphMlLatticeWithTasks) {
  Problem p = loadRoadmapProblem(std::string(MAPF_SOURCE_DIR) + "/data/roadmaps/lattice.graphml",
                                 std::string(MAPF_SOURCE_DIR) + "/data/roadmaps/lattice_tasks.xml");
  ASSERT_GT(p.numAgents(), 1);
  for (double r : {0.0, 0.2}) {
    for (Agent& a : p.agents) a.radius = r;
    expectValid(p, runLns(p));
  }
}

TEST(SolversSippLns, ScenesWithTheirShapesAndSpeeds) {
  for (const std::string name : {"warehouse.yaml", "crossing_corridors.yaml", "shelves_3d.yaml"}) {
    SCOPED_TRACE(name);
    const roadmaps::Scene scene =
        roadmaps::readScene(std::string(MAPF_SOURCE_DIR) + "/data/scenes/" + name);
    roadmaps::RoadmapOptions o;
    o.vertices = 200;
    o.seed = 1;
    auto graph = std::make_shared<const Graph>(roadmaps::buildRoadmap(scene, o).graph);
    const Problem p = roadmaps::makeSceneProblem(scene, graph);
    const LnsRun run = runLns(p);
    expectValid(p, run);
    if (run.result.status == SolveStatus::Solved) {
      EXPECT_TRUE(roadmaps::checkObstacles(scene, *graph, run.result.plan).empty());
    }
  }
}

TEST(SolversSippLns, MixedDiscsBoxesPolygonsAndSpeeds) {
  const double radii[] = {0.15, kDisc, 0.45, 0.25};
  const double speeds[] = {1, 0.5, 2, 1.3};
  Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 40, 16, 0);
  for (int a = 0; a < p.numAgents(); ++a) {
    p.agents[a].radius = radii[a % 4];
    p.agents[a].speed = speeds[(a / 4) % 4];
  }
  expectValid(p, runLns(p));
  const char* shapes[] = {"box:0.8x0.5", "polygon:-0.3,-0.3;0.4,-0.2;0.1,0.35", "", "box:0.6x0.6@0.7"};
  Problem q = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 24, 8, 0.3);
  for (int a = 0; a < q.numAgents(); ++a) {
    q.agents[a].shape = shapes[a % 4];
    q.agents[a].speed = a % 3 == 0 ? 1.5 : 1;
  }
  expectValid(q, runLns(q));
  Problem s = loadRoadmapProblem(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
                                 benchmarkData("ccbs/Instances/roadmaps/sparse/1_task.xml"), 16);
  const char* small[] = {"box:0.5x0.3", "polygon:-0.2,-0.2;0.3,-0.1;0,0.25", "", "box:0.4x0.4@0.3"};
  for (int a = 0; a < s.numAgents(); ++a) {
    s.agents[a].shape = small[a % 4];
    s.agents[a].radius = 0.2;
    s.agents[a].speed = speeds[a % 4];
  }
  expectValid(s, runLns(s));
}

TEST(SolversSippLns, ASeedAndABoundOnIterationsGiveOnePlan) {
  const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 60, 8, kDisc);
  const Params params{{"seed", "5"}, {"iterations", "60"}};
  const LnsRun a = runLns(p, params), b = runLns(p, params);
  ASSERT_EQ(a.result.status, SolveStatus::Solved);
  ASSERT_EQ(b.result.status, SolveStatus::Solved);
  EXPECT_EQ(a.result.costs.soc, b.result.costs.soc);
  EXPECT_EQ(a.result.stats.iterations, b.result.stats.iterations);
  ASSERT_EQ(a.reports.size(), b.reports.size());
  for (size_t k = 0; k < a.reports.size(); ++k) EXPECT_EQ(a.reports[k].soc, b.reports[k].soc);
  for (size_t i = 0; i < a.result.plan.paths.size(); ++i) {
    ASSERT_EQ(a.result.plan.paths[i].size(), b.result.plan.paths[i].size());
    for (size_t k = 0; k < a.result.plan.paths[i].size(); ++k) {
      EXPECT_EQ(a.result.plan.paths[i][k].v, b.result.plan.paths[i][k].v);
      EXPECT_EQ(a.result.plan.paths[i][k].t, b.result.plan.paths[i][k].t);
    }
  }
}

namespace {

// Agent 0 (3 -> 1) rests at the junction 1 of a line 0 - 1 - 2 (with a spur 1 - 3) through
// which agent 1 (0 -> 2) must pass: planned first, agent 0 blocks agent 1 for good.
Problem blockedByAnEarlyRest() {
  return roadmap({{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {{0, 1}, {1, 2}, {1, 3}},
                 {Agent{3, 1, 0.25, 1}, Agent{0, 2, 0.25, 1}});
}

}  // namespace

TEST(SolversSippLns, RepairsAFirstPlanWhoseOrderFails) {
  const Problem p = blockedByAnEarlyRest();
  registerBuiltinSolvers();
  auto pp = makeSolver("sipp-pp");
  pp->setParam("order", "given");
  pp->setParam("restarts", "off");
  EXPECT_EQ(pp->solve(p, Deadline::in(10)).status, SolveStatus::Error);  // the order fails
  // One order only, then the repair: agent 1 takes its path through agent 0 (a collision),
  // and the neighbourhood of the two is replanned until neither collides.
  for (const std::string seed : {"0", "1", "2", "3"}) {
    SCOPED_TRACE("seed " + seed);
    const LnsRun run = runLns(p, {{"order", "given"}, {"initial_orders", "1"}, {"seed", seed}});
    expectValid(p, run);
    EXPECT_GT(run.result.stats.repairIterations, 0);
    EXPECT_EQ(run.result.stats.generated, 1);  // one order
  }
  // With restarts, the second order (agent 1 first) succeeds: no repair.
  const LnsRun restarted = runLns(p, {{"order", "given"}});
  expectValid(p, restarted);
  EXPECT_EQ(restarted.result.stats.repairIterations, 0);
  EXPECT_EQ(restarted.result.stats.generated, 2);
}

TEST(SolversSippLns, RepairsAFleetOnARoadmap) {
  // The sparse Continuous-CBS roadmap with 40 large discs and one priority order: each of
  // these orders fails, and the repair resolves the collisions of the plan it leaves.
  Problem p = loadRoadmapProblem(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
                                 benchmarkData("ccbs/Instances/roadmaps/sparse/1_task.xml"), 40);
  for (Agent& a : p.agents) a.radius = kDisc;
  for (const std::string order : {"given", "shortest-first", "random"}) {
    SCOPED_TRACE(order);
    const LnsRun run = runLns(p, {{"order", order}, {"initial_orders", "1"}});
    expectValid(p, run);
    EXPECT_GT(run.result.stats.repairIterations, 0);
  }
}

TEST(SolversSippLns, RepairsEightyDiscsOnTheSparseRoadmap) {
  // 80 large discs of task 3 and one priority order, which fails: the repair's soft SIPP
  // (fewest collisions) and collision-graph neighbourhoods resolve every collision (leaving
  // out whole agents' reservations instead, the repair stalled at several colliding pairs).
  Problem p = loadRoadmapProblem(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
                                 benchmarkData("ccbs/Instances/roadmaps/sparse/3_task.xml"), 80);
  for (Agent& a : p.agents) a.radius = kDisc;
  const LnsRun run = runLns(p, {{"initial_orders", "1"}, {"iterations", "1"}}, 120);
  expectValid(p, run);
  EXPECT_GT(run.result.stats.repairIterations, 0);
}

TEST(SolversSippLns, InfeasibleOnlyWhenProvenTimeoutOtherwise) {
  GridMap m(5, 3);
  for (int y = 0; y < 3; ++y) m.setBlocked(2, y, y != 1);
  auto grid = std::make_shared<const Grid>(m, 8);
  Problem wall = makeGridProblem(grid, {Agent{grid->vertexAt(0, 1), grid->vertexAt(4, 1), 0.6, 1}});
  const LnsRun r = runLns(wall);
  EXPECT_EQ(r.result.status, SolveStatus::Infeasible) << r.result.message;
  EXPECT_NE(r.result.message.find("cannot reach"), std::string::npos) << r.result.message;
  EXPECT_TRUE(r.reports.empty());
  // Two agents swap the ends of a single edge: no order and no repair can plan them, and
  // that is not a proof: the run ends at its time limit with status timeout.
  const Problem swap = roadmap({{0, 0}, {1, 0}}, {{0, 1}}, {Agent{0, 1, 0.2, 1}, Agent{1, 0, 0.2, 1}});
  const auto t0 = std::chrono::steady_clock::now();
  const LnsRun t = runLns(swap, {}, 0.5);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(t.result.status, SolveStatus::Timeout) << t.result.message;
  EXPECT_LT(seconds, 0.5 + 2.0);
  EXPECT_GT(t.result.stats.repairIterations, 0);
  EXPECT_TRUE(t.reports.empty());
}

TEST(SolversSippLns, RunsUntilItsTimeLimitWithoutABound) {
  const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 80, 8, kDisc);
  const auto t0 = std::chrono::steady_clock::now();
  const LnsRun run = runLns(p, {{"iterations", "0"}}, 1.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  expectValid(p, run);
  EXPECT_LT(seconds, 1.0 + 2.0);
  EXPECT_GT(run.result.stats.iterations, 0);
}

TEST(SolversSippLns, StopsNearItsTimeLimitOnALargeMap) {
  const auto grid = loadGrid(benchmarkData("movingai/maps/brc202d.map"), 32);
  std::vector<Agent> agents;
  const std::string scen = benchmarkData("movingai/scen-random/brc202d-random-1.scen");
  for (const Agent& a : agentsFromScenario(*grid, readMovingAiScenario(scen), scen, -1))
    agents.push_back(a);
  for (Agent& a : agents) a.radius = kDisc;
  const Problem p = makeGridProblem(grid, agents, Rules{});
  const auto t0 = std::chrono::steady_clock::now();
  const LnsRun run = runLns(p, {{"iterations", "0"}}, 0.5);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 0.5 + 2.0) << statusName(run.result.status);
  EXPECT_NE(run.result.status, SolveStatus::Error) << run.result.message;
}

TEST(SolversSippLns, ProgressThroughTheLibrary) {
  const Problem p = movingAi("random-32-32-10.map", "random-32-32-10-random-1.scen", 100, 8, kDisc);
  std::vector<SolveProgress> reports;
  const SolveResult r = mapf::solve(p, "sipp-lns", 60, {{"iterations", "100"}}, 0,
                                    [&](const SolveProgress& x) { reports.push_back(x); });
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  EXPECT_TRUE(r.validated);
  ASSERT_GT(reports.size(), 1u);
  EXPECT_DOUBLE_EQ(reports.front().soc, r.stats.initialSoc);
  EXPECT_DOUBLE_EQ(reports.back().soc, r.costs.soc);
  // A solver that does not improve its plan reports its final cost once.
  reports.clear();
  const SolveResult pp = mapf::solve(p, "sipp-pp", 60, {}, 0,
                                     [&](const SolveProgress& x) { reports.push_back(x); });
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_DOUBLE_EQ(reports[0].soc, pp.costs.soc);
  EXPECT_DOUBLE_EQ(pp.costs.soc, r.stats.initialSoc);  // sipp-lns starts from sipp-pp's plan
}

TEST(SolversSippLns, BadParametersAreRefused) {
  registerBuiltinSolvers();
  for (const auto& [key, value] :
       Params{{"order", "fastest"}, {"seed", "-1"}, {"seed", "1.5"}, {"neighborhood", "1"},
              {"neighborhood", "x"}, {"neighborhood_kind", "nearest"}, {"iterations", "-3"},
              {"iterations", "2.5"}, {"initial_orders", "-1"}, {"initial_share", "1.5"},
              {"initial_share", "nan"}}) {
    auto s = makeSolver("sipp-lns");
    EXPECT_THROW(s->setParam(key, value), std::invalid_argument) << key << "=" << value;
  }
  const Problem p = blockedByAnEarlyRest();
  EXPECT_THROW(mapf::solve(p, "sipp-lns", 5, {{"neighborhood", "0"}}), std::invalid_argument);
  Problem disappear = p;
  disappear.rules.atTarget = AtTarget::Disappear;
  const LnsRun r = runLns(disappear);
  EXPECT_EQ(r.result.status, SolveStatus::Error);
  EXPECT_NE(r.result.message.find("sipp-lns supports stay-at-target"), std::string::npos)
      << r.result.message;
}

TEST(SolversSippLns, ListedAndSolvedByTheToolWithProgress) {
  bool listed = false;
  for (const SolverInfo& s : solvers())
    if (s.name == "sipp-lns") {
      listed = true;
      EXPECT_FALSE(s.optimal);
      EXPECT_NE(s.description.find("large neighbourhood search"), std::string::npos);
    }
  EXPECT_TRUE(listed);
  const auto help = mapf::testing::runTool("solve --help", "sipplns_help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("  sipp-lns "), std::string::npos);
  EXPECT_NE(help.out.find("--param neighborhood=... (default 8;"), std::string::npos);
  EXPECT_NE(help.out.find("--progress"), std::string::npos);
  const std::string grid = "-m data/benchmarks/movingai/maps/random-32-32-10.map -a "
                           "data/benchmarks/movingai/scen-random/random-32-32-10-random-1.scen -k 100 "
                           "--neighborhood 8 --radius 0.35 --solver sipp-lns --param iterations=100";
  const auto ok = mapf::testing::runTool("solve " + grid + " --stats-json --progress", "sipplns_ok");
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"status\": \"solved\""), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("\"validated\": true"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("\"initial_soc\": "), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("\"initial_runtime_s\": "), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("\"iterations\": 100"), std::string::npos) << ok.out;
  // One line per improvement on stderr, "progress SECONDS SOC", the sum of costs falling.
  std::istringstream lines(ok.err);
  std::string word;
  double seconds = 0, soc = 0, lastSoc = 1e300, lastSeconds = -1;
  int count = 0;
  while (lines >> word >> seconds >> soc) {
    EXPECT_EQ(word, "progress");
    EXPECT_LT(soc, lastSoc);
    EXPECT_GE(seconds, lastSeconds);
    lastSoc = soc;
    lastSeconds = seconds;
    ++count;
  }
  EXPECT_GT(count, 1) << ok.err;
  const size_t at = ok.out.find("\"soc\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(ok.out.substr(at + 7)), lastSoc, 1e-6 * lastSoc);
  // Without --progress nothing is printed on stderr.
  const auto quiet = mapf::testing::runTool("solve " + grid, "sipplns_quiet");
  EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  for (const std::string bad : {"--param neighborhood=1", "--param neighborhood_kind=x",
                                "--param iterations=-1", "--param initial_share=2"}) {
    const auto r = mapf::testing::runTool("solve " + grid + " " + bad, "sipplns_bad");
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("parameter"), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "") << bad;
  }
  const auto scene = mapf::testing::runTool(
      "solve --scene data/scenes/warehouse.yaml --solver sipp-lns --param iterations=20 "
      "--stats-json --progress",
      "sipplns_scene");
  EXPECT_EQ(scene.exitCode, 0) << scene.err;
  EXPECT_NE(scene.out.find("\"validated\": true"), std::string::npos) << scene.out;
}
