#include <gtest/gtest.h>

#include <mapf/io/instance.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::copyFixtureToScratch;
using mapf::testing::expectInputError;
using mapf::testing::fixture;
using mapf::testing::writeScratch;

TEST(IoInstance, ReadsGridInstance) {
  const Problem p = readInstance(fixture("instance_grid.json"));
  ASSERT_TRUE(p.onGrid());
  EXPECT_EQ(p.grid->neighborhood(), 8);
  EXPECT_EQ(p.grid->map().width(), 5);
  EXPECT_EQ(p.grid->map().height(), 4);
  EXPECT_EQ(p.mapName, "small.map");
  EXPECT_EQ(p.scenName, "small swap");
  ASSERT_EQ(p.numAgents(), 2);
  EXPECT_EQ(p.agents[0].start, p.grid->vertexAt(0, 0));
  EXPECT_EQ(p.agents[0].goal, p.grid->vertexAt(4, 2));
  EXPECT_EQ(p.agents[0].radius, 0);
  EXPECT_EQ(p.agents[0].speed, 1);
  EXPECT_EQ(p.agents[1].start, p.grid->vertexAt(4, 2));
  EXPECT_EQ(p.agents[1].radius, 0.25);
  EXPECT_EQ(p.agents[1].speed, 2);
  EXPECT_EQ(p.rules.forbidden.toString(), "following,cycle,swapping");  // closed under dominance
  EXPECT_EQ(p.rules.atTarget, AtTarget::Disappear);
  EXPECT_EQ(p.rules.objective, Objective::Makespan);
}

TEST(IoInstance, ReadsRoadmapInstanceWithIdsAndCoordinates) {
  const Problem p = readInstance(fixture("instance_roadmap.json"));
  ASSERT_FALSE(p.onGrid());
  EXPECT_EQ(p.g().numVertices(), 4);
  EXPECT_EQ(p.mapName, "ompl_roadmap.graphml");
  EXPECT_EQ(p.scenName, "instance_roadmap.json");
  ASSERT_EQ(p.numAgents(), 2);
  EXPECT_EQ(p.agents[0].start, 0);
  EXPECT_EQ(p.agents[0].goal, 2);  // [3, 4]
  EXPECT_EQ(p.agents[1].start, 1);  // [3, 0]
  EXPECT_EQ(p.agents[1].goal, 0);
  EXPECT_EQ(p.rules.forbidden.toString(), "vertex,edge,swapping");  // defaults
  EXPECT_EQ(p.rules.atTarget, AtTarget::Stay);
  EXPECT_EQ(p.rules.objective, Objective::SumOfCosts);
}

TEST(IoInstance, DefaultsAndForbidForms) {
  copyFixtureToScratch("small.map");
  const std::string path = writeScratch("defaults.json",
                                        "{\"map\": \"small.map\", \"agents\": [{\"start\": [0, 0], "
                                        "\"goal\": [0, 2]}], \"rules\": {\"forbid\": \"edge\"}}");
  const Problem p = readInstance(path);
  EXPECT_EQ(p.grid->neighborhood(), 4);
  EXPECT_EQ(p.rules.forbidden.toString(), "edge");
  EXPECT_EQ(p.rules.atTarget, AtTarget::Stay);
  const std::string none = writeScratch("none.json",
                                        "{\"map\": \"small.map\", \"agents\": [{\"start\": [0, 0], "
                                        "\"goal\": [0, 2]}], \"rules\": {\"forbid\": []}}");
  EXPECT_TRUE(readInstance(none).rules.forbidden.kinds().empty());
}

