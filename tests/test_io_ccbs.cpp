// Continuous-CBS's XML files: the shipped instances and examples, and malformed fixtures.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/util/input_error.hpp>
#include <mapf/validate/continuous_validator.hpp>
#include "io_test_util.hpp"
#include "scratch_path.hpp"

using namespace mapf;

namespace {

const std::string kSource = MAPF_SOURCE_DIR;
const std::string kCcbs = mapf::testing::benchmarkData("ccbs/");
const std::string kMovingAi = mapf::testing::benchmarkData("movingai/");
const std::string kFixtures = kSource + "/tests/data/ccbs/";

void expectSameMap(const GridMap& a, const GridMap& b) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  int differing = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) differing += a.blocked(x, y) != b.blocked(x, y);
  EXPECT_EQ(differing, 0);
}

// The InputError's line for a call that must fail (0 when it does not throw).
template <typename F>
int errorLine(F f, const std::string& expectFile, const std::string& expectText) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find(expectFile), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(expectText), std::string::npos) << e.what();
    return e.line();
  }
  ADD_FAILURE() << "no InputError";
  return 0;
}

// Lines of the file that contain `needle`.
int countOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(needle) != std::string::npos;
  return n;
}

}  // namespace

TEST(CcbsXml, InstanceMapsEqualTheMovingAiMaps) {
  const std::pair<std::string, std::string> maps[] = {
      {"Instances/den520d_random/map.xml", "den520d.map"},
      {"Instances/empty-16-16-random/map.xml", "empty-16-16.map"},
      {"Instances/room-64-64-8_random/map.xml", "room-64-64-8.map"},  // rows without spaces
      {"Instances/warehouse-10-20-10-2-2_random/map.repaired.xml", "warehouse-10-20-10-2-2.map"},
  };
  for (const auto& [xml, mai] : maps) {
    SCOPED_TRACE(xml);
    EXPECT_TRUE(isCcbsGridMap(kCcbs + xml));
    expectSameMap(readCcbsMap(kCcbs + xml), readMovingAiMap(kMovingAi + "maps/" + mai));
  }
  const GridMap example = readCcbsMap(kCcbs + "Examples/grid_map.xml");
  EXPECT_EQ(example.width(), 10);
  EXPECT_EQ(example.height(), 10);
  EXPECT_EQ(example.numPassable(), 100);
  EXPECT_FALSE(isCcbsGridMap(kCcbs + "Examples/roadmap.xml"));  // GraphML
}

TEST(CcbsXml, CorruptedWarehouseMapIsAClearError) {
  const std::string path = kCcbs + "Instances/warehouse-10-20-10-2-2_random/map.xml";
  EXPECT_EQ(errorLine([&] { readCcbsMap(path); }, "map.xml", "root element is <roo1>"), 2);
}

TEST(CcbsXml, TasksEqualTheMovingAiScenariosAgentForAgent) {
  // Task file k is scenario k (checked for all 25 once; a few are kept here).
  struct Case {
    std::string dir, map, name;
    int number;
  };
  const Case cases[] = {
      {"den520d_random", "map.xml", "den520d", 1},
      {"den520d_random", "map.xml", "den520d", 17},
      {"room-64-64-8_random", "map.xml", "room-64-64-8", 4},
      {"warehouse-10-20-10-2-2_random", "map.repaired.xml", "warehouse-10-20-10-2-2", 25}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + " " + std::to_string(c.number));
    const std::string task = kCcbs + "Instances/" + c.dir + "/" + c.name + "-random-" +
                             std::to_string(c.number) + ".xml";
    const std::string scen =
        kMovingAi + "scen-random/" + c.name + "-random-" + std::to_string(c.number) + ".scen";
    auto grid =
        std::make_shared<const Grid>(readCcbsMap(kCcbs + "Instances/" + c.dir + "/" + c.map), 4);
    const std::vector<Agent> fromTask = readCcbsAgents(task, *grid);
    const std::vector<Agent> fromScen =
        agentsFromScenario(*grid, readMovingAiScenario(scen), scen, -1);
    ASSERT_EQ(fromTask.size(), 1000u);
    ASSERT_EQ(fromTask.size(), fromScen.size());
    int differing = 0;
    for (size_t i = 0; i < fromTask.size(); ++i)
      differing += fromTask[i].start != fromScen[i].start || fromTask[i].goal != fromScen[i].goal;
    EXPECT_EQ(differing, 0);
    EXPECT_EQ(readCcbsAgents(task, *grid, 20).size(), 20u);
    EXPECT_DOUBLE_EQ(fromTask[0].radius, ccbsDefaultAgentSize());
  }
}

