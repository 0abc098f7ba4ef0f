// A scene's problem before any roadmap (endpointGraph) and a plan in its free space, checked
// by validateInScene as `mapf validate --scene S --plan P` does without --roadmap.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <mapf/io/plan_io.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_problem.hpp>
#include "io_test_util.hpp"

namespace mapf::roadmaps {
namespace {

// A wall from y = 0 to 2 at x = 5; two discs of radius 0.3, agent 1 starting at agent 0's goal.
const char* kWall = R"(bounds: [[0, 10], [0, 4]]
obstacles:
  - {type: box, center: [5, 1], size: [0.5, 2]}
agents:
  - {start: [1, 1], goal: [9, 3], radius: 0.3}
  - {start: [9, 3], goal: [9, 1], radius: 0.3}
)";

// Agent 0 in a straight line from (1, 1) to (9, 3), or by way of (5, 2.5) above the wall;
// agent 1 first moves down out of its way.
std::string plan(bool aboveTheWall) {
  const std::string second = aboveTheWall ? "{\"t\": 4.272001872658765, \"x\": 5, \"y\": 2.5}, "
                                            "{\"t\": 8.30313074680804, \"x\": 9, \"y\": 3}"
                                          : "{\"t\": 8.246211251235321, \"x\": 9, \"y\": 3}";
  return "{\"agents\": [\n"
         "{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 1, \"y\": 1}, " + second + "]},\n"
         "{\"id\": 1, \"path\": [{\"t\": 0, \"x\": 9, \"y\": 3}, {\"t\": 2, \"x\": 9, \"y\": 1}]}\n"
         "]}\n";
}

ValidationReport check(const Scene& scene, const std::string& name, const std::string& text) {
  Problem p = makeSceneProblem(scene, endpointGraph(scene));
  FreeSpacePlan read = readFreeSpacePlan(mapf::testing::writeScratch(name, text), p);
  p.graph = std::make_shared<const Graph>(std::move(read.graph));
  return validateInScene(scene, p, read.plan);
}

}  // namespace

TEST(RoadmapsFreeSpace, EndpointGraphHasEachStartAndGoalOnceAndNoEdges) {
  const Scene s = parseScene(kWall, "wall.yaml", "");
  const auto g = endpointGraph(s);
  EXPECT_EQ(g->numVertices(), 3);  // agent 1 starts at agent 0's goal
  EXPECT_EQ(g->numEdges(), 0);
  const Problem p = makeSceneProblem(s, g);
  EXPECT_EQ(p.agents[0].goal, p.agents[1].start);
  EXPECT_DOUBLE_EQ(p.agents[0].radius, 0.3);
}

TEST(RoadmapsFreeSpace, APlanThroughTheWallTouchesItAndOneAboveItIsValid) {
  const Scene s = parseScene(kWall, "wall.yaml", "");
  const ValidationReport through = check(s, "wall_through.json", plan(false));
  EXPECT_FALSE(through.valid);
  ASSERT_EQ(through.errors.size(), 1u);
  EXPECT_EQ(through.errors[0].rfind("agent 0: touches obstacle 0 (box) at t in [", 0), 0u) << through.errors[0];
  const ValidationReport above = check(s, "wall_above.json", plan(true));
  EXPECT_TRUE(above.valid) << (above.errors.empty() ? "" : above.errors[0]);
  EXPECT_NEAR(above.soc, 8.30313074680804 + 2, 1e-12);
}

}  // namespace mapf::roadmaps