TEST(IoInstance, MalformedInstancesNameTheLine) {
  copyFixtureToScratch("small.map");
  copyFixtureToScratch("ompl_roadmap.graphml");
  struct Case {
    std::string text;
    int line;
    std::string what;
  };
  // Agent lines: the agents list of `grid(...)` starts on line 3, agent i is on line 4 + i.
  const auto grid = [](const std::string& agents, const std::string& extra = "") {
    return "{\n  \"map\": \"small.map\",\n  \"agents\": [\n" + agents + "\n  ]" + extra + "\n}\n";
  };
  const std::string a0 = "    {\"start\": [0, 0], \"goal\": [1, 0]}";
  const std::vector<Case> cases = {
      {grid(a0 + ",\n    {\"start\": [0, 2], \"goal\": [40, 3]}"), 5,
       "agent 1: goal [40, 3] is outside the map (5 x 4)"},
      {grid("    {\"start\": [2, 0], \"goal\": [1, 0]}"), 4, "agent 0: start [2, 0] is a blocked cell"},
      {grid("    {\"start\": [0, 0], \"goal\": [0, 3]}"), 4, "goal [0, 3] is a blocked cell"},  // 'T'
      {grid("    {\"start\": 3, \"goal\": [1, 0]}"), 4, "on a grid map give the cell as [x, y]"},
      {grid("    {\"start\": [0, 0.5], \"goal\": [1, 0]}"), 4, "start y must be an integer"},
      {grid("    {\"start\": [0], \"goal\": [1, 0]}"), 4, "start must be a cell [x, y]"},
      {grid("    {\"start\": [0, 0]}"), 4, "agent 0 has no \"goal\""},
      {grid("    {\"start\": [0, 0], \"goal\": [1, 0], \"shap\": \"disc\"}"), 4,
       "unknown key \"shap\" in agent 0"},
      {grid("    {\"start\": [0, 0], \"goal\": [1, 0], \"shape\": \"disc\"}"), 4,
       "agent 0: shape must be an object"},
      {grid("    {\"start\": [0, 0], \"goal\": [1, 0], \"radius\": -1}"), 4, "radius must not be negative"},
      {grid("    {\"start\": [0, 0], \"goal\": [1, 0], \"speed\": 0}"), 4, "speed must be positive"},
      {grid("    {\"start\": [0, 0], \"goal\": [1, 0], \"radius\": \"big\"}"), 4, "radius must be a number"},
      {grid("    [0, 0]"), 4, "agent 0 must be an object"},
      {grid(""), 3, "\"agents\" is empty"},
      {grid(a0, ",\n  \"neighbourhood\": 8"), 6, "unknown key \"neighbourhood\""},
      {grid(a0, ",\n  \"neighborhood\": 6"), 6, "must be 4, 8, 16 or 32"},
      {grid(a0, ",\n  \"roadmap\": \"ompl_roadmap.graphml\""), 6, "not both"},
      {grid(a0, ",\n  \"rules\": {\"forbid\": [\"vertex\", \"swap\"]}"), 6, "unknown conflict kind \"swap\""},
      {grid(a0, ",\n  \"rules\": {\"forbid\": \"vertex,swap\"}"), 6, "unknown conflict kind 'swap'"},
      {grid(a0, ",\n  \"rules\": {\"at_target\": \"vanish\"}"), 6, "\"stay\" or \"disappear\""},
      {grid(a0, ",\n  \"rules\": {\"objective\": \"time\"}"), 6, "\"soc\", \"makespan\" or \"fuel\""},
      {grid(a0, ",\n  \"rules\": {\"objectives\": \"soc\"}"), 6, "unknown key \"objectives\" in \"rules\""},
      {grid(a0, ",\n  \"rules\": [\"vertex\"]"), 6, "\"rules\" must be an object"},
      {"{\n  \"agents\": []\n}", 1, "needs a \"map\" or a \"roadmap\""},
      {"{\n  \"map\": \"missing.map\",\n  \"agents\": []\n}", 2, "cannot open map file"},
      {"{\n  \"map\": 5,\n  \"agents\": []\n}", 2, "\"map\" must be a string"},
      {"{\n  \"map\": \"small.map\"\n}", 1, "the instance has no \"agents\""},
      {"{\n  \"map\": \"small.map\",\n  \"agents\": [\n    {\"start\": [0, 0] \"goal\": [1, 0]}\n  ]\n}", 4,
       "expected ',' or '}'"},
      {"[1, 2]", 1, "the instance must be an object"},
      {"{\n  \"roadmap\": \"ompl_roadmap.graphml\",\n  \"neighborhood\": 8,\n  \"agents\": []\n}", 3,
       "applies to grid maps only"},
      {grid(a0, ",\n  \"edge_weights\": \"length\""), 6, "applies to roadmaps only"},
      {"{\n  \"roadmap\": \"ompl_roadmap.graphml\",\n  \"edge_weights\": \"euclid\",\n  \"agents\": []\n}", 3,
       "must be \"file\" or \"length\""},
      {"{\n  \"roadmap\": \"ompl_roadmap.graphml\",\n  \"agents\": [\n    {\"start\": 9, \"goal\": 0}\n  ]\n}", 4,
       "start vertex 9 is not in the roadmap (it has 4 vertices)"},
      {"{\n  \"roadmap\": \"ompl_roadmap.graphml\",\n  \"agents\": [\n    {\"start\": 0, \"goal\": [3, 4.5]}\n  ]\n}",
       4, "goal [3, 4.5] is not the position of any roadmap vertex"},
      {"{\n  \"roadmap\": \"ompl_roadmap.graphml\",\n  \"agents\": [\n    {\"start\": 0, \"goal\": [3, 4, 0]}\n  ]\n}",
       4, "vertex id or its coordinates [x, y]"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ":\n" + cases[i].text);
    const std::string name = "bad_instance_" + std::to_string(i) + ".json";
    const std::string path = writeScratch(name, cases[i].text);
    expectInputError([&] { readInstance(path); }, name + ":" + std::to_string(cases[i].line) + ":",
                     cases[i].what);
  }
}