TEST(CcbsXml, EmptyGridTasksAreTheScenariosTransposed) {
  // The empty-16-16 task files write the scenario's x as i: on grids i is the row, so they
  // are the MovingAI scenarios mirrored at the diagonal (the same instance on an empty
  // square map, up to symmetry).
  const std::string dir = kCcbs + "Instances/empty-16-16-random/";
  auto grid = std::make_shared<const Grid>(readCcbsMap(dir + "map.xml"), 4);
  const std::vector<CcbsTask> tasks = readCcbsTasks(dir + "empty-16-16-random-3.xml");
  const std::vector<ScenarioTask> scen =
      readMovingAiScenario(kMovingAi + "scen-random/empty-16-16-random-3.scen");
  ASSERT_EQ(tasks.size(), 128u);
  ASSERT_EQ(scen.size(), 128u);
  int differing = 0;
  for (size_t k = 0; k < tasks.size(); ++k)
    differing += tasks[k].startI != scen[k].startX || tasks[k].startJ != scen[k].startY ||
                 tasks[k].goalI != scen[k].goalX || tasks[k].goalJ != scen[k].goalY;
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(readCcbsAgents(dir + "empty-16-16-random-3.xml", *grid).size(), 128u);
}

TEST(CcbsXml, ExampleTasksOnGridAndRoadmap) {
  Problem p =
      loadCcbsGridProblem(kCcbs + "Examples/grid_map.xml", kCcbs + "Examples/grid_task.xml");
  ASSERT_EQ(p.numAgents(), 13);
  // <agent start_i="4" start_j="8" goal_i="8" goal_j="1"/>: row 4, column 8.
  EXPECT_EQ(p.agents[0].start, p.grid->vertexAt(8, 4));
  EXPECT_EQ(p.agents[0].goal, p.grid->vertexAt(1, 8));
  EXPECT_EQ(p.scenName, "grid_task.xml");

  // Roadmap tasks name node ids; the example roadmap has this many nodes.
  const int nodes = countOf(kCcbs + "Examples/roadmap.xml", "<node ");
  ASSERT_GT(nodes, 169);
  Graph g;
  for (int v = 0; v < nodes; ++v) g.addVertex(Point{double(v), 0, 0});
  std::vector<Agent> agents = readCcbsAgents(kCcbs + "Examples/roadmap_task.xml", g, -1, 0.25);
  ASSERT_EQ(agents.size(), 10u);
  EXPECT_EQ(agents[0].start, 136);
  EXPECT_EQ(agents[0].goal, 50);
  EXPECT_EQ(agents[9].goal, 154);
  EXPECT_EQ(agents[9].radius, 0.25);
  for (const std::string set : {"sparse", "dense"}) {
    const std::string task = kCcbs + "Instances/roadmaps/" + set + "/1_task.xml";
    Graph big;
    const int n = countOf(kCcbs + "Instances/roadmaps/" + set + "/map.xml", "<node ");
    for (int v = 0; v < n; ++v) big.addVertex(Point{});
    EXPECT_GE(readCcbsAgents(task, big).size(), 20u) << set;
  }
  // Too small a roadmap: the task's ids are not nodes.
  Graph tiny;
  tiny.addVertex(Point{});
  EXPECT_EQ(errorLine([&] { readCcbsAgents(kCcbs + "Examples/roadmap_task.xml", tiny); },
                      "roadmap_task.xml", "vertex id 136 is not a node"),
            3);
}

TEST(CcbsXml, SmallFixtureMapAndTask) {
  const GridMap m = readCcbsMap(kFixtures + "small_map.xml");
  ASSERT_EQ(m.width(), 4);
  ASSERT_EQ(m.height(), 3);
  EXPECT_TRUE(m.blocked(2, 0));  // "0 0 1 0"
  EXPECT_TRUE(m.blocked(1, 1));  // "0100"
  EXPECT_EQ(m.numPassable(), 10);
  auto grid = std::make_shared<const Grid>(m, 4);
  const std::vector<Agent> a = readCcbsAgents(kFixtures + "task_small.xml", *grid);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].start, grid->vertexAt(0, 0));
  EXPECT_EQ(a[0].goal, grid->vertexAt(3, 2));
  EXPECT_EQ(a[1].start, grid->vertexAt(3, 0));  // id 3 = row 0, column 3
  EXPECT_EQ(a[1].goal, grid->vertexAt(0, 2));   // id 8 = row 2, column 0
  EXPECT_EQ(a[2].goal, grid->vertexAt(3, 0));
  EXPECT_EQ(errorLine([&] { readCcbsAgents(kFixtures + "task_small.xml", *grid, 4); },
                      "task_small.xml", "asked for 4 agents"),
            0);
}

