#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <mapf/io/grid_problem.hpp>
#include <mapf/io/movingai.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::expectInputError;
using mapf::testing::benchmarkData;
using mapf::testing::sourceDir;
using mapf::testing::writeScratch;

namespace {

// The maps of the bundled benchmark sample (data/benchmarks/movingai/maps).
std::vector<std::string> benchmarkMapNames() {
  std::vector<std::string> names;
  const std::string dir = benchmarkData("movingai/maps");
  if (!std::filesystem::is_directory(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".map") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The lowest-numbered random scenario of `name` in the sample ("" when there is none).
std::string firstBundledScenario(const std::string& name) {
  for (int n = 1; n <= 25; ++n) {
    const std::string path = benchmarkData("movingai/scen-random/" + name + "-random-" +
                                           std::to_string(n) + ".scen");
    if (std::filesystem::exists(path)) return path;
  }
  return "";
}

// The paths of bench/data-manifest.sha256 (the full sets that bench/fetch-data.sh checks).
std::vector<std::string> manifestPaths() {
  std::ifstream in(sourceDir() + "/bench/data-manifest.sha256");
  std::vector<std::string> paths;
  for (std::string hash, path; in >> hash >> path;) paths.push_back(path);
  return paths;
}

}  // namespace

// The sample holds the maps the tests use; all are maps of the full benchmark, which has 33.
TEST(IoMovingAi, BundledMapsArePartOfThe33MapBenchmark) {
  const std::vector<std::string> expected = {
      "brc202d",        "den520d",         "empty-16-16", "ost003d", "random-32-32-10",
      "random-32-32-20", "room-64-64-8", "warehouse-10-20-10-2-2"};
  EXPECT_EQ(benchmarkMapNames(), expected);
  const std::vector<std::string> manifest = manifestPaths();
  const auto isMap = [](const std::string& p) {
    return p.rfind("movingai/maps/", 0) == 0 && p.size() > 4 && p.substr(p.size() - 4) == ".map";
  };
  EXPECT_EQ(std::count_if(manifest.begin(), manifest.end(), isMap), 33);
  for (const std::string& name : benchmarkMapNames())
    EXPECT_NE(std::find(manifest.begin(), manifest.end(), "movingai/maps/" + name + ".map"),
              manifest.end())
        << name;
}

class IoMovingAiMap : public ::testing::TestWithParam<std::string> {};

// Every bundled benchmark map loads, and its first bundled random scenario yields agents on
// passable cells for all of its rows.
TEST_P(IoMovingAiMap, LoadsMapAndScenario) {
  const std::string name = GetParam();
  const std::string mapPath = benchmarkData("movingai/maps/" + name + ".map");
  const GridMap map = readMovingAiMap(mapPath);
  EXPECT_GT(map.width(), 0);
  EXPECT_GT(map.height(), 0);
  EXPECT_GT(map.numPassable(), 0);
  EXPECT_EQ(map.name(), name + ".map");
  const auto grid = std::make_shared<const Grid>(map, 4);
  EXPECT_EQ(grid->graph().numVertices(), map.numPassable());

  const std::string scenPath = firstBundledScenario(name);
  ASSERT_FALSE(scenPath.empty()) << "no random scenario of " << name << " in the sample";
  const auto tasks = readMovingAiScenario(scenPath);
  ASSERT_FALSE(tasks.empty());
  EXPECT_EQ(tasks[0].mapName, name + ".map");
  EXPECT_EQ(tasks[0].width, map.width());
  EXPECT_EQ(tasks[0].height, map.height());
  EXPECT_EQ(tasks[0].line, 2);
  const auto agents = agentsFromScenario(*grid, tasks, scenPath, -1);
  ASSERT_EQ(agents.size(), tasks.size());
  const Cell s = grid->cellOf(agents.back().start);
  EXPECT_EQ(s.x, tasks.back().startX);  // x = column
  EXPECT_EQ(s.y, tasks.back().startY);  // y = row
}

INSTANTIATE_TEST_SUITE_P(IoBenchmark, IoMovingAiMap, ::testing::ValuesIn(benchmarkMapNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(IoMovingAi, CellCharacters) {
  const std::string path = writeScratch("chars.map", "type octile\r\nheight 1\r\nwidth 8\r\nmap\r\n.GS@OTWx\r\n");
  const GridMap m = readMovingAiMap(path);
  EXPECT_TRUE(m.passable(0, 0));
  EXPECT_TRUE(m.passable(1, 0));
  EXPECT_TRUE(m.passable(2, 0));
  for (int x = 3; x < 8; ++x) EXPECT_TRUE(m.blocked(x, 0)) << x;
  EXPECT_EQ(m.numPassable(), 3);
}

TEST(IoMovingAi, LoadGridProblemTakesTheFirstRows) {
  const Problem p = loadGridProblem(benchmarkData("movingai/maps/random-32-32-10.map"),
                                    benchmarkData("movingai/scen-random/random-32-32-10-random-1.scen"), 2);
  ASSERT_EQ(p.numAgents(), 2);
  // Row 1 of the scenario: start (11, 6), goal (7, 18).
  EXPECT_EQ(p.agents[0].start, p.grid->vertexAt(11, 6));
  EXPECT_EQ(p.agents[0].goal, p.grid->vertexAt(7, 18));
  EXPECT_EQ(p.mapName, "random-32-32-10.map");
  EXPECT_EQ(p.scenName, "random-32-32-10-random-1.scen");
}

TEST(IoMovingAi, MalformedMapsNameTheLine) {
  struct Case {
    std::string text;
    int line;
    std::string what;
  };
  const std::vector<Case> cases = {
      {"type octile\nheight 2\nwidth x\nmap\n..\n..\n", 3, "expected 'width N'"},
      {"type octile\nheight -2\nwidth 2\nmap\n", 2, "positive N"},
      {"type octile\nwidth 2\nmap\n..\n", 3, "no 'height'"},
      {"height 1\nwidth 2\nmap\n..\n", 3, "no 'type'"},
      {"type octile\nheight 1\nwidth 2\nlegend\nmap\n..\n", 4, "unexpected header line"},
      {"type octile\nheight 2\nwidth 3\nmap\n...\n....\n", 6, "row has 4 cells"},
      {"type octile\nheight 3\nwidth 2\nmap\n..\n..\n", 6, "map has 2 rows, header says 3"},
      {"type octile\nheight 1\nwidth 2\nmap\n..\n@@\n", 6, "extra text"},
      {"type octile\nheight 1\n", 2, "file ends before the 'map' line"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].text);
    const std::string name = "bad_map_" + std::to_string(i) + ".map";
    const std::string path = writeScratch(name, cases[i].text);
    expectInputError([&] { readMovingAiMap(path); }, name + ":" + std::to_string(cases[i].line) + ":",
                     cases[i].what);
  }
  expectInputError([] { readMovingAiMap("/nonexistent/m.map"); }, "/nonexistent/m.map:", "cannot open");
}

TEST(IoMovingAi, MalformedScenariosNameTheLine) {
  const std::string mapPath = writeScratch("scen_map.map", "type octile\nheight 2\nwidth 3\nmap\n..@\n...\n");
  const auto grid = loadGrid(mapPath, 4);
  const std::string header = "version 1\n";
  const std::string good = "0\tscen_map.map\t3\t2\t0\t0\t2\t1\t3\n";
  struct Case {
    std::string text;
    int line;
    std::string what;
  };
  const std::vector<Case> parseCases = {
      {header + good + "0\tscen_map.map\t3\t2\t0\t0\t2\n", 3, "expected 9 fields"},
      {header + good + good + "0\tscen_map.map\t3\t2\ta\t0\t2\t1\t3\n", 4, "should be a number"},
      {header + "0 scen_map.map 3 2 0 0 2 1 3.5x\n", 2, "should be a number"},
  };
  for (size_t i = 0; i < parseCases.size(); ++i) {
    const std::string name = "bad_scen_" + std::to_string(i) + ".scen";
    const std::string path = writeScratch(name, parseCases[i].text);
    expectInputError([&] { readMovingAiScenario(path); },
                     name + ":" + std::to_string(parseCases[i].line) + ":", parseCases[i].what);
  }
  // Positions that are blocked or outside the map are reported at their row.
  const std::string blocked = writeScratch("blocked.scen", header + good + "0\tscen_map.map\t3\t2\t2\t0\t0\t0\t3\n");
  expectInputError([&] { agentsFromScenario(*grid, readMovingAiScenario(blocked), blocked, -1); },
                   "blocked.scen:3:", "start (2, 0) is outside the map or blocked");
  const std::string outside = writeScratch("outside.scen", header + "0\tscen_map.map\t3\t2\t0\t0\t5\t1\t3\n");
  expectInputError([&] { agentsFromScenario(*grid, readMovingAiScenario(outside), outside, -1); },
                   "outside.scen:2:", "goal (5, 1)");
  const std::string shortScen = writeScratch("short.scen", header + good);
  expectInputError([&] { agentsFromScenario(*grid, readMovingAiScenario(shortScen), shortScen, 3); },
                   "short.scen:", "asked for 3 agents but the scenario has 1");
  const std::string otherMap = writeScratch("other_map.scen", header + good + "0\tbig.map\t30\t20\t0\t0\t1\t1\t3\n");
  expectInputError([&] { agentsFromScenario(*grid, readMovingAiScenario(otherMap), otherMap, -1); },
                   "other_map.scen:3:", "the scenario is for a 30 x 20 map (big.map), but the map is 3 x 2");
  // Space-separated files without the version line read too.
  const std::string spaces = writeScratch("spaces.scen", "0 scen_map.map 3 2 0 0 2 1 3\n");
  EXPECT_EQ(readMovingAiScenario(spaces).at(0).goalX, 2);
}
