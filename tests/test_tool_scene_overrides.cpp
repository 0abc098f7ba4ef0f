// A --shape or --radius given with --scene: validate checks the obstacles with those shapes
// (not the scene's), and solve refuses them (the scene's roadmap was built for its shapes).
#include <gtest/gtest.h>

#include <string>

#include "tool_runner.hpp"
#include "scratch_path.hpp"

using mapf::testing::runTool;

namespace {

const std::string kScene = "data/scenes/warehouse.yaml";

std::string scratch(const std::string& name) { return mapf::testing::scratchPath(std::string("mapf_overrides_") + name); }

}  // namespace

TEST(ToolSceneOverrides, ValidateChecksObstaclesWithTheOverridingShape) {
  const std::string roadmap = scratch("roadmap.graphml"), plan = scratch("plan.json");
  ASSERT_EQ(runTool("roadmap build " + kScene + " --seed 1 -o " + roadmap, "ov_roadmap").exitCode, 0);
  const auto solved = runTool("solve --scene " + kScene + " --roadmap " + roadmap + " -s ccbs -o " + plan, "ov_solve");
  ASSERT_EQ(solved.exitCode, 0) << solved.out << solved.err;
  const auto own = runTool("validate --scene " + kScene + " --roadmap " + roadmap + " --plan " + plan, "ov_own");
  EXPECT_EQ(own.exitCode, 0) << own.out << own.err;
  // Discs of radius 0.6 do not fit where the scene's 0.25 discs pass.
  const auto big = runTool("validate --scene " + kScene + " --roadmap " + roadmap + " --plan " + plan +
                               " --shape disc:0.6",
                           "ov_big");
  EXPECT_EQ(big.exitCode, 1) << big.out << big.err;
  EXPECT_NE(big.out.find("touches obstacle"), std::string::npos) << big.out;
  const auto radius = runTool("validate --scene " + kScene + " --roadmap " + roadmap + " --plan " + plan +
                                  " --radius 0.6",
                              "ov_radius");
  EXPECT_EQ(radius.exitCode, 1) << radius.out << radius.err;
}

TEST(ToolSceneOverrides, SolveRefusesShapesTheSceneRoadmapWasNotBuiltFor) {
  for (const char* o : {"--shape disc:0.6", "--radius 0.6"}) {
    const auto r = runTool("solve --scene " + kScene + " -s ccbs " + std::string(o), "ov_refuse");
    EXPECT_EQ(r.exitCode, 2) << o << r.out << r.err;
    EXPECT_NE(r.err.find("do not apply to --scene"), std::string::npos) << r.err;
  }
}