TEST(CcbsXml, MalformedFilesGiveFileAndLine) {
  const auto map = [&](const std::string& f) { return [f] { readCcbsMap(kFixtures + f); }; };
  EXPECT_EQ(errorLine(map("bad_cell.xml"), "bad_cell.xml", "'2'"), 8);
  EXPECT_EQ(errorLine(map("short_row.xml"), "short_row.xml", "row has 2 cells"), 8);
  EXPECT_EQ(errorLine(map("missing_rows.xml"), "missing_rows.xml", "2 rows, expected height 3"), 6);
  EXPECT_EQ(errorLine(map("grid_size_mismatch.xml"), "grid_size_mismatch.xml", "disagrees"), 6);
  EXPECT_GT(errorLine(map("unclosed.xml"), "unclosed.xml", "not well-formed XML"), 0);
  EXPECT_EQ(errorLine(map("does_not_exist.xml"), "does_not_exist.xml", "cannot open"), 0);

  auto grid = std::make_shared<const Grid>(readCcbsMap(kFixtures + "small_map.xml"), 4);
  EXPECT_EQ(errorLine([&] { readCcbsAgents(kFixtures + "task_bad_attribute.xml", *grid); },
                      "task_bad_attribute.xml", "start_j=\"one\" is not an integer"),
            4);
  EXPECT_EQ(errorLine([&] { readCcbsAgents(kFixtures + "task_blocked_goal.xml", *grid); },
                      "task_blocked_goal.xml", "goal (i = 1, j = 1) is outside the map or blocked"),
            4);
  EXPECT_EQ(errorLine([&] { readCcbsTasks(kFixtures + "task_missing_goal.xml"); },
                      "task_missing_goal.xml", "missing attribute goal_id"),
            3);
  EXPECT_EQ(errorLine([&] { readCcbsConfig(kFixtures + "config_bad.xml"); }, "config_bad.xml",
                      "<connectedness> must be an integer from 2 to 5, got '7'"),
            5);
  EXPECT_EQ(errorLine([&] { readCcbsConfig(kFixtures + "config_bad_flag.xml"); },
                      "config_bad_flag.xml", "<use_cardinal> must be true"),
            4);
  // A map is not a task file, nor a config.
  EXPECT_EQ(errorLine([&] { readCcbsConfig(kFixtures + "small_map.xml"); }, "small_map.xml",
                      "no <algorithm>"),
            2);
}

TEST(CcbsXml, Config) {
  const CcbsConfig c = readCcbsConfig(kCcbs + "Examples/config.xml");
  EXPECT_TRUE(c.useCardinal);
  EXPECT_TRUE(c.useDisjointSplitting);
  EXPECT_EQ(c.hlhType, 2);
  EXPECT_EQ(c.connectedness, 3);
  EXPECT_EQ(c.neighborhood(), 8);
  EXPECT_DOUBLE_EQ(c.focalWeight, 1.0);
  EXPECT_DOUBLE_EQ(c.agentSize, 0.353553);
  EXPECT_DOUBLE_EQ(c.timelimit, 30);
  EXPECT_DOUBLE_EQ(c.precision, 1e-7);

  const CcbsConfig d = readCcbsConfig(kFixtures + "config_partial.xml");
  EXPECT_FALSE(d.useCardinal);  // default
  EXPECT_TRUE(d.useDisjointSplitting);
  EXPECT_EQ(d.connectedness, 2);  // default
  EXPECT_DOUBLE_EQ(d.agentSize, 0.5);
  EXPECT_TRUE(std::isinf(d.timelimit));  // 0: no limit
  EXPECT_DOUBLE_EQ(d.precision, 1e-6);   // default
}

