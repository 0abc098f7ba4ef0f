// The scene commands of the tool: solve/validate with --scene, the obstacle check in
// validate, render (static and animated SVG), demo.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdio>
#include <fstream>

#include "commands.hpp"
#include <mapf/io/graphml.hpp>
#include <mapf/io/plan_io.hpp>
#include <mapf/model/problem.hpp>
#include "tool_runner.hpp"
#include "scratch_path.hpp"

namespace mapf {
namespace {

using mapf::testing::readWholeFile;
using mapf::testing::runTool;

std::string tmp(const std::string& name) { return mapf::testing::scratchPath(name); }

bool wellFormedXml(const std::string& path) {
  tinyxml2::XMLDocument doc;
  return doc.LoadFile(path.c_str()) == tinyxml2::XML_SUCCESS;
}

TEST(RoadmapsTools, SolveValidateAndRenderAScene) {
  const std::string scene = "data/scenes/narrow_passage.yaml", roadmap = tmp("np.graphml"),
                    plan = tmp("np.json"), svg = tmp("np.svg"), anim = tmp("np_anim.svg");
  ASSERT_EQ(runTool("roadmap build " + scene + " --vertices 120 --seed 1 -o " + roadmap, "np1").exitCode, 0);
  const auto solve = runTool("solve --scene " + scene + " --roadmap " + roadmap +
                                 " --solver ccbs --plan " + plan, "np2");
  ASSERT_EQ(solve.exitCode, 0) << solve.out << solve.err;
  const auto val = runTool("validate --scene " + scene + " --roadmap " + roadmap + " --plan " + plan, "np3");
  EXPECT_EQ(val.exitCode, 0) << val.out;
  EXPECT_NE(val.out.find("valid: yes"), std::string::npos) << val.out;

  ASSERT_EQ(runTool("render --scene " + scene + " --roadmap " + roadmap + " --plan " + plan + " -o " + svg, "np4").exitCode, 0);
  ASSERT_TRUE(wellFormedXml(svg));
  const std::string still = readWholeFile(svg);
  EXPECT_EQ(still.find("animateMotion"), std::string::npos);
  EXPECT_NE(still.find("<polyline"), std::string::npos);
  ASSERT_EQ(runTool("render --scene " + scene + " --roadmap " + roadmap + " --plan " + plan +
                        " --animate -o " + anim, "np5").exitCode, 0);
  ASSERT_TRUE(wellFormedXml(anim));
  const std::string moving = readWholeFile(anim);
  std::size_t n = 0;
  for (std::size_t at = moving.find("<animateMotion"); at != std::string::npos; at = moving.find("<animateMotion", at + 1)) ++n;
  EXPECT_EQ(n, 2u);
  EXPECT_NE(moving.find("keyTimes=\"0;"), std::string::npos);
  EXPECT_NE(moving.find(">t = 0<animate"), std::string::npos);
}

TEST(RoadmapsTools, TwoRunsWriteTheSameGraphMl) {
  const std::string a = tmp("run_a.graphml"), b = tmp("run_b.graphml");
  for (const std::string& out : {a, b})
    ASSERT_EQ(runTool("roadmap build data/scenes/shelves_3d.yaml --planner prmstar --vertices 80 --seed 9 -o " + out,
                      "twice").exitCode, 0);
  EXPECT_EQ(readWholeFile(a), readWholeFile(b));
  EXPECT_FALSE(readWholeFile(a).empty());
}

// Without --roadmap, solve and validate build the same default roadmap.
TEST(RoadmapsTools, DefaultRoadmapWhenNoneIsGiven) {
  const std::string plan = tmp("default.json");
  const auto solve = runTool("solve --scene data/scenes/crossing_corridors.yaml --solver ccbs --plan " + plan, "dflt1");
  ASSERT_EQ(solve.exitCode, 0) << solve.out << solve.err;
  EXPECT_NE(solve.err.find("built one (prm, 200 vertices, seed 1)"), std::string::npos) << solve.err;
  const auto val = runTool("validate --scene data/scenes/crossing_corridors.yaml --plan " + plan, "dflt2");
  EXPECT_EQ(val.exitCode, 0) << val.out << val.err;
}

TEST(RoadmapsTools, RenderAGridMap) {
  const std::string svg = tmp("grid.svg");
  ASSERT_EQ(runTool("render --map data/maps/empty-8-8.map -o " + svg, "grid").exitCode, 0);
  EXPECT_TRUE(wellFormedXml(svg));
  EXPECT_EQ(runTool("render -o " + svg, "grid2").exitCode, 2);
}

// A roadmap made elsewhere whose only edge crosses a box: validate --scene reports it.
TEST(RoadmapsTools, ValidateReportsObstacleContact) {
  const std::string scene = tmp("box.yaml"), roadmap = tmp("box.graphml"), plan = tmp("box.json");
  {
    std::ofstream(scene) << "bounds: [[0, 10], [0, 4]]\nobstacles:\n"
                            "  - {type: box, center: [5, 2], size: [1, 1]}\n"
                            "agents:\n  - {start: [1, 2], goal: [9, 2], radius: 0.25}\n";
  }
  auto g = std::make_shared<Graph>(2);
  g->addVertex({1, 2, 0});
  g->addVertex({9, 2, 0});
  g->addEdge(0, 1);
  g->addEdge(1, 0);
  writeGraphMl(roadmap, *g);
  Agent a;
  a.start = 0, a.goal = 1, a.radius = 0.25;
  const Problem p = makeGraphProblem(g, {a});
  Plan pl;
  pl.paths = {{{0, 0}, {8, 1}}};
  writeJsonPlan(plan, p, pl);
  const auto r = runTool("validate --scene " + scene + " --roadmap " + roadmap + " --plan " + plan, "box");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("agent 0: touches obstacle 0 (box) at t in [3.25, 4.75]"), std::string::npos) << r.out;
}

TEST(RoadmapsTools, DemoRunsEndToEndAndRefusesToOverwrite) {
  const std::string dir = tmp("demo_dir");
  for (const char* f : {"scene.yaml", "roadmap.graphml", "plan.json", "picture.svg", "animation.svg"})
    std::remove((dir + "/" + f).c_str());
  const auto r = runTool("demo --out " + dir, "demo1");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("valid: yes"), std::string::npos) << r.out;
  EXPECT_TRUE(wellFormedXml(dir + "/animation.svg"));
  EXPECT_EQ(runTool("demo --out " + dir, "demo2").exitCode, 2);
  EXPECT_EQ(runTool("demo --out " + dir + " --force", "demo3").exitCode, 0);
}

TEST(RoadmapsTools, DemoSceneIsTheBundledWarehouse) {
  EXPECT_EQ(std::string(cli::demoSceneYaml()),
            readWholeFile(std::string(MAPF_SOURCE_DIR) + "/data/scenes/warehouse.yaml"));
}

}  // namespace
}  // namespace mapf
