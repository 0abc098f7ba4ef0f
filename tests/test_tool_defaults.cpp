// Defaults that follow from what the user gave: Continuous-CBS files are solved by ccbs.
#include <gtest/gtest.h>

#include <string>

#include "tool_runner.hpp"

using mapf::testing::runTool;

TEST(ToolDefaults, ContinuousCbsFilesAreSolvedByCcbs) {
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
