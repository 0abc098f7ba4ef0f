// The public API of <mapf/mapf.hpp>: solve by name with parameters, validate, errors for
// unknown solvers and parameters, shaped agents once the geometry module is registered.
#include <gtest/gtest.h>

#include <stdexcept>

#include <mapf/geometry/register.hpp>
#include <mapf/mapf.hpp>

namespace {

std::string data(const std::string& rel) { return std::string(MAPF_SOURCE_DIR) + "/" + rel; }

mapf::Problem emptyEight(int agents) {
  return mapf::loadGridProblem(data("data/maps/empty-8-8.map"),
                               data("data/scen/empty-8-8-random-1.scen"), agents);
}

}  // namespace

TEST(Api, SolvesByNameAndTheValidatorAgrees) {
  const mapf::Problem p = emptyEight(6);
  const mapf::SolveResult cbs = mapf::solve(p, "cbs", 10);
  ASSERT_EQ(cbs.status, mapf::SolveStatus::Solved) << cbs.message;
  const mapf::ValidationReport report = mapf::validate(p, cbs.plan);
  EXPECT_TRUE(report.valid);
  EXPECT_DOUBLE_EQ(report.soc, cbs.costs.soc);
  // Another optimal solver with a parameter set by name gives the same sum of costs.
  const mapf::SolveResult cbsh = mapf::solve(p, "cbsh", 10, {{"rectangle", "off"}});
  ASSERT_EQ(cbsh.status, mapf::SolveStatus::Solved) << cbsh.message;
  EXPECT_DOUBLE_EQ(cbsh.costs.soc, cbs.costs.soc);
}

TEST(Api, ListsSolversWithTheirParameters) {
  bool sawCbsh = false;
  for (const mapf::SolverInfo& s : mapf::solvers()) {
    EXPECT_FALSE(s.description.empty()) << s.name;
    if (s.name == "cbsh") {
      sawCbsh = true;
      EXPECT_TRUE(s.optimal);
      EXPECT_FALSE(s.params.empty());
    }
  }
  EXPECT_TRUE(sawCbsh);
}

TEST(Api, RefusesUnknownSolversParametersAndLimits) {
  const mapf::Problem p = emptyEight(2);
  EXPECT_THROW(mapf::solve(p, "no-such-solver", 1), std::invalid_argument);
  EXPECT_THROW(mapf::solve(p, "cbs", 1, {{"no_such_param", "1"}}), std::invalid_argument);
  EXPECT_THROW(mapf::solve(p, "cbs", 0), std::invalid_argument);
}

TEST(Api, ValidateReportsASwapInACorridor) {
  // A 1x2 corridor: the two agents must swap, which the standard rules forbid.
  auto grid = std::make_shared<const mapf::Grid>(mapf::GridMap(2, 1), 4);
  const mapf::VertexId a = grid->vertexAt(0, 0), b = grid->vertexAt(1, 0);
  const mapf::Problem p = mapf::makeGridProblem(grid, {{a, b}, {b, a}});
  mapf::Plan swap;
  swap.paths = {{{0, a}, {1, b}}, {{0, b}, {1, a}}};
  const mapf::ValidationReport report = mapf::validate(p, swap);
  EXPECT_FALSE(report.valid);
  ASSERT_FALSE(report.conflicts.empty());
  EXPECT_EQ(report.conflicts[0].kind, mapf::ConflictKind::Swapping);
  // Allowed when only vertex conflicts are forbidden.
  mapf::Problem relaxed = p;
  relaxed.rules.forbidden = mapf::ConflictSet::parse("vertex");
  EXPECT_TRUE(mapf::validate(relaxed, swap).valid);
  EXPECT_EQ(mapf::solve(relaxed, "cbs", 5).status, mapf::SolveStatus::Solved);
}

TEST(Api, ShapedAgentsAreValidatedOnceTheGeometryModuleIsRegistered) {
  mapf::geometry::registerShapedAgents();
  mapf::Problem p = emptyEight(3);
  for (mapf::Agent& a : p.agents) {
    a.shape = "box:0.6x0.6";
    a.radius = 0.43;
  }
  const mapf::SolveResult r = mapf::solve(p, "ccbs", 10);
  ASSERT_EQ(r.status, mapf::SolveStatus::Solved) << r.message;
  EXPECT_TRUE(mapf::validate(p, r.plan).valid);
  // Every agent standing on the first agent's source for the whole plan collides.
  mapf::Plan stacked = r.plan;
  for (auto& path : stacked.paths) path = {{0, p.agents[0].start}};
  EXPECT_FALSE(mapf::validate(p, stacked).valid);
}
