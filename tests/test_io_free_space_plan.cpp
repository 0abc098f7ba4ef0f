// readFreeSpacePlan: a plan's own positions become the vertices of a graph of its moves,
// after the problem's vertices (the agents' starts and goals); readPlan reads Continuous-CBS
// logs too.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/free_space_vertices.hpp>
#include <mapf/io/plan_io.hpp>
#include <mapf/api/validate.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::expectInputError;
using mapf::testing::writeScratch;

namespace {

// Two discs of radius 0.2 in the plane: agent 0 from (0, 0) to (2, 0), agent 1 from (2, 1)
// to (0, 1); the graph holds only those four points.
Problem endpointProblem(int dimension = 2) {
  auto g = std::make_shared<Graph>(dimension);
  for (const Point& p : {Point{0, 0, 0}, Point{2, 0, 0}, Point{2, 1, 0}, Point{0, 1, 0}}) g->addVertex(p);
  std::vector<Agent> agents(2);
  agents[0].start = 0;
  agents[0].goal = 1;
  agents[1].start = 2;
  agents[1].goal = 3;
  for (Agent& a : agents) a.radius = 0.2;
  return makeGraphProblem(g, agents);
}

// The problem moved onto the graph of the plan's motions, as `mapf validate` does.
ValidationReport validateFreeSpace(Problem p, FreeSpacePlan read) {
  p.graph = std::make_shared<const Graph>(std::move(read.graph));
  return validate(p, read.plan);
}

}  // namespace

TEST(FreeSpaceVertices, GivenVerticesFirstWithinToleranceThenEachNewPositionOnce) {
  Graph given(2);
  given.addVertex({1, 1, 0});
  given.addVertex({3, 1, 0});
  FreeSpaceVertices vertices(given);
  EXPECT_EQ(vertices.at({1 + 1e-12, 1, 0}), 0);  // VertexLookup's tolerance
  EXPECT_EQ(vertices.at({2, 1, 0}), 2);
  EXPECT_EQ(vertices.at({2, 2, 0}), 3);
  EXPECT_EQ(vertices.at({2, 1, 0}), 2);
  EXPECT_EQ(vertices.at({3, 1, 0}), 1);
  const Plan plan{{{{0, 0}, {1, 2}, {1.5, 2}, {2.5, 1}}}};
  const Graph g = vertices.motionGraph(plan);
  ASSERT_EQ(g.numVertices(), 4);
  EXPECT_EQ(g.position(3).y, 2);
  EXPECT_EQ(g.numEdges(), 2);  // 0 -> 2 and 2 -> 1; the wait needs none
  EXPECT_TRUE(g.hasEdge(0, 2));
  EXPECT_TRUE(g.hasEdge(2, 1));
  EXPECT_DOUBLE_EQ(*g.edgeWeight(0, 2), 1.0);  // the Euclidean length
  EXPECT_FALSE(g.hasEdge(2, 0));
}

TEST(FreeSpacePlan, PositionsBecomeVerticesAndVertexIdsBesideThemAreIgnored) {
  const Problem p = endpointProblem();
  // "v" 7 and 9 are ids of some roadmap not given: x, y are the position.
  const std::string file = writeScratch("free_space_plan.json",
                                        "{\"agents\": [\n"
                                        "{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0, \"y\": 0, \"v\": 7}, "
                                        "{\"t\": 1, \"x\": 1, \"y\": 0, \"v\": 9}, {\"t\": 2, \"x\": 2, \"y\": 0}]},\n"
                                        "{\"id\": 1, \"path\": [{\"t\": 0, \"x\": 2, \"y\": 1}, {\"t\": 2, \"x\": 0, \"y\": 1}]}\n"
                                        "]}\n");
  const FreeSpacePlan read = readFreeSpacePlan(file, p);
  EXPECT_EQ(read.vertexIdLine, 0);
  ASSERT_EQ(read.graph.numVertices(), 5);  // the four endpoints, then (1, 0)
  EXPECT_EQ(read.graph.position(4).x, 1);
  ASSERT_EQ(read.plan.paths.size(), 2u);
  EXPECT_EQ(read.plan.paths[0][0].v, 0);
  EXPECT_EQ(read.plan.paths[0][1].v, 4);
  EXPECT_EQ(read.plan.paths[0][2].v, 1);
  EXPECT_EQ(read.plan.paths[1][1].v, 3);
  const ValidationReport r = validateFreeSpace(p, read);
  EXPECT_TRUE(r.valid) << (r.errors.empty() ? "" : r.errors[0]);
  EXPECT_DOUBLE_EQ(r.soc, 4);
}

TEST(FreeSpacePlan, MotionsAreCheckedAsWritten) {
  const Problem p = endpointProblem();
  // Agent 1 cuts down to y = 0.2 at t = 1, where agent 0 passes: their discs overlap.
  const std::string file = writeScratch("free_space_cut.json",
                                        "{\"agents\": [\n"
                                        "{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0, \"y\": 0}, {\"t\": 2, \"x\": 2, \"y\": 0}]},\n"
                                        "{\"id\": 1, \"path\": [{\"t\": 0, \"x\": 2, \"y\": 1}, "
                                        "{\"t\": 1.2806248474865698, \"x\": 1, \"y\": 0.2}, "
                                        "{\"t\": 2.5612496949731396, \"x\": 0, \"y\": 1}]}\n"
                                        "]}\n");
  const ValidationReport r = validateFreeSpace(p, readFreeSpacePlan(file, p));
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].agents, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");
}

