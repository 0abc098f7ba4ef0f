#include <gtest/gtest.h>

#include <cmath>

#include <mapf/io/graphml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/json.hpp>
#include <mapf/io/plan_io.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::expectInputError;
using mapf::testing::fixture;
using mapf::testing::scratchDir;
using mapf::testing::writeScratch;

namespace {

/// Two agents on tests/data/io/small.map (5 x 4):
///   ..@..
///   .@...
///   .....
///   T..@.
Problem smallGridProblem() {
  auto grid = loadGrid(fixture("small.map"), 4);
  std::vector<Agent> agents(2);
  agents[0].start = grid->vertexAt(0, 0);
  agents[0].goal = grid->vertexAt(2, 2);
  agents[1].start = grid->vertexAt(4, 2);
  agents[1].goal = grid->vertexAt(4, 0);
  return makeGridProblem(grid, agents);
}

Problem roadmapProblem(const std::string& file) {
  auto graph = std::make_shared<const Graph>(readGraphMl(fixture(file)));
  std::vector<Agent> agents(2);
  agents[0].start = 0;
  agents[0].goal = 2;
  agents[1].start = 1;
  agents[1].goal = 0;
  return makeGraphProblem(graph, agents);
}

std::vector<Cell> cells(const Problem& p, const TimedPath& path) {
  std::vector<Cell> out;
  for (const Waypoint& w : path) out.push_back(p.grid->cellOf(w.v));
  return out;
}

void expectSamePlan(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (size_t i = 0; i < a.paths.size(); ++i) {
    ASSERT_EQ(a.paths[i].size(), b.paths[i].size()) << "agent " << i;
    for (size_t k = 0; k < a.paths[i].size(); ++k) {
      EXPECT_EQ(a.paths[i][k].t, b.paths[i][k].t) << "agent " << i << " step " << k;
      EXPECT_EQ(a.paths[i][k].v, b.paths[i][k].v) << "agent " << i << " step " << k;
    }
  }
}

std::string readAll(const std::string& path) { return json::readTextFile(path); }

}  // namespace

TEST(IoPlan, ReadsLacamFixture) {
  const Problem p = smallGridProblem();
  const Plan plan = readPlan(fixture("lacam_plan.txt"), p);
  ASSERT_EQ(plan.paths.size(), 2u);
  ASSERT_EQ(plan.paths[0].size(), 5u);
  const std::vector<Cell> a0 = cells(p, plan.paths[0]);
  EXPECT_EQ(a0[0], (Cell{0, 0}));
  EXPECT_EQ(a0[1], (Cell{0, 1}));  // x = column, y = row
  EXPECT_EQ(a0[4], (Cell{2, 2}));
  EXPECT_EQ(cells(p, plan.paths[1])[3], (Cell{3, 0}));
  for (size_t t = 0; t < 5; ++t) EXPECT_EQ(plan.paths[1][t].t, double(t));
}

TEST(IoPlan, ReadsJsonFixtureInAnyAgentOrder) {
  const Problem p = smallGridProblem();
  const Plan plan = readPlan(fixture("plan_grid.json"), p);
  ASSERT_EQ(plan.paths.size(), 2u);
  ASSERT_EQ(plan.paths[0].size(), 2u);
  EXPECT_EQ(cells(p, plan.paths[0])[1], (Cell{0, 1}));
  ASSERT_EQ(plan.paths[1].size(), 3u);
  EXPECT_EQ(plan.paths[1][2].t, 2.5);  // continuous time
  EXPECT_EQ(cells(p, plan.paths[1])[2], (Cell{3, 1}));
}

TEST(IoPlan, JsonRoundTripOnGrid) {
  const Problem p = smallGridProblem();
  const auto v = [&](int x, int y) { return p.grid->vertexAt(x, y); };
  Plan plan;
  plan.paths.push_back({{0, v(0, 0)}, {1, v(0, 1)}, {2, v(0, 2)}, {3, v(1, 2)}, {4, v(2, 2)}});
  plan.paths.push_back({{0, v(4, 2)}, {0.1, v(4, 2)}, {1.0 / 3.0, v(3, 2)}, {std::sqrt(2.0) + 1, v(3, 1)}});
  const std::string path = scratchDir() + "/grid_plan.json";
  writeJsonPlan(path, p, plan);
  const std::string text = readAll(path);
  EXPECT_EQ(text, jsonPlanText(p, plan));
  EXPECT_NE(text.find("{\"t\": 1, \"x\": 0, \"y\": 1}"), std::string::npos) << text;  // integral t
  EXPECT_EQ(text.find("\"v\""), std::string::npos);  // grids: cells only
  expectSamePlan(plan, readPlan(path, p));
  EXPECT_NO_THROW(json::parse(text, path));
}