TEST(CcbsXml, ReadsContinuousCbsLogAndItsPlanIsValid) {
  const CcbsConfig config = readCcbsConfig(kCcbs + "Examples/config.xml");
  Problem p = loadCcbsGridProblem(kCcbs + "Examples/grid_map.xml", kCcbs + "Examples/grid_task.xml",
                                  -1, config);
  const CcbsLog log = readCcbsLog(kCcbs + "Examples/grid_task_log.xml", p);
  ASSERT_EQ(log.plan.paths.size(), 13u);
  EXPECT_NEAR(log.flowtime, 83.497474683058329, 1e-12);
  EXPECT_NEAR(log.makespan, 9.8284271247461898, 1e-12);
  // Our validator agrees with Continuous-CBS's own costs, and finds no collision.
  const ValidationReport r = validateTimedPlan(p, log.plan);
  EXPECT_TRUE(r.errors.empty()) << r.errors[0];
  EXPECT_TRUE(r.collisions.empty()) << r.collisions.size();
  EXPECT_NEAR(r.soc, log.flowtime, 1e-9);
  EXPECT_NEAR(r.makespan, log.makespan, 1e-9);
  for (size_t i = 0; i < log.durations.size(); ++i)
    EXPECT_NEAR(log.plan.paths[i].back().t, log.durations[i], 1e-9);
}

// Seen while writing the ccbs_log fuzz target, which reports it under UBSan: a section's row
// of 1e300 was converted to int before the bounds check (undefined behaviour); it is a
// position off the map.
TEST(CcbsXml, ALogSectionFarOutsideTheGridIsNotAVertex) {
  const Problem p = loadCcbsGridProblem(kCcbs + "Examples/grid_map.xml", kCcbs + "Examples/grid_task.xml");
  const std::string log = kSource + "/tests/fuzz/regressions/ccbs_log/section-row-beyond-int";
  EXPECT_EQ(errorLine([&] { readCcbsLog(log, p); }, log, "is not a free cell of the map"), 7);
}

TEST(CcbsXml, WrittenLogHasContinuousCbsLayoutAndReadsBack) {
  const CcbsConfig config = readCcbsConfig(kCcbs + "Examples/config.xml");
  Problem p = loadCcbsGridProblem(kCcbs + "Examples/grid_map.xml", kCcbs + "Examples/grid_task.xml",
                                  -1, config);
  CcbsLog theirs = readCcbsLog(kCcbs + "Examples/grid_task_log.xml", p);
  // Add a wait of 2 in two pieces and a final rest at the goal to agent 1's path: the wait
  // is one section, the rest is dropped.
  TimedPath& path = theirs.plan.paths[1];
  const Waypoint first = path[0];
  for (Waypoint& w : path) w.t += 2;
  path.insert(path.begin(), {Waypoint{0, first.v}, Waypoint{1, first.v}});
  path.push_back({path.back().t + 5, path.back().v});

  const std::string out = mapf::testing::scratchPath("ccbs_log_test.xml");
  writeCcbsLog(out, p, theirs.plan, 0.5);
  const std::string text = ccbsLogText(p, theirs.plan, 0.5);
  EXPECT_EQ(text.find("<?xml version=\"1.0\" ?>"), 0u) << text.substr(0, 60);
  EXPECT_NE(text.find("<agent start_i=\"4\" start_j=\"8\" goal_i=\"8\" goal_j=\"1\"/>"),
            std::string::npos);
  EXPECT_NE(text.find("<summary time=\"0.5\" flowtime="), std::string::npos);
  EXPECT_NE(text.find("<section number=\"0\" start_i=\"5\" start_j=\"9\" goal_i=\"5\" "
                      "goal_j=\"9\" duration=\"2\"/>"),
            std::string::npos);

  const CcbsLog back = readCcbsLog(out, p);
  EXPECT_NEAR(back.time, 0.5, 1e-12);
  EXPECT_NEAR(back.flowtime, theirs.flowtime + 2, 1e-9);
  EXPECT_NEAR(back.makespan, theirs.makespan, 1e-9);
  ASSERT_EQ(back.plan.paths.size(), 13u);
  EXPECT_EQ(back.plan.paths[1].size(), theirs.plan.paths[1].size() - 2);  // merged, no rest
  EXPECT_NEAR(back.durations[1], theirs.durations[1] + 2, 1e-9);
  for (size_t i = 0; i < 13; ++i) {
    if (i == 1) continue;
    ASSERT_EQ(back.plan.paths[i].size(), theirs.plan.paths[i].size());
    for (size_t k = 0; k < back.plan.paths[i].size(); ++k) {
      EXPECT_EQ(back.plan.paths[i][k].v, theirs.plan.paths[i][k].v);
      EXPECT_NEAR(back.plan.paths[i][k].t, theirs.plan.paths[i][k].t, 1e-9);
    }
  }
}

