// Agents with a "shape" in mapf's instance file: every shape type, and malformed shapes
// rejected with the file and line of the shape.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <mapf/io/instance.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::copyFixtureToScratch;
using mapf::testing::expectInputError;
using mapf::testing::writeScratch;

namespace {

// An instance on the 2D (small.map grid or ompl_roadmap) or 3D roadmap whose agent 0 is on
// line 4 and has the given extra members.
std::string instance(const std::string& source, const std::string& start, const std::string& extra) {
  return "{\n  " + source + ",\n  \"agents\": [\n    {\"start\": " + start + ", \"goal\": " + start +
         extra + "}\n  ]\n}\n";
}
const std::string kGrid = "\"map\": \"small.map\"";
const std::string kRoadmap2d = "\"roadmap\": \"ompl_roadmap.graphml\"";
const std::string kRoadmap3d = "\"roadmap\": \"roadmap3d.graphml\"";

Agent readAgent(const std::string& name, const std::string& text) {
  copyFixtureToScratch("small.map");
  copyFixtureToScratch("ompl_roadmap.graphml");
  copyFixtureToScratch("roadmap3d.graphml");
  return readInstance(writeScratch(name, text)).agents.at(0);
}

}  // namespace

TEST(IoInstanceShapes, ReadsEveryShapeType) {
  struct Case {
    std::string source, start, shape, text;
    double radius;
  };
  const Case cases[] = {
      {kGrid, "[0, 0]", R"({"type": "disc", "radius": 0.4})", "disc:0.4", 0.4},
      {kGrid, "[0, 0]", R"({"type": "box", "size": [0.8, 0.6], "yaw": 0.3})", "box:0.8x0.6@0.3", 0.5},
      {kRoadmap2d, "0", R"({"type": "box", "size": [0.8, 0.6]})", "box:0.8x0.6", 0.5},
      {kRoadmap2d, "0", R"({"type": "polygon", "points": [[0, 0], [0.3, 0], [0, 0.4]]})",
       "polygon:0,0;0.3,0;0,0.4", 0.4},
      {kRoadmap3d, "0", R"({"type": "sphere", "radius": 0.25})", "sphere:0.25", 0.25},
      {kRoadmap3d, "0", R"({"type": "box", "size": [2, 3, 6]})", "box:2x3x6", 3.5},
      {kRoadmap3d, "0", R"({"type": "capsule", "radius": 0.2, "length": 1})", "capsule:0.2x1", 0.7},
      {kRoadmap3d, "0", R"({"type": "mesh", "points": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]})",
       "mesh:0,0,0;1,0,0;0,1,0;0,0,1", 1},
  };
  int k = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.shape);
    const Agent a = readAgent("shape_" + std::to_string(k++) + ".json",
                              instance(c.source, c.start, ", \"shape\": " + c.shape));
    EXPECT_EQ(a.shape, c.text);
    EXPECT_NEAR(a.radius, c.radius, 1e-12);
  }
  // "radius" alone is a disc, as before: no shape text.
  const Agent disc = readAgent("radius_only.json", instance(kGrid, "[0, 0]", ", \"radius\": 0.3"));
  EXPECT_EQ(disc.shape, "");
  EXPECT_EQ(disc.radius, 0.3);
}

TEST(IoInstanceShapes, MalformedShapesNameTheLine) {
  struct Case {
    std::string source, start, extra;
    int line;
    std::string what;
  };
  const Case cases[] = {
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"disc\"}", 4, "agent 0: shape: a disc shape needs \"radius\""},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"disc\", \"radius\": -1}", 4,
       "disc radius must be a positive number"},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"box\", \"size\": [1]}", 4, "\"size\": [w, h] or [w, h, d]"},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"box\", \"size\": [1, \"2\"]}", 4,
       "agent 0: shape: size must be a number"},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"box\", \"size\": [1, 1], \"yaw\": \"x\"}", 4, "yaw"},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"polygon\", \"points\": [[0, 0], [1, 0]]}", 4,
       "at least 3 points"},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"polygon\", \"points\": [[0, 0], [1, 1], [2, 2]]}", 4,
       "collinear"},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"disc\", \"radius\": 1, \"colour\": 1}", 4,
       "unknown key \"colour\""},
      {kGrid, "[0, 0]", ", \"shape\": {\"radius\": 1}", 4, "has no \"type\""},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"star\"}", 4, "unknown shape type \"star\""},
      {kGrid, "[0, 0]", ", \"shape\": {\"type\": \"sphere\", \"radius\": 1}", 4,
       "agent 0: shape: a 3D sphere on a 2D grid map"},
      {kRoadmap3d, "0", ", \"shape\": {\"type\": \"box\", \"size\": [1, 1]}", 4,
       "agent 0: shape: a 2D box on a 3D roadmap"},
      {kRoadmap2d, "0", ", \"shape\": {\"type\": \"capsule\", \"radius\": 1, \"length\": 2}", 4,
       "a 3D capsule on a 2D roadmap"},
      {kRoadmap3d, "0",
       ", \"shape\": {\"type\": \"mesh\", \"points\": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}", 4,
       "coplanar"},
      {kGrid, "[0, 0]", ", \"radius\": 0.5, \"shape\": {\"type\": \"disc\", \"radius\": 0.4}", 4,
       "give \"radius\" (a disc) or \"shape\", not both"},
  };
  // A shape spread over lines: the error names the line of the shape object.
  copyFixtureToScratch("small.map");
  const std::string multiline =
      "{\n  \"map\": \"small.map\",\n  \"agents\": [\n    {\"start\": [0, 0], \"goal\": [0, 0],\n"
      "     \"shape\":\n       {\"type\": \"box\",\n        \"size\": [1, -1]}}\n  ]\n}\n";
  expectInputError([&] { readInstance(writeScratch("multiline.json", multiline)); },
                   "multiline.json:6:", "box height must be a positive number");
  int k = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.extra);
    const std::string name = "bad_shape_" + std::to_string(k++) + ".json";
    copyFixtureToScratch("small.map");
    copyFixtureToScratch("ompl_roadmap.graphml");
    copyFixtureToScratch("roadmap3d.graphml");
    const std::string path = writeScratch(name, instance(c.source, c.start, c.extra));
    expectInputError([&] { readInstance(path); }, name + ":" + std::to_string(c.line) + ":", c.what);
  }
}