TEST(IoPlan, JsonRoundTripOnRoadmaps) {
  for (const std::string file : {"ompl_roadmap.graphml", "roadmap3d.graphml"}) {
    SCOPED_TRACE(file);
    const Problem p = roadmapProblem(file);
    Plan plan;
    plan.paths.push_back({{0, 0}, {2.5, 1}, {7.25, 2}});
    plan.paths.push_back({{0, 1}, {1, 1}, {4, 0}});
    const std::string path = scratchDir() + "/roadmap_plan.json";
    writeJsonPlan(path, p, plan);
    const std::string text = readAll(path);
    EXPECT_NE(text.find("\"v\": 2"), std::string::npos);
    EXPECT_EQ(text.find("\"z\"") != std::string::npos, p.g().dimension() == 3);
    expectSamePlan(plan, readPlan(path, p));
  }
}

TEST(IoPlan, RoadmapPositionsByVertexOrCoordinates) {
  const Problem p = roadmapProblem("ompl_roadmap.graphml");
  const std::string path = writeScratch(
      "roadmap_positions.json",
      "{\"agents\": [\n"
      "  {\"id\": 0, \"path\": [{\"t\": 0, \"v\": 0}, {\"t\": 3, \"x\": 3, \"y\": 0}, {\"t\": 7, \"x\": 3, \"y\": 4, \"v\": 2}]},\n"
      "  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 3, \"y\": 0}, {\"t\": 1.5, \"x\": 0.523599, \"y\": -0.015}]}\n"
      "]}\n");
  const Plan plan = readPlan(path, p);
  EXPECT_EQ(plan.paths[0][1].v, 1);
  EXPECT_EQ(plan.paths[0][2].v, 2);
  EXPECT_EQ(plan.paths[1][1].v, 3);
}