TEST(FreeSpacePlan, AWaypointWithAVertexIdAloneIsNoted) {
  const std::string file = writeScratch("free_space_ids.json",
                                        "{\"agents\": [\n"
                                        "{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0, \"y\": 0}, {\"t\": 2, \"x\": 2, \"y\": 0}]},\n"
                                        "{\"id\": 1, \"path\": [{\"t\": 0, \"v\": 2},\n"
                                        "  {\"t\": 2, \"v\": 3}]}\n"
                                        "]}\n");
  EXPECT_EQ(readFreeSpacePlan(file, endpointProblem()).vertexIdLine, 3);
}

TEST(FreeSpacePlan, MalformedFilesAreStillInputErrors) {
  const std::string file = writeScratch("free_space_bad.json",
                                        "{\"agents\": [\n"
                                        "{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0, \"y\": 0}, {\"t\": -1, \"x\": 2, \"y\": 0}]}\n"
                                        "]}\n");
  expectInputError([&] { readFreeSpacePlan(file, endpointProblem()); }, file + ":2:", "comes before");
}

TEST(FreeSpacePlan, AContinuousCbsLogInFreeSpaceTakesItsIJAsXY) {
  const std::string file = writeScratch("free_space_log.xml",
                                        "<root><log><summary time=\"0\" flowtime=\"4\" makespan=\"2\"/>\n"
                                        "<agent number=\"0\"><path duration=\"2\">\n"
                                        "<section number=\"0\" start_i=\"0\" start_j=\"0\" goal_i=\"1.5\" goal_j=\"0\" duration=\"1.5\"/>\n"
                                        "<section number=\"1\" start_i=\"1.5\" start_j=\"0\" goal_i=\"2\" goal_j=\"0\" duration=\"0.5\"/>\n"
                                        "</path></agent>\n"
                                        "<agent number=\"1\"><path duration=\"2\">\n"
                                        "<section number=\"0\" start_i=\"2\" start_j=\"1\" goal_i=\"0\" goal_j=\"1\" duration=\"2\"/>\n"
                                        "</path></agent></log></root>\n");
  const Problem p = endpointProblem();
  const FreeSpacePlan read = readFreeSpacePlan(file, p);
  ASSERT_EQ(read.graph.numVertices(), 5);
  EXPECT_EQ(read.graph.position(4).x, 1.5);
  const ValidationReport r = validateFreeSpace(p, read);
  EXPECT_TRUE(r.valid) << (r.errors.empty() ? "" : r.errors[0]);
}

TEST(PlanIo, ReadPlanReadsAContinuousCbsLogByItsContent) {
  // The upstream grid example under any file name: '<' starts an XML log.
  const std::string examples = mapf::testing::benchmarkData("ccbs/Examples/");
  CcbsConfig config;
  config.connectedness = 3;
  const Problem p = loadCcbsGridProblem(examples + "grid_map.xml", examples + "grid_task.xml", -1, config);
  const std::string copy = mapf::testing::scratchDir() + "/log_without_extension";
  std::filesystem::copy_file(examples + "grid_task_log.xml", copy, std::filesystem::copy_options::overwrite_existing);
  const Plan fromReadPlan = readPlan(copy, p);
  const Plan fromLogReader = readCcbsLog(examples + "grid_task_log.xml", p).plan;
  ASSERT_EQ(fromReadPlan.paths.size(), 13u);
  for (size_t i = 0; i < fromReadPlan.paths.size(); ++i) {
    ASSERT_EQ(fromReadPlan.paths[i].size(), fromLogReader.paths[i].size());
    for (size_t k = 0; k < fromReadPlan.paths[i].size(); ++k) {
      EXPECT_EQ(fromReadPlan.paths[i][k].v, fromLogReader.paths[i][k].v);
      EXPECT_EQ(fromReadPlan.paths[i][k].t, fromLogReader.paths[i][k].t);
    }
  }
  EXPECT_TRUE(validate(p, fromReadPlan).valid);
}

TEST(PlanIo, ALogOutsideTheMapIsListedAsOffTheGraph) {
  const std::string examples = mapf::testing::benchmarkData("ccbs/Examples/");
  const Problem p = loadCcbsGridProblem(examples + "grid_map.xml", examples + "grid_task.xml", 1);
  // Agent 0 of the example starts at (i, j) = (4, 8); row -1 is outside the map.
  const std::string file = writeScratch("log_outside.xml",
                                        "<root><log><summary time=\"0\" flowtime=\"1\" makespan=\"1\"/>\n"
                                        "<agent number=\"0\"><path duration=\"1\">\n"
                                        "<section number=\"0\" start_i=\"4\" start_j=\"8\" goal_i=\"-1\" goal_j=\"8\" duration=\"5\"/>\n"
                                        "</path></agent></log></root>\n");
  std::vector<std::string> offGraph;
  const Plan plan = readPlan(file, p, &offGraph);
  ASSERT_EQ(offGraph.size(), 1u);
  EXPECT_EQ(offGraph[0], file + ":3: agent 0, section 0: (i, j) = (-1, 8) is not a free cell of the map (i = row, j = column)");
  ASSERT_EQ(plan.paths.size(), 1u);
  EXPECT_EQ(plan.paths[0].back().v, kNoVertex);
  // Without a list it is an InputError.
  expectInputError([&] { readPlan(file, p); }, file + ":3:", "is not a free cell");
}
