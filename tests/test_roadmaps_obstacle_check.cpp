// The obstacle check of plans: exact contact intervals for discs and boxes against scene
// obstacles, touching allowed, bounds, the agent's own shape rather than its bounding disc.
#include <gtest/gtest.h>

#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_collision.hpp>

namespace mapf::roadmaps {
namespace {

Scene sceneWith(const std::string& agentShape) {
  return parseScene("bounds: [[0, 10], [0, 10]]\nobstacles:\n"
                    "  - {type: circle, center: [8, 8], radius: 0.5}\n"
                    "  - {type: box, center: [5, 5], size: [2, 2]}\n"
                    "agents:\n  - {start: [0.5, 5], goal: [9.5, 5], " + agentShape + "}\n",
                    "check.yaml", "");
}

// One agent moving straight from `a` to `b` at speed 1, then resting at b.
struct Line {
  Graph g{2};
  Plan plan;
  Line(Point a, Point b) {
    g.addVertex(a);
    g.addVertex(b);
    g.addEdge(0, 1);
    plan.paths = {{{0, 0}, {g.distance(0, 1), 1}}};
  }
};

TEST(RoadmapsObstacleCheck, DiscThroughABoxReportsTheExactInterval) {
  const Scene s = sceneWith("radius: 0.5");
  Line l({0.5, 5, 0}, {9.5, 5, 0});
  const auto errors = checkObstacles(s, l.g, l.plan);
  ASSERT_EQ(errors.size(), 1u);
  // The disc overlaps the box while its centre is in (3.5, 6.5): t = x - 0.5.
  EXPECT_EQ(errors[0], "agent 0: touches obstacle 1 (box) at t in [3, 6]");
}

TEST(RoadmapsObstacleCheck, TouchingIsAllowed) {
  const Scene s = sceneWith("radius: 0.5");
  Line l({0.5, 6.5, 0}, {9.5, 6.5, 0});  // slides along the box's top side
  EXPECT_TRUE(checkObstacles(s, l.g, l.plan).empty());
  Line below({0.5, 6.49, 0}, {9.5, 6.49, 0});
  EXPECT_EQ(checkObstacles(s, below.g, below.plan).size(), 1u);
}

TEST(RoadmapsObstacleCheck, TheAgentsOwnShapeIsChecked) {
  // A 1 x 0.2 box agent passes 0.15 above the box: its bounding disc (0.51) would not.
  const Scene s = sceneWith("shape: {type: box, size: [1, 0.2]}");
  Line l({1, 6.25, 0}, {9, 6.25, 0});
  EXPECT_TRUE(checkObstacles(s, l.g, l.plan).empty());
  const Scene disc = sceneWith("radius: 0.51");
  EXPECT_EQ(checkObstacles(disc, l.g, l.plan).size(), 1u);
}

TEST(RoadmapsObstacleCheck, RestingAtTheGoalAndWaitingCount) {
  const Scene s = sceneWith("radius: 0.3");
  // Ends next to the circle, overlapping it by 0.1: contact from arrival on, forever.
  Line l({0.5, 8, 0}, {7.4, 8, 0});
  const auto errors = checkObstacles(s, l.g, l.plan);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("obstacle 0 (circle) at t in [6.7, inf]"), std::string::npos) << errors[0];
}

TEST(RoadmapsObstacleCheck, LeavingTheBounds) {
  const Scene s = sceneWith("radius: 0.6");
  Line l({0.5, 2, 0}, {3, 2, 0});  // the disc starts 0.1 across the wall x = 0
  const auto errors = checkObstacles(s, l.g, l.plan);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "agent 0: leaves the bounds at t = 0");
}

}  // namespace
}  // namespace mapf::roadmaps

namespace mapf::roadmaps {
namespace {

// The roadmap's motion validator reports where a blocked motion first touches.
TEST(RoadmapsSceneCollision, FirstContactAlongAMotion) {
  const Scene s = parseScene("bounds: [[0, 10], [0, 10]]\nobstacles:\n"
                             "  - {type: box, center: [5, 5], size: [2, 2]}\n"
                             "agents:\n  - {start: [1, 5], goal: [9, 5], radius: 0.5}\n",
                             "fc.yaml", "");
  const SceneCollision c(s, geometry::Shape::disc(0.5));
  const auto through = c.firstContact({0.5, 5, 0}, {9.5, 5, 0});
  ASSERT_TRUE(through.has_value());
  EXPECT_NEAR(*through, 3.0 / 9.0, 1e-9);  // the disc reaches x = 3.5
  EXPECT_FALSE(c.motionValid({0.5, 5, 0}, {9.5, 5, 0}));
  EXPECT_FALSE(c.firstContact({0.5, 1, 0}, {9.5, 1, 0}).has_value());
  EXPECT_TRUE(c.motionValid({0.5, 1, 0}, {9.5, 1, 0}));
  const auto wall = c.firstContact({8, 1, 0}, {10, 1, 0});  // the disc meets x = 10 at x = 9.5
  ASSERT_TRUE(wall.has_value());
  EXPECT_NEAR(*wall, 0.75, 1e-12);
  EXPECT_TRUE(c.fclStateValid({2, 2, 0}));
  EXPECT_FALSE(c.fclStateValid({3.9, 5, 0}));
  EXPECT_TRUE(c.stateValid({3.5, 5, 0}));  // touching
  EXPECT_FALSE(c.stateValid({0.4, 5, 0}));  // across the wall
}

}  // namespace
}  // namespace mapf::roadmaps