TEST(IoPlan, LacamRoundTripPadsShortPaths) {
  const Problem p = smallGridProblem();
  const auto v = [&](int x, int y) { return p.grid->vertexAt(x, y); };
  DiscretePlan plan;
  plan.paths.push_back({v(0, 0), v(0, 1), v(0, 2), v(1, 2), v(2, 2)});
  plan.paths.push_back({v(4, 2), v(4, 1), v(4, 0)});  // ends early: stays at its target
  const std::string path = scratchDir() + "/plan.lacam";
  writeLacamPlan(path, p, plan, "test-solver", 12.5);
  const std::string text = readAll(path);
  EXPECT_EQ(text.rfind("agents=2\nmap_file=small.map\nsolver=test-solver\nsolved=1\nsoc=6\nmakespan=4\n"
                       "comp_time=12.5\nsolution=\n0:(0,0),(4,2),\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("4:(2,2),(4,0),\n"), std::string::npos) << text;
  const Plan back = readPlan(path, p);
  ASSERT_EQ(back.paths[1].size(), 5u);
  EXPECT_EQ(back.paths[1][4].v, v(4, 0));
  EXPECT_EQ(back.paths[1][3].v, v(4, 0));
  const auto discrete = toDiscretePlan(back);
  ASSERT_TRUE(discrete.has_value());
  EXPECT_EQ(discrete->paths[0], plan.paths[0]);
  EXPECT_THROW(writeLacamPlan(path, roadmapProblem("ompl_roadmap.graphml"), plan, "x", 0),
               std::invalid_argument);
}

TEST(IoPlan, LacamToleratesBlanksAndNoTrailingComma) {
  const Problem p = smallGridProblem();
  const std::string path = writeScratch("loose.txt", "solution=\n0: (0,0), (4,2)\n\n1:(0, 1),(4,1) ,\n");
  const Plan plan = readPlan(path, p);
  ASSERT_EQ(plan.paths[0].size(), 2u);
  EXPECT_EQ(cells(p, plan.paths[1])[1], (Cell{4, 1}));
}

TEST(IoPlan, ReadsPypibtStepLinesWithoutHeader) {
  const Problem p = smallGridProblem();
  const std::string path = writeScratch("pypibt.txt", "0:(0,0),(4,2),\n1:(0,1),(4,1),\n2:(0,2),(4,0),\n");
  const Plan plan = readPlan(path, p);
  ASSERT_EQ(plan.paths[1].size(), 3u);
  EXPECT_EQ(cells(p, plan.paths[1])[2], (Cell{4, 0}));
}

TEST(IoPlan, EqualTimesAreKept) {
  // A zero-duration step (e.g. along a zero-length edge) is left for the validator to judge.
  const Problem p = smallGridProblem();
  const std::string path = writeScratch(
      "equal_t.json", "{\"agents\": [{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0, \"y\": 0}, {\"t\": 0, \"x\": 0, \"y\": 0}]},"
                      " {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 4, \"y\": 2}]}]}");
  EXPECT_EQ(readPlan(path, p).paths[0].size(), 2u);
}

TEST(IoPlan, MalformedJsonPlansNameTheLine) {
  const Problem p = smallGridProblem();
  struct Case {
    std::string text;
    int line;
    std::string what;
  };
  const std::string a0 = "  {\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0, \"y\": 0}]}";
  const auto plan = [](const std::string& agents) { return "{\"agents\": [\n" + agents + "\n]}\n"; };
  const std::vector<Case> cases = {
      {plan(a0), 1, "agent 1 has no path in the plan"},
      {plan(a0 + ",\n" + a0), 3, "agent 0 appears twice (first on line 2)"},
      {plan(a0 + ",\n  {\"id\": 2, \"path\": [{\"t\": 0, \"x\": 4, \"y\": 2}]}"), 3,
       "agent 2 is not an agent of the problem (it has 2)"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 2, \"y\": 0}]}"), 3, "cell (2, 0) is blocked"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 5, \"y\": 0}]}"), 3,
       "cell (5, 0) is outside the map (5 x 4)"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 4.5, \"y\": 0}]}"), 3, "is not a cell"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [\n    {\"t\": 0, \"x\": 4, \"y\": 2},\n    {\"t\": 1, \"x\": 4, \"y\": 1},\n    {\"t\": 0.5, \"x\": 4, \"y\": 0}]}"),
       6, "agent 1, step 2: t = 0.5 comes before t = 1"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 1, \"x\": 4, \"y\": 2}]}"), 3, "must start at t = 0"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"x\": 4, \"y\": 2}]}"), 3, "step 0 has no \"t\""},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 4, \"y\": 2, \"w\": 1}]}"), 3,
       "unknown key \"w\""},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 4, \"y\": 2, \"z\": 0}]}"), 3,
       "unknown key \"z\""},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0}]}"), 3, "needs a position"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": 0, \"x\": 4}]}"), 3, "only one of \"x\" and \"y\""},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": []}"), 3, "the path is empty"},
      {plan(a0 + ",\n  {\"id\": 1}"), 3, "agent entry has no \"path\""},
      {plan(a0 + ",\n  {\"id\": \"1\", \"path\": []}"), 3, "agent id must be a number"},
      {plan(a0 + ",\n  {\"id\": 1, \"path\": [{\"t\": \"0\", \"x\": 4, \"y\": 2}]}"), 3, "t must be a number"},
      {"{\n\"plan\": []\n}", 1, "the plan has no \"agents\""},
      {"{\n\"agents\": {}\n}", 2, "\"agents\" must be a list"},
      {"{\"agents\": [\n" + a0 + "\n", 1, "never closed"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].text);
    const std::string name = "bad_plan_" + std::to_string(i) + ".json";
    const std::string path = writeScratch(name, cases[i].text);
    expectInputError([&] { readPlan(path, p); }, name + ":" + std::to_string(cases[i].line) + ":",
                     cases[i].what);
  }
}

TEST(IoPlan, MalformedRoadmapJsonPlans) {
  const Problem p = roadmapProblem("ompl_roadmap.graphml");
  const std::string a1 = "  {\"id\": 1, \"path\": [{\"t\": 0, \"v\": 1}]}";
  const auto plan = [&](const std::string& agent0) { return "{\"agents\": [\n" + agent0 + ",\n" + a1 + "\n]}\n"; };
  const std::string bad1 = writeScratch("rm_bad1.json", plan("  {\"id\": 0, \"path\": [{\"t\": 0, \"v\": 4}]}"));
  expectInputError([&] { readPlan(bad1, p); }, "rm_bad1.json:2:", "vertex 4 is not in the graph");
  const std::string bad2 = writeScratch("rm_bad2.json", plan("  {\"id\": 0, \"path\": [{\"t\": 0, \"x\": 1, \"y\": 1}]}"));
  expectInputError([&] { readPlan(bad2, p); }, "rm_bad2.json:2:", "(1, 1) is not the position of any roadmap vertex");
  const std::string bad3 =
      writeScratch("rm_bad3.json", plan("  {\"id\": 0, \"path\": [{\"t\": 0, \"x\": 3, \"y\": 0, \"v\": 0}]}"));
  expectInputError([&] { readPlan(bad3, p); }, "rm_bad3.json:2:", "vertex 0 is at (0, 0), not at x, y");
}

