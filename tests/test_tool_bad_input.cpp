// Bad input through the mapf tool: one line on stderr naming the file (and line) or the
// option, exit status 2, nothing written. Solver parameters with values they do not take,
// problems without agents, scenes with a key given twice, input holding newlines echoed into
// messages; and the scene of `validate --scene` read once (so a pipe works).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <sys/wait.h>

#include "scratch_path.hpp"
#include "tool_runner.hpp"

using mapf::testing::runTool;
using mapf::testing::ToolRun;

namespace {

const std::string kMap = "data/maps/empty-8-8.map";
const std::string kScen = "data/scen/empty-8-8-random-1.scen";

std::string scratch(const std::string& name) {
  return mapf::testing::scratchPath("bad_input_" + name);
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

// Exactly one line on stderr, nothing on stdout, exit status 2.
void expectOneLineRefusal(const ToolRun& r, const std::string& what) {
  EXPECT_EQ(r.exitCode, 2) << what << "\n" << r.out << r.err;
  EXPECT_EQ(r.out, "") << what;
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": " << r.err;
}

}  // namespace

TEST(ToolBadInput, SolverParametersWithBadValuesAreUsageErrors) {
  const std::string plan = scratch("param_plan.json");
  const std::pair<const char*, const char*> cases[] = {
      {"pp", "seed=abc"},         {"cbsh", "heuristic=xyz"},  {"joint-astar", "max_states=-5"},
      {"cbsh", "wdg_budget=-1"},  {"ccbs", "cardinal=maybe"}, {"ccbs", "precision=nan"},
      {"icbs", "rectangle=maybe"}, {"cbs", "large_target=2"}, {"icts", "pairwise=none"},
      {"ccbs", "w=0.5"},          {"ccbs", "w=nan"},          {"ccbs", "w=inf"},
      {"ccbs", "w=abc"},
  };
  for (const auto& [solver, kv] : cases) {
    std::filesystem::remove(plan);
    const auto r = runTool("solve -m " + kMap + " -a " + kScen + " -k 2 -s " + solver +
                               " --param " + kv + " -o " + plan,
                           "param");
    expectOneLineRefusal(r, kv);
    const std::string text = kv, key = text.substr(0, text.find('=')),
                      value = text.substr(text.find('=') + 1);
    EXPECT_NE(r.err.find("parameter " + key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'" + value + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" must be "), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(plan)) << kv;
  }
  // The same check in mapf bench, before any run.
  const auto bench = runTool("bench -m " + kMap + " --scen " + kScen + " -s pp --param seed=-1 -t 1"
                             " --out " + scratch("bench.csv"),
                             "param_bench");
  expectOneLineRefusal(bench, "bench");
  EXPECT_NE(bench.err.find("parameter seed"), std::string::npos) << bench.err;
}

TEST(ToolBadInput, ProblemsWithoutAgentsAreBadInput) {
  const std::string empty = write("empty.scen", "");
  const std::string header = write("header.scen", "version 1\n\n");
  for (const std::string& scen : {empty, header}) {
    const auto r = runTool("solve -m " + kMap + " -a " + scen, "no_agents");
    expectOneLineRefusal(r, scen);
    EXPECT_EQ(r.err.rfind(scen + ": ", 0), 0u) << r.err;
  }
  const auto dir = runTool("solve -m " + kMap + " -a data/scen", "no_agents_dir");
  expectOneLineRefusal(dir, "a directory");
  EXPECT_EQ(dir.err.rfind("data/scen: ", 0), 0u) << dir.err;
  const auto zero = runTool("solve -m " + kMap + " -a " + kScen + " -k 0", "no_agents_k0");
  expectOneLineRefusal(zero, "-k 0");

  const std::string tasks = write("tasks.xml", "<?xml version=\"1.0\"?>\n<root>\n</root>\n");
  for (const std::string& problem :
       {"--roadmap data/roadmaps/lattice.graphml --tasks " + tasks,
        "--ccbs-map tests/data/ccbs/small_map.xml --ccbs-task " + tasks}) {
    const auto r = runTool("solve " + problem, "no_agents_tasks");
    expectOneLineRefusal(r, problem);
    EXPECT_EQ(r.err.rfind(tasks + ":2: ", 0), 0u) << r.err;
  }
}

TEST(ToolBadInput, SceneKeysGivenTwiceAreRefused) {
  const std::string agents =
      "agents:\n"
      "  - {start: [1, 1], goal: [8, 8], radius: 0.3}\n";
  const std::string top = write("twice_top.yaml",
                                "bounds: [[0, 10], [0, 10]]\n" + agents + "bounds: [[0, 20], [0, 20]]\n");
  const std::string nested = write("twice_nested.yaml",
                                   "bounds: [[0, 10], [0, 10]]\n"
                                   "obstacles:\n"
                                   "  - type: box\n"
                                   "    center: [5, 5]\n"
                                   "    size: [1, 1]\n"
                                   "    center: [2, 2]\n" +
                                       agents);
  const std::string agent = write("twice_agent.yaml",
                                  "bounds: [[0, 10], [0, 10]]\n"
                                  "agents:\n"
                                  "  - {start: [1, 1], goal: [8, 8], start: [2, 2], radius: 0.3}\n");
  for (const auto& [file, line] : {std::pair<std::string, int>{top, 4}, {nested, 6}, {agent, 3}}) {
    const auto r = runTool("roadmap build " + file + " -o " + scratch("twice.graphml"), "twice");
    expectOneLineRefusal(r, file);
    EXPECT_EQ(r.err.rfind(file + ":" + std::to_string(line) + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("twice"), std::string::npos) << r.err;
  }
}

TEST(ToolBadInput, EchoedInputWithNewlinesStaysOnOneLine) {
  const std::string instance =
      write("newline.json", R"({"map": "no\nsuch.map", "agents": [{"start": [0, 0], "goal": [1, 1]}]})");
  const std::string cases[] = {
      "solve -m " + kMap + " -a " + kScen + " --at-target 'stay\nor go'",
      "solve -m " + kMap + " -a " + kScen + " --forbid 'vertex\nedge'",
      "solve -m " + kMap + " -a " + kScen + " --shape 'disc:1\nx'",
      "solve -m " + kMap + " -a " + kScen + " -s pp --param 'seed=1\n2'",
      "solve -m " + kMap + " -a " + kScen + " -s 'cb\ns'",
      "solve -m 'no such\nmap.map' -a " + kScen,
      "solve --instance " + instance,
      "solve -m " + kMap + " -a " + kScen + " --agents '2\n'",
      "validate -m " + kMap + " -a " + kScen + " --plan 'no\nplan.json'",
  };
  for (const std::string& args : cases) {
    const auto r = runTool(args, "newline");
    expectOneLineRefusal(r, args);
  }
  const auto r = runTool("solve -m 'no such\nmap.map' -a " + kScen, "newline_file");
  EXPECT_NE(r.err.find("no such\\nmap.map: "), std::string::npos) << r.err;
}

TEST(ToolBadInput, SolveAndValidateReadTheSceneOnce) {
  // A scene given through a pipe can be read only once: solve and validate used to read it a
  // second time for the obstacle check and then found it empty.
  const std::string scene = "data/scenes/warehouse.yaml";
  const std::string roadmap = scratch("once.graphml"), plan = scratch("once_plan.json");
  ASSERT_EQ(runTool("roadmap build " + scene + " --seed 1 -o " + roadmap, "once_rm").exitCode, 0);
  const std::string out = scratch("once.out"), err = scratch("once.err");
  const auto piped = [&](const std::string& args) {
    const std::string cmd = std::string("cd ") + MAPF_SOURCE_DIR + " && cat " + scene + " | " +
                            MAPF_BINARY + " " + args + " >" + out + " 2>" + err;
    const int status = std::system(cmd.c_str());
    return std::make_pair(WEXITSTATUS(status), mapf::testing::readWholeFile(out) +
                                                   mapf::testing::readWholeFile(err));
  };
  const auto solved =
      piped("solve --scene /dev/stdin --roadmap " + roadmap + " -s ccbs -o " + plan);
  EXPECT_EQ(solved.first, 0) << solved.second;
  const auto checked = piped("validate --scene /dev/stdin --roadmap " + roadmap + " --plan " + plan);
  EXPECT_EQ(checked.first, 0) << checked.second;
  EXPECT_NE(checked.second.find("valid: yes"), std::string::npos) << checked.second;
}

// A large agent whose footprint does not fit at its source or target on a grid is bad input
// (as a scene's start inside an obstacle is): the scenario's line, whatever the solver.
TEST(ToolBadInput, AgentsWhoseFootprintDoesNotFitTheGridAreRefused) {
  const std::string map = "data/maps/random-32-32-10.map",
                    scen = "data/scen/random-32-32-10-random-1.scen";
  const std::string plan = scratch("fit_plan.json");
  for (const char* solver : {"ccbs", "sipp-pp", "cbs"}) {
    for (const char* agent : {"--radius 3", "--shape box:5x1"}) {
      std::filesystem::remove(plan);
      const auto r = runTool("solve -m " + map + " -a " + scen + " -k 3 -s " + solver + " " +
                                 agent + " -o " + plan,
                             "fit");
      expectOneLineRefusal(r, std::string(solver) + " " + agent);
      // agent 0 is the scenario's first row, on line 2; its source (11, 6) is within 3 of
      // a blocked cell
      EXPECT_EQ(r.err.rfind(scen + ":2: agent 0", 0), 0u) << r.err;
      EXPECT_NE(r.err.find("is not free for its footprint"), std::string::npos) << r.err;
      EXPECT_FALSE(std::filesystem::exists(plan));
    }
  }
  // a disc that fits is planned
  const auto ok = runTool("solve -m " + map + " -a " + scen + " -k 3 -s ccbs --radius 0.3",
                          "fit_ok");
  EXPECT_EQ(ok.exitCode, 0) << ok.out << ok.err;
}
