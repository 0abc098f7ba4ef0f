// Text plans under disappear-at-target: the padding a writer adds after an agent arrived is
// not presence, so a plan that solve writes as text validates like its JSON twin.
#include <gtest/gtest.h>

#include <string>

#include "scratch_path.hpp"
#include "tool_runner.hpp"

using mapf::testing::runTool;

TEST(PlanTextDisappear, TheTextPlanValidatesLikeTheJsonPlan) {
  const std::string problem = "--instance data/example.json --at-target disappear";
  for (const std::string ext : {".txt", ".json"}) {
    const std::string plan = mapf::testing::scratchPath("disappear_plan" + ext);
    const auto solved = runTool("solve " + problem + " -s cbs -o " + plan, "disappear_solve");
    ASSERT_EQ(solved.exitCode, 0) << solved.out << solved.err;
    const auto checked = runTool("validate " + problem + " --plan " + plan, "disappear_validate");
    EXPECT_EQ(checked.exitCode, 0) << ext << "\n" << checked.out << checked.err;
    EXPECT_NE(checked.out.find("valid: yes, soc 474"), std::string::npos) << checked.out;
  }
  // Under stay-at-target the same text plan has agents standing on others' paths.
  const auto stay = runTool("validate --instance data/example.json --plan " + mapf::testing::scratchPath("disappear_plan.txt"),
                            "disappear_stay");
  EXPECT_EQ(stay.exitCode, 1) << stay.out << stay.err;
  EXPECT_NE(stay.out.find("vertex conflict"), std::string::npos) << stay.out;
}
