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

TEST(ToolSettings, AContinuousCbsFocalWeightIsCcbssW) {
  const std::string files =
      "solve --ccbs-map tests/data/ccbs/small_map.xml --ccbs-task tests/data/ccbs/task_small.xml "
      "--ccbs-config tests/data/ccbs/config_focal.xml --stats-json";
  const auto r = runTool(files, "ccbs_focal");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"validated\": true"), std::string::npos) << r.out;
  // the bounded-suboptimal search reports its bound; at w = 1 the bound is the cost itself
  const auto number = [](const std::string& out, const std::string& key) {
    const auto at = out.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + key.size() + 4));
  };
  const double soc = number(r.out, "soc"), bound = number(r.out, "lower_bound");
  ASSERT_GT(bound, 0) << r.out;
  EXPECT_LE(soc, 1.5 * bound + 1e-9) << r.out;
  const auto optimal = runTool(files + " --param w=1", "ccbs_focal_w1");
  ASSERT_EQ(optimal.exitCode, 0) << optimal.out << optimal.err;
  EXPECT_LE(soc, 1.5 * number(optimal.out, "soc") + 1e-9);
  EXPECT_DOUBLE_EQ(number(optimal.out, "lower_bound"), number(optimal.out, "soc"));
  // a suboptimal solver that bounds nothing refuses it; an optimal one's plan is within it
  const auto pp = runTool(files + " -s sipp-pp", "ccbs_focal_pp");
  EXPECT_EQ(pp.exitCode, 2) << pp.out << pp.err;
  EXPECT_EQ(pp.err.rfind("tests/data/ccbs/config_focal.xml: focal_weight 1.5", 0), 0u) << pp.err;
  EXPECT_EQ(pp.err.find('\n'), pp.err.size() - 1) << pp.err;
}