namespace {

// The example roadmap, read here with tinyxml2 directly (nodes' first <data> is "x,y"; edges
// directed, Euclidean length), so that this test does not depend on io/graphml.
std::shared_ptr<Graph> exampleRoadmap() {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile((kCcbs + "Examples/roadmap.xml").c_str()), tinyxml2::XML_SUCCESS);
  auto g = std::make_shared<Graph>(2);
  const tinyxml2::XMLElement* graph = doc.RootElement()->FirstChildElement("graph");
  for (auto* n = graph->FirstChildElement("node"); n; n = n->NextSiblingElement("node")) {
    double x = 0, y = 0;
    EXPECT_EQ(std::sscanf(n->FirstChildElement("data")->GetText(), "%lf,%lf", &x, &y), 2);
    g->addVertex(Point{x, y, 0});
  }
  for (auto* e = graph->FirstChildElement("edge"); e; e = e->NextSiblingElement("edge"))
    g->addEdge(std::atoi(e->Attribute("source") + 1), std::atoi(e->Attribute("target") + 1));
  return g;
}

}  // namespace

TEST(CcbsXml, RoadmapLogReadsAndValidatesWithOneCollision) {
  auto g = exampleRoadmap();
  Problem p = makeGraphProblem(g, readCcbsAgents(kCcbs + "Examples/roadmap_task.xml", *g));
  const CcbsLog log = readCcbsLog(kCcbs + "Examples/roadmap_task_log.xml", p);
  ASSERT_EQ(log.plan.paths.size(), 10u);
  const ValidationReport r = validateTimedPlan(p, log.plan);
  EXPECT_TRUE(r.errors.empty()) << r.errors[0];
  EXPECT_NEAR(r.soc, log.flowtime, 1e-6);
  EXPECT_NEAR(r.makespan, log.makespan, 1e-6);
  // Continuous-CBS's own example plan is not collision-free at its radius sqrt(2)/4: agent 3
  // reaches node (169.033, 93.0901) at t = 77.97 while agent 0 leaves it (at t = 75.69)
  // towards (144.636, 94.1651); dense sampling (outside this project) finds their centres
  // 0.641 apart at t = 76.83, less than the sum of radii 0.707.
  ASSERT_EQ(r.collisions.size(), 1u);
  const CollisionReport& c = r.collisions[0];
  EXPECT_EQ(c.agents, (std::vector<int>{0, 3}));
  EXPECT_EQ(c.kind, "edge-edge");
  EXPECT_NEAR(c.tEnter, 76.674, 1e-3);
  EXPECT_NEAR(c.tExit, 76.985, 1e-3);
  EXPECT_LT(c.tEnter, 76.83);
  EXPECT_GT(c.tExit, 76.83);

  // Written back, the roadmap log names positions by the nodes' x, y as start_i, start_j.
  const std::string text = ccbsLogText(p, log.plan, log.time);
  EXPECT_NE(text.find("<agent start_id=\"136\" goal_id=\"50\"/>"), std::string::npos);
  EXPECT_NE(text.find("start_i=\"68\" start_j=\"55\""), std::string::npos);
}

TEST(CcbsXml, LogStartsWithACopyOfTheTaskFile) {
  Problem p = loadCcbsGridProblem(kCcbs + "Examples/grid_map.xml", kCcbs + "Examples/grid_task.xml",
                                  -1, readCcbsConfig(kCcbs + "Examples/config.xml"));
  const CcbsLog theirs = readCcbsLog(kCcbs + "Examples/grid_task_log.xml", p);
  // From their log file itself: its old <log> is replaced, not repeated.
  const std::string text = ccbsLogText(p, theirs.plan, 1.25, kCcbs + "Examples/grid_task_log.xml");
  EXPECT_EQ(countOf(kCcbs + "Examples/grid_task_log.xml", "<log>"), 1);
  size_t logs = 0;
  for (size_t k = text.find("<log>"); k != std::string::npos; k = text.find("<log>", k + 1)) ++logs;
  EXPECT_EQ(logs, 1u);
  EXPECT_NE(text.find("time=\"1.25\""), std::string::npos);

  const std::string out = mapf::testing::scratchPath("ccbs_log_copy_test.xml");
  writeCcbsLog(out, p, theirs.plan, 1.25, kCcbs + "Examples/grid_task.xml");
  EXPECT_EQ(readCcbsTasks(out).size(), 13u);  // a log is also a task file
  const CcbsLog back = readCcbsLog(out, p);
  EXPECT_NEAR(back.flowtime, theirs.flowtime, 1e-9);
  EXPECT_EQ(back.plan.paths.size(), 13u);
}
