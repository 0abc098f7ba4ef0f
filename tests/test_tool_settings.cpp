// Settings are honoured or refused with a message, never ignored; defaults follow from what
// the user gave (Continuous-CBS files are solved by ccbs).
#include <gtest/gtest.h>

#include <string>

#include "tool_runner.hpp"
#include "scratch_path.hpp"

using mapf::testing::runTool;

TEST(ToolSettings, ContinuousCbsFilesAreSolvedByCcbs) {
  const auto r = runTool(
      "solve --ccbs-map tests/data/ccbs/small_map.xml --ccbs-task tests/data/ccbs/task_small.xml "
      "--stats-json",
      "ccbs_default");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"solver\": \"ccbs\""), std::string::npos) << r.out;
  // A solver given explicitly still wins.
  const auto cbs = runTool(
      "solve --ccbs-map tests/data/ccbs/small_map.xml --ccbs-task tests/data/ccbs/task_small.xml "
      "--radius 0 -s cbs --stats-json",
      "ccbs_explicit");
  EXPECT_NE(cbs.out.find("\"solver\": \"cbs\""), std::string::npos) << cbs.out << cbs.err;
}

TEST(ToolSettings, DiscreteSolversRefuseSpeedsAndTheValidatorChecksThem) {
  for (const std::string solver : {"cbs", "icbs", "cbsh", "icts", "pp", "joint-astar"}) {
    const auto r = runTool("solve --instance data/example.json -k 2 --speed 2 -s " + solver, "speed_" + solver);
    EXPECT_EQ(r.exitCode, 1) << solver << r.out << r.err;
    EXPECT_NE(r.out.find("needs speed 1"), std::string::npos) << solver << r.out;
  }
  const std::string plan = mapf::testing::scratchPath("mapf_settings_plan.json");
  ASSERT_EQ(runTool("solve --instance data/example.json -k 2 -o " + plan, "speed_plan").exitCode, 0);
  EXPECT_EQ(runTool("validate --instance data/example.json -k 2 --plan " + plan, "speed_ok").exitCode, 0);
  // At speed 2 each move of one cell lasts 0.5: the unit-time plan is not what they would do.
  const auto fast = runTool("validate --instance data/example.json -k 2 --speed 2 --plan " + plan, "speed_bad");
  EXPECT_EQ(fast.exitCode, 1) << fast.out << fast.err;
  EXPECT_NE(fast.out.find("at speed 2"), std::string::npos) << fast.out;
}

TEST(ToolSettings, CcbsRefusesForbiddenConflictSetsItCannotHonour) {
  const auto r = runTool("solve --instance data/example.json -k 2 -s ccbs --forbid vertex", "ccbs_forbid");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("cannot plan with forbidden conflicts vertex,edge"), std::string::npos) << r.out;
  const auto standard =
      runTool("solve --instance data/example.json -k 2 -s ccbs --forbid vertex,edge,swapping", "ccbs_standard");
  EXPECT_EQ(standard.exitCode, 0) << standard.out << standard.err;
}

TEST(ToolSettings, AContinuousCbsFocalWeightIsRefused) {
  const auto r = runTool(
      "solve --ccbs-map tests/data/ccbs/small_map.xml --ccbs-task tests/data/ccbs/task_small.xml "
      "--ccbs-config tests/data/ccbs/config_focal.xml",
      "ccbs_focal");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(r.err.rfind("tests/data/ccbs/config_focal.xml: focal_weight 1.5", 0), 0u) << r.err;
}
