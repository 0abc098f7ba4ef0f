// Agents far larger than the map (a radius of 1e308, a box of 1e200): the cell arithmetic
// of the conflict table and the validators stays within int and within the map, so they
// answer at once, and correctly: such an agent overlaps the map's border everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <mapf/api/solve.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/geometry/register.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/search/footprint_table.hpp>
#include "scratch_path.hpp"
#include "tool_runner.hpp"

using namespace mapf;
using mapf::testing::runTool;

namespace {

// Two agents on an empty 8 x 8 grid, resting at opposite corners.
Problem corners(double radius) {
  auto grid = std::make_shared<const Grid>(GridMap(8, 8), 4);
  std::vector<Agent> agents(2);
  agents[0].start = agents[0].goal = grid->vertexAt(0, 0);
  agents[1].start = agents[1].goal = grid->vertexAt(7, 7);
  for (Agent& a : agents) a.radius = radius;
  return makeGridProblem(grid, agents, Rules{});
}

}  // namespace

TEST(HugeAgents, TheConflictTableBoundsItsReachByTheMap) {
  // Before, the reach (2e200 cells) was converted to int: undefined, and in practice a
  // negative table size.
  const Problem p = corners(1e200);
  const FootprintTable table(p, std::make_unique<DiscFootprints>(p));
  const VertexId a = p.agents[0].start, b = p.agents[1].start;
  EXPECT_TRUE(table.restingOverlap(table.footprintOf(0), a, table.footprintOf(1), b));
  EXPECT_TRUE(table.collide(table.footprintOf(0), {a, a}, table.footprintOf(1), {b, b}));
}

TEST(HugeAgents, TheContinuousValidatorScansOnlyTheMapAndItsBorder) {
  for (const double radius : {1e9, 1e308}) {
    const Problem p = corners(radius);
    Plan plan;
    plan.paths = {{{0, p.agents[0].start}}, {{0, p.agents[1].start}}};
    const ValidationReport r = validate(p, plan);
    EXPECT_FALSE(r.valid) << radius;
    bool border = false;
    for (const std::string& e : r.errors) {
      EXPECT_EQ(e.find("-2147483648"), std::string::npos) << e;
      border = border || e.find("overlaps blocked cell (-1, ") != std::string::npos;
    }
    EXPECT_TRUE(border) << radius << ": " << (r.errors.empty() ? "" : r.errors[0]);
  }
}

TEST(HugeAgents, ValidateRefusesShapesLargerThanTheMapAtOnce) {
  // A plan found for points, checked for agents that cover the whole map: box:1e155x1e155
  // used to be "valid: yes" (its cells were never scanned), box:1e9x1e9 and a radius of 1e9
  // scanned (2e9)^2 cells. Each overlaps the map's border: exit 1, with the reason.
  const std::string map = "data/maps/empty-8-8.map", scen = "data/scen/empty-8-8-random-1.scen";
  const std::string plan = mapf::testing::scratchPath("huge_plan.json");
  ASSERT_EQ(runTool("solve -m " + map + " -a " + scen + " -k 2 -o " + plan, "huge_solve").exitCode, 0);
  for (const std::string agents :
       {"--shape box:1e9x1e9", "--shape box:1e50x1e50", "--shape disc:1e50",
        "--shape 'polygon:0,0;1e9,0;0,1e9'", "--radius 1e9", "--radius 1e308"}) {
    const auto r = runTool("validate -m " + map + " -a " + scen + " -k 2 --plan " + plan + " " +
                               agents,
                           "huge_validate");
    EXPECT_EQ(r.exitCode, 1) << agents << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("valid: no"), std::string::npos) << agents << "\n" << r.out;
    EXPECT_EQ(r.out.find("-2147483648"), std::string::npos) << agents << "\n" << r.out;
  }
  // Sizes that are no number a disc can have are bad input, as for --shape disc:inf, and so
  // are shapes beyond 1e50, where the geometry's products of four lengths overflow (boxes of
  // 1e155 on a roadmap were "solved" and "valid" while covering each other).
  for (const std::string agents : {"--radius inf", "--shape disc:inf", "--shape box:1e155x1e155",
                                   "--shape box:1e200x1e200", "--shape disc:1e300",
                                   "--shape 'polygon:0,0;1e51,0;0,1'"}) {
    const auto r = runTool("validate -m " + map + " -a " + scen + " -k 2 --plan " + plan + " " +
                               agents,
                           "huge_inf");
    EXPECT_EQ(r.exitCode, 2) << agents << "\n" << r.out << r.err;
  }
}

TEST(HugeAgents, SolversProveHugeAgentsInfeasible) {
  // A box of 1e50 fits nowhere; ccbs used to refuse such boxes (their bounding radius
  // overflowed to inf) while cbs and pp proved them infeasible. (The sanitizer build of the
  // tests also checks that no cell arithmetic overflows on the way.) The tool refuses such
  // agents as bad input before any solver runs; through the library the solvers prove it.
  geometry::registerShapedAgents();
  const Problem grid = loadGridProblem("data/maps/empty-8-8.map",
                                       "data/scen/empty-8-8-random-1.scen", 2);
  for (const std::string solver : {"cbs", "pp", "ccbs", "sipp-pp"})
    for (const bool box : {true, false}) {
      Problem p = grid;
      for (Agent& a : p.agents) {
        a.shape = box ? "box:1e50x1e50" : "";
        a.radius = box ? 1e50 * std::sqrt(0.5) : 1e308;
      }
      const SolveResult r = solve(p, solver, 5);
      EXPECT_EQ(r.status, SolveStatus::Infeasible) << solver << " " << box << ": " << r.message;
      const auto tool = runTool("solve -m data/maps/empty-8-8.map -a data/scen/empty-8-8-random-1.scen"
                                " -k 2 -t 5 --stats-json -s " + solver +
                                    (box ? " --shape box:1e50x1e50" : " --radius 1e308"),
                                "huge_solve_box");
      EXPECT_EQ(tool.exitCode, 2) << solver << " " << box << tool.err;
      EXPECT_NE(tool.err.find("is not free for its footprint"), std::string::npos) << tool.err;
    }
  // On roadmaps the largest shapes cover each other at their sources (3D boxes of 1e80 were
  // "solved" before shapes were bounded).
  const std::string lattice = "--roadmap data/roadmaps/lattice.graphml --tasks data/roadmaps/lattice_tasks.xml";
  const std::string cross3d = "--instance tests/data/shapes/sphere3d.json";
  for (const std::string& problem :
       {lattice + " --shape box:1e50x1e50", lattice + " --shape 'polygon:0,0;1e50,0;0,1e50'",
        cross3d + " --shape box:1e50x1e50x1e50@0.3", cross3d + " --shape capsule:1e50x1e50",
        cross3d + " --shape 'mesh:0,0,0;1e50,0,0;0,1e50,0;0,0,1e50'"}) {
    const auto r = runTool("solve " + problem + " -s ccbs -t 5 --stats-json", "huge_roadmap");
    EXPECT_EQ(r.exitCode, 1) << problem << r.out << r.err;
    EXPECT_NE(r.out.find("\"status\": \"infeasible\""), std::string::npos) << problem << r.out;
  }
}
