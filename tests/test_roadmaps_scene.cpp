// Scene files: the bundled scenes parse as written; malformed scenes fail with file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <mapf/roadmaps/scene.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::roadmaps {
namespace {

const std::string kScenes = std::string(MAPF_SOURCE_DIR) + "/data/scenes/";

TEST(RoadmapsScene, WarehouseParses) {
  const Scene s = readScene(kScenes + "warehouse.yaml");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.bounds[0][1], 12);
  EXPECT_DOUBLE_EQ(s.bounds[1][1], 8);
  ASSERT_EQ(s.obstacles.size(), 7u);
  EXPECT_EQ(s.obstacles[4].type, "circle");
  EXPECT_EQ(s.obstacles[4].shape.kind(), geometry::ShapeKind::Disc);
  EXPECT_DOUBLE_EQ(s.obstacles[5].shape.yaw(), 0.5);
  // The polygon's reference point is its centroid; the shape holds the points around it.
  EXPECT_DOUBLE_EQ(s.obstacles[6].at.x, 0.4);
  EXPECT_NEAR(s.obstacles[6].at.y, 1.0 / 3, 1e-12);
  ASSERT_EQ(s.numAgents(), 3);
  EXPECT_EQ(s.agents[0].shape.kind(), geometry::ShapeKind::Disc);
  EXPECT_EQ(s.agents[1].shape.kind(), geometry::ShapeKind::Rectangle);
  EXPECT_EQ(s.agents[2].shape.describe(), "disc:0.25");  // "radius" alone
  EXPECT_DOUBLE_EQ(s.agents[2].speed, 1.5);
  EXPECT_DOUBLE_EQ(s.agents[1].start.x, 11.2);
  EXPECT_EQ(s.agents[1].line, 15);
  EXPECT_NEAR(s.maxBoundingRadius(), std::hypot(0.2, 0.15), 1e-12);
}

TEST(RoadmapsScene, ThreeDimensionalWithMesh) {
  const Scene s = readScene(kScenes + "shelves_3d.yaml");
  EXPECT_EQ(s.dimension, 3);
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.obstacles[3].type, "mesh");
  EXPECT_EQ(s.obstacles[3].shape.kind(), geometry::ShapeKind::ConvexMesh);
  EXPECT_NEAR(s.obstacles[3].at.x, 5, 1e-12);
  EXPECT_NEAR(s.obstacles[3].at.z, 2, 1e-12);
  EXPECT_EQ(s.agents[1].shape.kind(), geometry::ShapeKind::Capsule);
  EXPECT_DOUBLE_EQ(s.agents[1].speed, 0.8);
}

TEST(RoadmapsScene, JsonWithTheSameKeys) {
  const Scene s = parseScene(R"({"bounds": [[0, 4], [0, 3]],
    "obstacles": [{"type": "circle", "center": [2, 1.5], "radius": 0.5}],
    "agents": [{"start": [0.5, 0.5], "goal": [3.5, 2.5], "shape": {"type": "disc", "radius": 0.2}}]})",
                             "scene.json", "");
  EXPECT_EQ(s.dimension, 2);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].shape.radius(), 0.5);
  EXPECT_DOUBLE_EQ(s.agents[0].speed, 1);
}

// The error names the file and the line, and says what is wrong.
void expectError(const std::string& text, int line, const std::string& part) {
  try {
    parseScene(text, "bad.yaml", std::string(MAPF_SOURCE_DIR) + "/tests/data/scenes");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

const char* kHead = "bounds: [[0, 10], [0, 10]]\nobstacles:\n";

TEST(RoadmapsScene, MalformedScenesNameTheLine) {
  const std::string agent = "agents:\n  - {start: [1, 1], goal: [9, 9], radius: 0.3}\n";
  expectError(std::string(kHead) + "  - {type: box, center: [5, 5], size: [1, 1], colour: red}\n" + agent,
              3, "unknown key 'colour'");
  expectError(std::string(kHead) + "  - {type: box, center: [5, x], size: [1, 1]}\n" + agent, 3,
              "center[1] must be a finite number");
  expectError(std::string(kHead) + "  - {type: polygon, points: [[0, 0], [2, 0], [1, 0.2], [1, 2]]}\n" + agent,
              3, "obstacle 0");
  expectError(std::string(kHead) + "  - {type: cone, center: [5, 5]}\n" + agent, 3,
              "unknown obstacle type 'cone'");
  expectError(std::string(kHead) + "  - {type: sphere, center: [5, 5, 1], radius: 1}\n" + agent, 3,
              "3D scene");
  expectError(std::string(kHead) + "  - {type: circle, center: [5, 5], radius: 1}\n" +
                  "agents:\n  - {start: [1, 1], goal: [11, 9], radius: 0.3}\n",
              5, "goal is outside the bounds");
  expectError(std::string(kHead) + "  []\nagents:\n  - {start: [1, 1], goal: [9, 9], shape: {type: disc}}\n",
              5, "agent 0: shape");
  expectError(std::string(kHead) + "  []\nagents:\n  - {start: [1, 1], goal: [9, 9], speed: 0, radius: 1}\n",
              5, "speed must be > 0");
  expectError(std::string(kHead) + "  []\nagents:\n  - {start: [1, 1, 1], goal: [9, 9], radius: 1}\n",
              5, "start must have 2 coordinates");
  expectError("bounds: [[0, 10], [0, 10]]\nagents: [\n  {start: [1, 1]\n", 4, "");  // YAML syntax
  expectError("bounds: [[0, 10], [10, 0]]\nagents:\n  - {start: [1, 1], goal: [9, 9], radius: 1}\n", 1,
              "min < max");
  expectError("dimension: 3\nbounds: [[0, 9], [0, 9], [0, 9]]\nobstacles:\n  - {type: mesh, file: nothing.obj}\n" + agent,
              4, "obstacle 0: cannot open mesh file");
  expectError("dimension: 3\nbounds: [[0, 9], [0, 9], [0, 9]]\nagents:\n  - {start: [1, 1, 1], goal: [5, 5, 5], shape: {type: disc, radius: 0.2}}\n",
              4, "2D shape in a 3D scene");
  expectError("bounds: [[0, 10], [0, 10]]\n", 1, "missing key 'agents'");
}

TEST(RoadmapsScene, MeshFileErrorsNameTheObjLine) {
  try {
    parseScene("dimension: 3\nbounds: [[0, 9], [0, 9], [0, 9]]\nobstacles:\n  - {type: mesh, file: broken.obj}\n"
               "agents:\n  - {start: [1, 1, 1], goal: [5, 5, 5], radius: 0.2}\n",
               "bad.yaml", std::string(MAPF_SOURCE_DIR) + "/tests/data/scenes");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("broken.obj"), std::string::npos);
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace mapf::roadmaps
