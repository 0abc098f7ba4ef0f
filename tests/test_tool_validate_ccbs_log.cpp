// `mapf validate --plan log.xml`: a Continuous-CBS log (the one `mapf solve --ccbs-log`
// writes, or Continuous-CBS's own) is a plan like the others, recognised by content, for the
// problem of --ccbs-map/--ccbs-task or any other whose graph it fits.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "scratch_path.hpp"
#include "tool_runner.hpp"

using mapf::testing::readWholeFile;
using mapf::testing::runTool;

namespace {

const std::string kSmall =
    "--ccbs-map tests/data/ccbs/small_map.xml --ccbs-task tests/data/ccbs/task_small.xml";
const std::string kExamples = "data/benchmarks/ccbs/Examples/";

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string scratch(const std::string& name) { return mapf::testing::scratchPath("ccbs_log_" + name); }

// Solves the small grid, writing the plan as JSON and as a Continuous-CBS log.
std::string solvedLog() {
  const std::string log = scratch("solved.xml");
  const auto solved =
      runTool("solve -s ccbs " + kSmall + " --plan " + scratch("solved.json") + " --ccbs-log " + log, "log_solve");
  EXPECT_EQ(solved.exitCode, 0) << solved.out << solved.err;
  return log;
}

}  // namespace

TEST(ToolValidateCcbsLog, ALogWrittenBySolveIsValid) {
  const auto r = runTool("validate " + kSmall + " --plan " + solvedLog(), "log_valid");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "valid: yes")) << r.out;
  // The same verdict and costs as the same plan in JSON.
  const auto json = runTool("validate " + kSmall + " --plan " + scratch("solved.json"), "log_json");
  EXPECT_EQ(r.out, json.out);
}

TEST(ToolValidateCcbsLog, ALogWithAnAgentMovedIntoACollisionIsInvalid) {
  // In the solved plan agent 1 waits at (i, j) = (1, 2) for 2 while agents 0 and 2 pass
  // below it along row 2; without the wait it meets them there.
  std::string text = readWholeFile(solvedLog());
  const std::string wait = "start_i=\"1\" start_j=\"2\" goal_i=\"1\" goal_j=\"2\" duration=\"";
  const size_t at = text.find(wait);
  ASSERT_NE(at, std::string::npos) << text;
  const size_t value = at + wait.size();
  text.replace(value, text.find('"', value) - value, "0");
  const std::string corrupted = scratch("corrupted.xml");
  std::ofstream(corrupted) << text;
  const auto r = runTool("validate " + kSmall + " --plan " + corrupted + " --json", "log_corrupted");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "\"agents\": [0, 1]")) << r.out;
  EXPECT_TRUE(has(r.out, "\"errors\": []")) << r.out;  // only the collisions
}

TEST(ToolValidateCcbsLog, ALogThroughABlockedCellIsInvalidWithItsLine) {
  const std::string log = scratch("blocked.xml");
  std::ofstream(log) << "<?xml version=\"1.0\" ?>\n<root>\n<log>\n<summary time=\"0\" flowtime=\"3\" makespan=\"3\"/>\n"
                        "<agent number=\"0\"><path duration=\"5\">\n"
                        "<section number=\"0\" start_i=\"0\" start_j=\"0\" goal_i=\"1\" goal_j=\"0\" duration=\"1\"/>\n"
                        "<section number=\"1\" start_i=\"1\" start_j=\"0\" goal_i=\"1\" goal_j=\"1\" duration=\"1\"/>\n"
                        "</path></agent>\n</log>\n</root>\n";
  const auto r = runTool("validate " + kSmall + " --plan " + log, "log_blocked");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "error: " + log + ":7: agent 0, section 1: (i, j) = (1, 1) is not a free cell")) << r.out;
}

TEST(ToolValidateCcbsLog, ALogThatStartsElsewhereIsInvalid) {
  const std::string log = scratch("elsewhere.xml");
  std::ofstream(log) << "<root><log><summary time=\"0\" flowtime=\"1\" makespan=\"1\"/>"
                        "<agent number=\"0\"><path duration=\"1\">"
                        "<section number=\"0\" start_i=\"1\" start_j=\"0\" goal_i=\"2\" goal_j=\"0\" duration=\"1\"/>"
                        "</path></agent></log></root>\n";
  const auto r = runTool("validate " + kSmall + " -k 1 --plan " + log, "log_elsewhere");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "agent 0: path does not start at its source (0, 0)")) << r.out;
}

TEST(ToolValidateCcbsLog, AMalformedLogIsBadInputInOneLine) {
  const std::string log = scratch("broken.xml");
  std::ofstream(log) << "<root><log><summary time=\"0\" flowtime=\"1\" makespan=\"1\"/>\n"
                        "<agent number=\"0\"><path duration=\"1\">\n"
                        "<section number=\"0\" start_i=\"0\" start_j=\"0\" goal_i=\"1\" goal_j=\"0\" duration=\"1\"/>\n"
                        "<section number=\"1\" start_i=\"2\" start_j=\"0\" goal_i=\"2\" goal_j=\"1\" duration=\"1\"/>\n"
                        "</path></agent></log></root>\n";
  const auto r = runTool("validate " + kSmall + " -k 1 --plan " + log, "log_broken");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(r.err, log + ":4: section does not start where the previous one ends\n");
  EXPECT_EQ(r.out, "");
}

TEST(ToolValidateCcbsLog, ContinuousCbsOwnLogsAreRead) {
  // Its grid example is valid with its config (8 neighbours, agent_size 0.353553).
  const auto grid = runTool("validate --ccbs-map " + kExamples + "grid_map.xml --ccbs-task " + kExamples +
                                "grid_task.xml --ccbs-config " + kExamples + "config.xml --plan " + kExamples +
                                "grid_task_log.xml",
                            "log_grid");
  EXPECT_EQ(grid.exitCode, 0) << grid.out << grid.err;
  // Its roadmap example has a collision of agents 0 and 3, with the config's radius and with
  // the default sqrt(2)/4 (docs/continuous.md); the roadmap and task also given as
  // --roadmap/--tasks, a problem whose graph the log fits.
  for (const std::string& problem :
       {"--ccbs-map " + kExamples + "roadmap.xml --ccbs-task " + kExamples + "roadmap_task.xml --ccbs-config " +
            kExamples + "config.xml",
        "--roadmap " + kExamples + "roadmap.xml --tasks " + kExamples + "roadmap_task.xml --radius 0.3535533905932738"}) {
    const auto r = runTool("validate " + problem + " --plan " + kExamples + "roadmap_task_log.xml", "log_roadmap");
    EXPECT_EQ(r.exitCode, 1) << problem << r.out << r.err;
    EXPECT_TRUE(has(r.out, "edge-edge collision during [76.674")) << problem << r.out;
    EXPECT_TRUE(has(r.out, "agents 0, 3\nvalid: no")) << problem << r.out;
  }
}
