// A plan through a blocked cell, outside the map, or through a vertex the roadmap does not
// have is an invalid plan (exit 1, the reasons with file:line in "errors"), not bad input;
// a malformed position (a cell with a fractional coordinate) stays bad input (exit 2).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tool_runner.hpp"
#include "scratch_path.hpp"

using mapf::testing::runTool;

namespace {

std::string writePlan(const std::string& name, const std::string& text) {
  const std::string path = mapf::testing::scratchPath(std::string("mapf_off_graph_") + name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(ValidateOffGraph, BlockedAndOutsideCellsMakeThePlanInvalid) {
  // Cell (7, 0) of random-32-32-10 is blocked; agent 0 starts at (11, 6).
  const std::string plan = writePlan("grid.json",
                                     "{\"agents\": [\n{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 11, \"y\": 6},\n"
                                     " {\"t\": 1, \"x\": 7, \"y\": 0}, {\"t\": 2, \"x\": 40, \"y\": 0}]}]}\n");
  const auto r = runTool("validate --instance data/example.json -k 1 --json --plan " + plan, "off_grid");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find(plan + ":3: agent 0, step 1: cell (7, 0) is blocked"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 2: cell (40, 0) is outside the map (32 x 32)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"valid\": false"), std::string::npos) << r.out;
}

TEST(ValidateOffGraph, TextPlansToo) {
  const std::string plan = writePlan("grid.txt", "agents=1\nsolution=\n0:(11,6),\n1:(7,0),\n");
  const auto r = runTool("validate --instance data/example.json -k 1 --plan " + plan, "off_text");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find(plan + ":4: agent 0, step 1: cell (7, 0) is blocked"), std::string::npos) << r.out;
}

TEST(ValidateOffGraph, UnknownRoadmapVerticesMakeThePlanInvalid) {
  const std::string plan = writePlan("roadmap.json",
                                     "{\"agents\": [{\"id\": 0, \"path\": [{\"t\": 0, \"v\": 0}, {\"t\": 1, \"v\": 99}]},\n"
                                     "{\"id\": 1, \"path\": [{\"t\": 0, \"x\": 3, \"y\": 0}, {\"t\": 1, \"x\": 9.5, \"y\": 9.5}]}]}\n");
  const auto r = runTool("validate --instance tests/data/io/instance_roadmap.json --plan " + plan, "off_roadmap");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find(":1: agent 0, step 1: vertex 99 is not in the graph"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(":2: agent 1, step 1: (9.5, 9.5) is not the position of any roadmap vertex"),
            std::string::npos)
      << r.out;
}

TEST(ValidateOffGraph, MalformedPositionsStayBadInput) {
  const std::string plan = writePlan("fraction.json", "{\"agents\": [{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 11.5, \"y\": 6}]}]}");
  const auto r = runTool("validate --instance data/example.json -k 1 --plan " + plan, "off_fraction");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("is not a cell"), std::string::npos) << r.err;
}
