// OMPL roadmaps for scenes: deterministic for a seed, valid for the largest agent's disc,
// terminals added and joined, LazyPRM's edges checked, unreachable goals reported.
#include <gtest/gtest.h>

#include <cmath>

#include <mapf/io/graphml.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_collision.hpp>
#include <mapf/roadmaps/scene_problem.hpp>
#include "tool_runner.hpp"
#include <mapf/util/input_error.hpp>
#include "scratch_path.hpp"

namespace mapf::roadmaps {
namespace {

const std::string kScenes = std::string(MAPF_SOURCE_DIR) + "/data/scenes/";

RoadmapOptions options(RoadmapPlanner p, int vertices, unsigned seed) {
  RoadmapOptions o;
  o.planner = p;
  o.vertices = vertices;
  o.seed = seed;
  return o;
}

std::string graphMlText(const Graph& g, const std::string& name) {
  const std::string path = mapf::testing::scratchPath(name);
  writeGraphMl(path, g);
  return mapf::testing::readWholeFile(path);
}

const RoadmapPlanner kPlanners[] = {RoadmapPlanner::Prm, RoadmapPlanner::PrmStar,
                                    RoadmapPlanner::LazyPrm, RoadmapPlanner::Spars2};

TEST(RoadmapsBuild, SameSeedSameGraphMl) {
  const Scene s = readScene(kScenes + "warehouse.yaml");
  for (RoadmapPlanner p : kPlanners) {
    const RoadmapBuild a = buildRoadmap(s, options(p, 80, 5));
    const RoadmapBuild b = buildRoadmap(s, options(p, 80, 5));
    const std::string ta = graphMlText(a.graph, "seed_a.graphml");
    EXPECT_EQ(ta, graphMlText(b.graph, "seed_b.graphml")) << plannerName(p);
    EXPECT_GT(a.graph.numEdges(), 0) << plannerName(p);
  }
  const RoadmapBuild c = buildRoadmap(s, options(RoadmapPlanner::Prm, 80, 5));
  const RoadmapBuild d = buildRoadmap(s, options(RoadmapPlanner::Prm, 80, 6));
  EXPECT_NE(graphMlText(c.graph, "seed_c.graphml"), graphMlText(d.graph, "seed_d.graphml"));
}

TEST(RoadmapsBuild, EveryVertexAndEdgeIsFreeForTheLargestDisc) {
  for (const char* name : {"warehouse.yaml", "shelves_3d.yaml"}) {
    const Scene s = readScene(kScenes + name);
    for (RoadmapPlanner p : kPlanners) {
      const RoadmapBuild b = buildRoadmap(s, options(p, 100, 2));
      EXPECT_DOUBLE_EQ(b.radius, s.maxBoundingRadius());
      EXPECT_EQ(b.graph.dimension(), s.dimension);
      const geometry::Shape disc = s.dimension == 2 ? geometry::Shape::disc(b.radius)
                                                    : geometry::Shape::sphere(b.radius);
      const SceneCollision c(s, disc);
      const Graph& g = b.graph;
      for (VertexId u = 0; u < g.numVertices(); ++u) {
        ASSERT_TRUE(c.stateValid(g.position(u))) << name << " " << plannerName(p) << " vertex " << u;
        for (const Edge& e : g.neighbors(u)) {
          ASSERT_TRUE(c.motionValid(g.position(u), g.position(e.to)))
              << name << " " << plannerName(p) << " edge " << u << "-" << e.to;
          EXPECT_NEAR(e.weight, g.distance(u, e.to), 1e-12);
          EXPECT_TRUE(g.hasEdge(e.to, u));
        }
      }
      if (p == RoadmapPlanner::LazyPrm) EXPECT_GT(b.droppedEdges, 0) << name;
      else EXPECT_EQ(b.droppedEdges, 0);
    }
  }
}

TEST(RoadmapsBuild, StartsAndGoalsAreJoinedVertices) {
  const Scene s = readScene(kScenes + "crossing_corridors.yaml");
  RoadmapOptions o = options(RoadmapPlanner::Prm, 100, 1);
  o.terminalNeighbors = 4;
  const RoadmapBuild b = buildRoadmap(s, o);
  // 8 terminals, but agent 3 starts where agent 2 ends and ends where it starts: 6 points.
  EXPECT_EQ(b.graph.numVertices(), b.plannerVertices + 6);
  EXPECT_EQ(b.starts[3], b.goals[2]);
  EXPECT_TRUE(b.unreachable.empty());
  for (int i = 0; i < s.numAgents(); ++i) {
    EXPECT_EQ(vertexAt(b.graph, s.agents[i].start), b.starts[i]);
    EXPECT_EQ(vertexAt(b.graph, s.agents[i].goal), b.goals[i]);
    EXPECT_EQ(b.graph.neighbors(b.starts[i]).size(), 4u);
  }
  // The problem snaps to those vertices; the written roadmap reads back the same.
  const std::string path = mapf::testing::scratchPath("cc.graphml");
  writeGraphMl(path, b.graph);
  const auto g = std::make_shared<const Graph>(readGraphMl(path, EdgeWeights::Euclidean));
  EXPECT_EQ(g->numVertices(), b.graph.numVertices());
  EXPECT_EQ(g->numEdges(), b.graph.numEdges());
  const Problem p = makeSceneProblem(s, g);
  for (int i = 0; i < s.numAgents(); ++i) {
    EXPECT_EQ(p.agents[i].start, b.starts[i]);
    EXPECT_EQ(p.agents[i].goal, b.goals[i]);
    EXPECT_DOUBLE_EQ(p.agents[i].radius, 0.3);
  }
}

const char* kWalled = R"(bounds: [[0, 10], [0, 4]]
obstacles:
  - {type: box, center: [5, 2], size: [0.5, 4]}
agents:
  - {start: [1, 2], goal: [9, 2], radius: 0.3}
  - {start: [1, 1], goal: [2, 3], radius: 0.3}
)";

TEST(RoadmapsBuild, UnreachableGoalIsReported) {
  const Scene s = parseScene(kWalled, "walled.yaml", "");
  const RoadmapBuild b = buildRoadmap(s, options(RoadmapPlanner::Prm, 60, 1));
  EXPECT_EQ(b.unreachable, std::vector<int>{0});
}

TEST(RoadmapsBuild, StartInsideAnObstacleIsAnInputError) {
  const Scene s = parseScene(R"(bounds: [[0, 10], [0, 4]]
obstacles:
  - {type: circle, center: [5, 2], radius: 1}
agents:
  - {start: [1, 2], goal: [9, 2], radius: 0.3}
  - {start: [5.5, 2], goal: [9, 3], radius: 0.3}
)",
                             "blocked.yaml", "");
  try {
    buildRoadmap(s, options(RoadmapPlanner::Prm, 20, 1));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("agent 1: start"), std::string::npos) << e.what();
  }
}

TEST(RoadmapsBuild, ToolWarnsAndExitsOneWhenAGoalIsUnreachable) {
  const std::string scene = mapf::testing::scratchPath("walled.yaml");
  { std::ofstream(scene) << kWalled; }
  const std::string out = mapf::testing::scratchPath("walled.graphml");
  std::remove(out.c_str());
  const auto r = mapf::testing::runTool("roadmap build " + scene + " --vertices 60 -o " + out, "walled");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("warning: agent 0:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("agent 1"), std::string::npos) << r.err;
  EXPECT_FALSE(mapf::testing::readWholeFile(out).empty());
  const auto bad = mapf::testing::runTool("roadmap build " + scene + " --planner rrt -o " + out, "walled2");
  EXPECT_EQ(bad.exitCode, 2);
}

}  // namespace
}  // namespace mapf::roadmaps