TEST(IoPlan, MalformedLacamPlansNameTheLine) {
  const Problem p = smallGridProblem();
  struct Case {
    std::string text;
    int line;
    std::string what;
  };
  const std::string head = "agents=2\nsolution=\n";
  const std::vector<Case> cases = {
      {head + "0:(0,0),(4,2),(1,0),\n", 3, "more positions than the problem's 2 agents"},
      {head + "0:(0,0),(4,2),\n1:(0,1),\n", 4, "1 positions for the problem's 2 agents"},
      {head + "0:(0,0),(4,2),\n2:(0,1),(4,1),\n", 4, "expected step line '1:"},
      {head + "0:(0,0),(4,2),\n(0,1),(4,1),\n", 4, "expected step line"},
      {head + "0:(0,a),(4,2),\n", 3, "'a' is not a number"},
      {head + "0:(0,0),(4,2\n", 3, "expected ')'"},
      {head + "0:(0,0);(4,2)\n", 3, "expected ','"},
      {head + "0:(0,0),(2,0),\n", 3, "agent 1: cell (2, 0) is blocked"},
      {head + "0:(0,0),(9,9),\n", 3, "outside the map"},
      {"agents=3\nsolution=\n0:(0,0),(4,2),\n", 1, "agents=3 but the problem has 2"},
      {"agents=2\nsolved=0\nsolution=\n", 2, "solved=0"},
      {"agents=2\nthis is not a header\nsolution=\n", 2, "expected a key=value header line"},
      {"agents=2\nsoc=3\n", 2, "no 'solution=' line"},
      {"agents=2\nsolution=\n\n", 3, "no time steps"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].text);
    const std::string name = "bad_plan_" + std::to_string(i) + ".txt";
    const std::string path = writeScratch(name, cases[i].text);
    expectInputError([&] { readPlan(path, p); }, name + ":" + std::to_string(cases[i].line) + ":",
                     cases[i].what);
  }
  const std::string empty = writeScratch("empty_plan.txt", "  \n\n");
  expectInputError([&] { readPlan(empty, p); }, "empty_plan.txt:", "empty");
  expectInputError([&] { readPlan("/nonexistent/plan.txt", p); }, "/nonexistent/plan.txt:", "cannot open");
}

TEST(IoPlan, WritersRejectPlansThatDoNotFit) {
  const Problem p = smallGridProblem();
  Plan one;
  one.paths.push_back({{0, 0}});
  EXPECT_THROW(jsonPlanText(p, one), std::invalid_argument);
  DiscretePlan withEmpty;
  withEmpty.paths = {{0}, {}};
  EXPECT_THROW(writeLacamPlan(scratchDir() + "/x.txt", p, withEmpty, "s", 0), std::invalid_argument);
}

TEST(IoPlan, CoincidentRoadmapVerticesNeedV) {
  // Continuous-CBS's sparse roadmap has vertices 85 and 120 at one point, joined by an edge
  // of length 0: a written plan (with "v") reads back, a position alone is ambiguous.
  auto graph = std::make_shared<const Graph>(
      readGraphMl(mapf::testing::benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"), EdgeWeights::Euclidean));
  std::vector<Agent> agents(1);
  agents[0].start = 85;
  agents[0].goal = 120;
  const Problem p = makeGraphProblem(graph, agents);
  Plan plan;
  plan.paths.push_back({{0, 85}, {0, 120}, {2, 120}});
  const std::string path = scratchDir() + "/coincident.json";
  writeJsonPlan(path, p, plan);
  expectSamePlan(plan, readPlan(path, p));
  const std::string noV = writeScratch(
      "coincident_nov.json", "{\"agents\": [{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 49.4842, \"y\": 169.796}]}]}");
  expectInputError([&] { readPlan(noV, p); }, "coincident_nov.json:1:", "several vertices; give \"v\"");
}
