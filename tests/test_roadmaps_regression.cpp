// The bundled regression scenes end to end: the roadmap builds (fixed seed, small vertex
// count), CCBS solves with each agent's exact shape, and the plan validates against the other
// agents (the shaped-plan validator) and the obstacles (the obstacle check, with each agent's
// own shape); the sum of costs is the recorded one.
#include <gtest/gtest.h>

#include <limits>
#include <queue>

#include <mapf/geometry/ccbs_shapes.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_problem.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/solver.hpp>
#include <mapf/geometry/shaped_validation.hpp>

namespace mapf::roadmaps {
namespace {

struct Regression {
  const char* scene;
  int vertices;
  double soc;  // recorded with OMPL 1.5.2, seed 1, PRM
};

// Shortest travel time of one agent on the roadmap, ignoring the others (Dijkstra).
double shortestTime(const Graph& g, VertexId s, VertexId t, double speed) {
  std::vector<double> d(g.numVertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[s] = 0;
  open.push({0, s});
  while (!open.empty()) {
    auto [du, u] = open.top();
    open.pop();
    if (du > d[u]) continue;
    for (const Edge& e : g.neighbors(u))
      if (du + e.weight < d[e.to]) open.push({d[e.to] = du + e.weight, e.to});
  }
  return d[t] / speed;
}

void PrintTo(const Regression& r, std::ostream* os) { *os << r.scene; }

class RoadmapsRegression : public ::testing::TestWithParam<Regression> {};

TEST_P(RoadmapsRegression, BuildsSolvesAndValidates) {
  const Regression& r = GetParam();
  const Scene scene = readScene(std::string(MAPF_SOURCE_DIR) + "/data/scenes/" + r.scene);
  RoadmapOptions o = defaultRoadmapOptions();
  o.vertices = r.vertices;
  o.seed = 1;
  RoadmapBuild b = buildRoadmap(scene, o);
  ASSERT_TRUE(b.unreachable.empty());
  const auto graph = std::make_shared<const Graph>(std::move(b.graph));
  const Problem problem = makeSceneProblem(scene, graph);

  registerBuiltinSolvers();
  geometry::registerCcbsShapes();
  auto ccbs = makeSolver("ccbs");
  ASSERT_NE(ccbs, nullptr);
  const SolveResult result = ccbs->solve(problem, Deadline::in(20));
  ASSERT_EQ(result.status, SolveStatus::Solved) << result.message;

  const ValidationReport report = geometry::validateShapedPlan(problem, result.plan);
  EXPECT_TRUE(report.valid) << (report.errors.empty() ? "collisions" : report.errors[0]);
  const std::vector<std::string> touches = checkObstacles(scene, *graph, result.plan);
  EXPECT_TRUE(touches.empty()) << touches[0];
  EXPECT_NEAR(report.soc, r.soc, 1e-3);
  EXPECT_NEAR(result.costs.soc, report.soc, 1e-6);

  double alone = 0;
  for (const Agent& a : problem.agents) alone += shortestTime(*graph, a.start, a.goal, a.speed);
  EXPECT_GE(report.soc, alone - 1e-6);
  // In the narrow passage the two agents cannot both take their shortest paths: one waits.
  if (std::string(r.scene) == "narrow_passage.yaml") {
    EXPECT_GT(report.soc, alone + 0.5);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, RoadmapsRegression,
                         ::testing::Values(Regression{"narrow_passage.yaml", 120, 22.837964},
                                           Regression{"crossing_corridors.yaml", 100, 36.673964},
                                           Regression{"warehouse.yaml", 150, 30.640157},
                                           Regression{"shelves_3d.yaml", 150, 25.660849}),
                         [](const auto& info) {
                           std::string n = info.param.scene;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace mapf::roadmaps