TEST(IoInstance, ErrorsInTheMapNameTheMapFile) {
  writeScratch("broken.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
  const std::string path =
      writeScratch("uses_broken.json", "{\"map\": \"broken.map\", \"agents\": [{\"start\": [0, 0], \"goal\": [1, 0]}]}");
  expectInputError([&] { readInstance(path); }, "broken.map:6:", "row has 2 cells");
}

TEST(IoInstance, RoadmapPathsResolveAgainstTheInstanceDirectory) {
  // The fixture names "ompl_roadmap.graphml" relative to tests/data/io, whatever the cwd is.
  const Problem p = readInstance(fixture("instance_roadmap.json"));
  EXPECT_EQ(p.g().numEdges(), 8);
}

TEST(IoInstance, Roadmap3dPositions) {
  copyFixtureToScratch("roadmap3d.graphml");
  const std::string path = writeScratch(
      "instance3d.json",
      "{\"roadmap\": \"roadmap3d.graphml\", \"agents\": [{\"start\": [1, 2, 5.5], \"goal\": 0, \"radius\": 0.5}]}");
  const Problem p = readInstance(path);
  EXPECT_EQ(p.g().dimension(), 3);
  EXPECT_EQ(p.agents[0].start, 2);
  EXPECT_EQ(p.agents[0].radius, 0.5);
  const std::string flat = writeScratch(
      "instance3d_flat.json", "{\"roadmap\": \"roadmap3d.graphml\",\n \"agents\": [{\"start\": [1, 2], \"goal\": 0}]}");
  expectInputError([&] { readInstance(flat); }, "instance3d_flat.json:2:", "[x, y, z]");
}

TEST(IoInstance, EdgeWeightsFromFileOrLengths) {
  copyFixtureToScratch("ompl_roadmap.graphml");
  const std::string agents = "\"agents\": [{\"start\": 1, \"goal\": 2}]}";
  const Problem file = readInstance(writeScratch("w_file.json", "{\"roadmap\": \"ompl_roadmap.graphml\", " + agents));
  EXPECT_EQ(file.g().edgeWeight(1, 2), 4.5);  // the file's weight
  const Problem length = readInstance(writeScratch(
      "w_length.json", "{\"roadmap\": \"ompl_roadmap.graphml\", \"edge_weights\": \"length\", " + agents));
  EXPECT_EQ(length.g().edgeWeight(1, 2), 4.0);  // the distance from (3, 0) to (3, 4)
}
