// End-to-end tests of the `mapf` command: exit codes, one-line errors, solve -> validate.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "tool_runner.hpp"
#include "scratch_path.hpp"

using mapf::testing::readWholeFile;
using mapf::testing::runTool;

namespace {

// Relative to the repository root, where runTool runs the command.
const std::string kMap = "data/benchmarks/movingai/maps/random-32-32-10.map";
const std::string kScen = "data/benchmarks/movingai/scen-random/random-32-32-10-random-1.scen";

std::string tempPath(const std::string& name) { return mapf::testing::scratchPath(name); }

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(ToolCli, HelpListsCommandsAndExitsZero) {
  auto r = runTool("help", "help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("solve"), std::string::npos);
  EXPECT_NE(r.out.find("validate"), std::string::npos);
  EXPECT_NE(r.out.find("bench"), std::string::npos);
  auto s = runTool("solve --help", "solvehelp");
  EXPECT_EQ(s.exitCode, 0);
  EXPECT_NE(s.out.find("cbs"), std::string::npos);
  EXPECT_NE(s.out.find("--stats-json"), std::string::npos);
}

TEST(ToolCli, UnknownOptionIsOneLineAndExitTwo) {
  auto r = runTool("solve --mapp x.map", "unknown");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--mapp"), std::string::npos);
}

TEST(ToolCli, MalformedMapNamesFileAndLine) {
  const std::string bad = tempPath("bad.map");
  std::ofstream(bad) << "type octile\nheight 2\nwidth 3\nmap\n...\n..\n";
  auto r = runTool("solve -m " + bad + " -a " + kScen + " -k 2", "badmap");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad + ":6:"), std::string::npos) << r.err;
}

TEST(ToolCli, BadInputDoesNotOverwriteAnExistingPlan) {
  const std::string plan = tempPath("keep_plan.json");
  std::ofstream(plan) << "precious";
  auto r = runTool("solve -m " + kMap + " -a missing.scen -k 2 -o " + plan, "keep");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(readWholeFile(plan), "precious");
}

TEST(ToolCli, SolveWritesAPlanThatValidates) {
  const std::string plan = tempPath("cbs20.json");
  std::remove(plan.c_str());
  auto r = runTool("solve -m " + kMap + " -a " + kScen + " -k 20 -t 60 -o " + plan +
                       " --stats-json", "solve20");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"solved\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"solved\""), std::string::npos);
  for (const char* key : {"\"soc\":", "\"makespan\":", "\"runtime_s\":", "\"expanded\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_EQ(countLines(r.out), 1);
  auto v = runTool("validate -m " + kMap + " -a " + kScen + " -k 20 --plan " + plan + " --json",
                   "validate20");
  EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("\"valid\": true"), std::string::npos) << v.out;
}

TEST(ToolCli, ValidateFindsAVertexConflictInAHandWrittenPlan) {
  // Agents 0 and 1 of empty-8-8 scenario 1 (sources (1,4) and (1,0)) meet in (1,2) at t = 2.
  const std::string plan = tempPath("conflict.txt");
  std::ofstream(plan) << "agents=2\nsolution=\n0:(1,4),(1,0),\n1:(1,3),(1,1),\n2:(1,2),(1,2),\n";
  auto v = runTool("validate -m data/maps/empty-8-8.map -a data/scen/empty-8-8-random-1.scen -k 2 "
                   "--plan " + plan + " --json",
                   "vconf");
  EXPECT_EQ(v.exitCode, 1) << v.out << v.err;
  EXPECT_NE(v.out.find("\"valid\": false"), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("{\"kind\": \"vertex\", \"agents\": [0, 1], \"t\": 2}"), std::string::npos)
      << v.out;
}

TEST(ToolCli, UnreachableTargetIsInfeasibleAtOnce) {
  const std::string map = tempPath("walled.map");
  std::ofstream(map) << "type octile\nheight 1\nwidth 5\nmap\n..@..\n";
  const std::string inst = tempPath("walled.json");
  std::ofstream(inst) << "{\"map\": \"" << map
                      << "\", \"agents\": [{\"start\": [0, 0], \"goal\": [4, 0]}]}\n";
  auto r = runTool("solve --instance " + inst + " -t 30 --stats-json", "infeasible");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.out.find("\"status\": \"infeasible\""), std::string::npos) << r.out << r.err;
}

TEST(ToolCli, UsageErrorsAreOneLineWithExitTwo) {
  const std::string problem = "-m data/maps/empty-8-8.map -a data/scen/empty-8-8-random-1.scen";
  const struct {
    std::string args, err;
  } cases[] = {
      {"validate " + problem + " -k 2 -p", "mapf validate: option --plan needs a value\n"},
      {"solve " + problem + " -k 2 --stats-json=yes",
       "mapf solve: option --stats-json takes no value\n"},
      {"solve " + problem + " --mapp x", "mapf solve: unknown option '--mapp' (see --help)\n"},
      // A negative value reaches the command, which rejects it.
      {"solve " + problem + " -k -3", "mapf solve: --agents must be at least 1\n"},
      {"solve " + problem + " -k two", "mapf solve: option --agents needs an integer, not 'two'\n"},
      {"solve " + problem + " -k 2 -5", "mapf solve: unexpected argument '-5'\n"},
  };
  for (const auto& c : cases) {
    auto r = runTool(c.args, "usage");
    EXPECT_EQ(r.exitCode, 2) << c.args;
    EXPECT_EQ(r.err, c.err) << c.args;
  }
  // Repeated options: the last value counts (here 2 agents, not 9).
  auto r = runTool("solve " + problem + " -k 9 --agents 2 --stats-json", "repeat");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"agents\": 2,"), std::string::npos) << r.out;
}
