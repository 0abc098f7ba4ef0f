// The shaped-collision validation pass on hand-made plans with hand-computed contact
// intervals, on a small 2D roadmap, a 3D roadmap and a grid.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/io/json.hpp>
#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/validate/continuous_validator.hpp>

using namespace mapf;
using mapf::geometry::validateShapedPlan;

namespace {

constexpr double kEps = 1e-9;
const double kInf = std::numeric_limits<double>::infinity();

// 2D cross: 0 (0,0) - 1 (4,0) along x; 2 (2,-2) - 3 (2,2) along x = 2, through 4 (2,0);
// 5 (2,1). Edges both ways, weight = length.
std::shared_ptr<const Graph> cross2d() {
  auto g = std::make_shared<Graph>(2);
  for (const Point& p : {Point{0, 0, 0}, Point{4, 0, 0}, Point{2, -2, 0}, Point{2, 2, 0},
                         Point{2, 0, 0}, Point{2, 1, 0}})
    g->addVertex(p);
  for (const auto& [u, v] : {std::pair{0, 1}, {2, 3}, {2, 4}, {4, 3}, {0, 4}}) {
    g->addEdge(u, v);
    g->addEdge(v, u);
  }
  return g;
}

// 3D cross: 0 (0,0,0) - 1 (4,0,0) along x; 2 (2,0,-2) - 3 (2,0,2) along z, through 4 (2,0,0).
std::shared_ptr<const Graph> cross3d() {
  auto g = std::make_shared<Graph>(3);
  for (const Point& p : {Point{0, 0, 0}, Point{4, 0, 0}, Point{2, 0, -2}, Point{2, 0, 2},
                         Point{2, 0, 0}})
    g->addVertex(p);
  for (const auto& [u, v] : {std::pair{0, 1}, {2, 3}, {2, 4}}) {
    g->addEdge(u, v);
    g->addEdge(v, u);
  }
  return g;
}

Agent agent(VertexId s, VertexId g, const std::string& shape, double boundingRadius) {
  Agent a;
  a.start = s;
  a.goal = g;
  a.shape = shape;
  a.radius = boundingRadius;
  return a;
}

// A path that moves straight from s to g during [0, d] (a wait at s when s == g, d = 0).
TimedPath straight(VertexId s, VertexId g, double d) {
  if (s == g) return {{0, s}};
  return {{0, s}, {d, g}};
}

void expectCollision(const CollisionReport& c, const std::string& kind, int i, int j, double enter,
                     double exit) {
  EXPECT_EQ(c.kind, kind);
  EXPECT_EQ(c.agents, (std::vector<int>{i, j}));
  EXPECT_NEAR(c.tEnter, enter, kEps);
  if (std::isinf(exit))
    EXPECT_TRUE(std::isinf(c.tExit)) << c.tExit;
  else
    EXPECT_NEAR(c.tExit, exit, kEps);
}

}  // namespace

TEST(GeometryShapedValidation, HeadOnBoxesCollideEdgeEdge) {
  // Two unit squares head-on along x: relative x = 2t - 4, overlap while |2t - 4| < 1.
  const Problem p = makeGraphProblem(
      cross2d(), {agent(0, 1, "box:1x1", std::sqrt(0.5)), agent(1, 0, "box:1x1", std::sqrt(0.5))});
  const ValidationReport r = validateShapedPlan(p, Plan{{straight(0, 1, 4), straight(1, 0, 4)}});
  EXPECT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(r.collisions.size(), 1u);
  expectCollision(r.collisions[0], "edge-edge", 0, 1, 1.5, 2.5);
  EXPECT_FALSE(r.valid);
  EXPECT_DOUBLE_EQ(r.soc, 8);
}

TEST(GeometryShapedValidation, AxisAlignedAndRotatedBoxes) {
  // Boxes 1 x 0.2 crossing at right angles: agent 0 at (t, 0), agent 1 at (2, t - 2).
  const Plan crossing{{straight(0, 1, 4), straight(2, 3, 4)}};
  const auto collisions = [&](const std::string& shape0, const std::string& shape1) {
    const Problem p = makeGraphProblem(cross2d(), {agent(0, 1, shape0, 0.6), agent(2, 3, shape1, 0.6)});
    return validateShapedPlan(p, crossing).collisions;
  };
  // |t - 2| < 0.5 + 0.5 in x and |t - 2| < 0.1 + 0.1 in y.
  auto c = collisions("box:1x0.2", "box:1x0.2");
  ASSERT_EQ(c.size(), 1u);
  expectCollision(c[0], "edge-edge", 0, 1, 1.8, 2.2);
  // Agent 0 yawed by pi/2 (0.2 wide, 1 tall): |t - 2| < 0.1 + 0.5 in x and 0.5 + 0.1 in y.
  c = collisions("box:1x0.2@1.5707963267948966", "box:1x0.2");
  ASSERT_EQ(c.size(), 1u);
  expectCollision(c[0], "edge-edge", 0, 1, 1.4, 2.6);

  // Head-on along x: a unit square yawed by pi/4 (a diamond, tip sqrt(2)/2 from its centre)
  // at (t, 0) and an axis-aligned unit square at (4 - t, 0): the tip crosses the face when
  // t + sqrt(2)/2 > 4 - t - 0.5.
  const Problem p = makeGraphProblem(
      cross2d(), {agent(0, 1, "box:1x1@0.7853981633974483", std::sqrt(0.5)),
                  agent(1, 0, "box:1x1", std::sqrt(0.5))});
  c = validateShapedPlan(p, Plan{{straight(0, 1, 4), straight(1, 0, 4)}}).collisions;
  ASSERT_EQ(c.size(), 1u);
  const double q = std::sqrt(2.0) / 4;
  expectCollision(c[0], "edge-edge", 0, 1, 1.75 - q, 2.25 + q);
}

TEST(GeometryShapedValidation, PolygonWaitingOnTheWayOfADisc) {
  // Triangle (0,0) (1,0) (0,1) resting at (2, 0); a disc of radius 0.5 moves up x = 2 from
  // y = -2 to y = 2: it enters at y = -0.5 (t = 1.5) and leaves past the corner (2, 1) at
  // y = 1.5 (t = 3.5).
  const Problem p = makeGraphProblem(
      cross2d(), {agent(4, 4, "polygon:0,0;1,0;0,1", 1), agent(2, 3, "disc:0.5", 0.5)});
  const ValidationReport r = validateShapedPlan(p, Plan{{straight(4, 4, 0), straight(2, 3, 4)}});
  ASSERT_EQ(r.collisions.size(), 1u);
  expectCollision(r.collisions[0], "edge-vertex", 0, 1, 1.5, 3.5);
}

TEST(GeometryShapedValidation, WaitingDiscGrazedByAMovingBox) {
  // A unit square moves along y = 0 from x = 0 to x = 4; a disc of radius 0.6 waits at
  // (2, 1), 0.1 deep into the square's path: contact while the square's top corner is
  // within 0.6 of the centre, |x - 2| < 0.5 + sqrt(0.6^2 - 0.5^2).
  const Problem p = makeGraphProblem(
      cross2d(), {agent(0, 1, "box:1x1", std::sqrt(0.5)), agent(5, 5, "disc:0.6", 0.6)});
  const Plan plan{{straight(0, 1, 4), straight(5, 5, 0)}};
  const ValidationReport r = validateShapedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  const double half = 0.5 + std::sqrt(0.11);
  expectCollision(r.collisions[0], "edge-vertex", 0, 1, 2 - half, 2 + half);

  // A disc of radius 0.5 at the same place only touches the square's side: no collision.
  const Problem touching = makeGraphProblem(
      cross2d(), {agent(0, 1, "box:1x1", std::sqrt(0.5)), agent(5, 5, "disc:0.5", 0.5)});
  EXPECT_TRUE(validateShapedPlan(touching, plan).valid);
}

TEST(GeometryShapedValidation, ShapedAgentAgainstAnUnshapedDiscAndAPoint) {
  // Agent 1 has no shape but a radius: a disc. Agent 2 is a point.
  Problem p = makeGraphProblem(cross2d(), {agent(0, 1, "box:1x1", std::sqrt(0.5)),
                                           agent(5, 5, "", 0.6), agent(3, 2, "", 0)});
  const Plan plan{{straight(0, 1, 4), straight(5, 5, 0), straight(3, 2, 4)}};
  const ValidationReport r = validateShapedPlan(p, plan);
  // The point at (2, 2 - t) is inside the disc at (2, 1) for t in (0.4, 1.6) (an unshaped
  // pair: the continuous validator's collision), and inside the square at (t, 0) while
  // |2 - t| < 0.5; the square grazes the disc as in the test above.
  ASSERT_EQ(r.collisions.size(), 3u);
  const double half = 0.5 + std::sqrt(0.11);
  expectCollision(r.collisions[0], "edge-vertex", 1, 2, 0.4, 1.6);
  expectCollision(r.collisions[1], "edge-vertex", 0, 1, 2 - half, 2 + half);
  expectCollision(r.collisions[2], "edge-edge", 0, 2, 1.5, 2.5);
}

TEST(GeometryShapedValidation, RestingForeverHasAnInfiniteExit) {
  // A disc of radius 0.5 comes up x = 2 and stops at (2, 0), where a unit square rests:
  // contact from y = -1 (t = 1) for ever.
  const Problem p = makeGraphProblem(
      cross2d(), {agent(4, 4, "box:1x1", std::sqrt(0.5)), agent(2, 4, "disc:0.5", 0.5)});
  const ValidationReport r = validateShapedPlan(p, Plan{{straight(4, 4, 0), straight(2, 4, 2)}});
  ASSERT_EQ(r.collisions.size(), 1u);
  expectCollision(r.collisions[0], "edge-vertex", 0, 1, 1, kInf);
}

TEST(GeometryShapedValidation, SphereThroughABoxIn3D) {
  // A unit cube rests at (2, 0, 0); a sphere of radius 0.5 moves along z from -2 to 2:
  // overlap while |z| < 1, t in (1, 3). A capsule (radius 0.2, length 1) rests at (4, 0, 0),
  // 1.5 from the cube's centre: clear of it.
  const Problem p = makeGraphProblem(
      cross3d(), {agent(4, 4, "box:1x1x1", std::sqrt(0.75)), agent(2, 3, "sphere:0.5", 0.5),
                  agent(1, 1, "capsule:0.2x1", 0.7)});
  const Plan plan{{straight(4, 4, 0), straight(2, 3, 4), straight(1, 1, 0)}};
  const ValidationReport r = validateShapedPlan(p, plan);
  EXPECT_TRUE(r.errors.empty());
  ASSERT_EQ(r.collisions.size(), 1u);
  expectCollision(r.collisions[0], "edge-vertex", 0, 1, 1, 3);
}

TEST(GeometryShapedValidation, BoxAlongXMeetsASphereGoingUpIn3D) {
  // A box 1 x 1 x 0.4 moves along x (x = t), a sphere of radius 0.3 along z (z = t - 2).
  // With u = |t - 2| the sphere's centre is (u, 0, u) from the box's, at distance
  // hypot(max(0, u - 0.5), max(0, u - 0.2)) from the box: below 0.3 exactly while u < 0.5.
  const Problem p = makeGraphProblem(
      cross3d(), {agent(0, 1, "box:1x1x0.4", 0.75), agent(2, 3, "sphere:0.3", 0.3)});
  const ValidationReport r = validateShapedPlan(p, Plan{{straight(0, 1, 4), straight(2, 3, 4)}});
  ASSERT_EQ(r.collisions.size(), 1u);
  expectCollision(r.collisions[0], "edge-edge", 0, 1, 1.5, 2.5);
}

TEST(GeometryShapedValidation, TwoDimensionalShapeOnA3DRoadmapIsAnError) {
  const Problem p = makeGraphProblem(
      cross3d(), {agent(0, 1, "box:1x1", std::sqrt(0.5)), agent(2, 3, "sphere:0.5", 0.5)});
  const ValidationReport r = validateShapedPlan(p, Plan{{straight(0, 1, 4), straight(2, 3, 4)}});
  ASSERT_FALSE(r.errors.empty());
  EXPECT_NE(r.errors[0].find("agent 0: shape box:1x1 is 2D"), std::string::npos) << r.errors[0];
  EXPECT_FALSE(r.valid);
}

TEST(GeometryShapedValidation, PathErrorsStillComeFromTheContinuousValidator) {
  const Problem p = makeGraphProblem(
      cross2d(), {agent(0, 1, "box:1x1", std::sqrt(0.5)), agent(2, 3, "disc:0.5", 0.5)});
  // Agent 0 is too fast (4 in 3), agent 1 jumps 2 -> 1 (no edge).
  const ValidationReport r =
      validateShapedPlan(p, Plan{{straight(0, 1, 3), {{0, 2}, {2, 1}, {4, 3}}}});
  ASSERT_GE(r.errors.size(), 2u);
  EXPECT_NE(r.errors[0].find("agent 0: move at t = 0"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[1].find("is not an edge"), std::string::npos) << r.errors[1];
}

TEST(GeometryShapedValidation, ShapesSweptOverBlockedCellsOnAGrid) {
  // 5 x 3 grid, cell (2, 0) blocked. A box 0.8 x 0.8 moving along row 1 stays clear (it
  // reaches down to y = 0.6 > 0.5); a box 0.8 x 1.4 (down to y = 0.3) overlaps (2, 0) resting at
  // (2, 1) and on the moves to and from there, but not at (1, 1) (x <= 1.4), where a disc of its
  // bounding radius would already reach the cell: only the real shape counts.
  GridMap map(5, 3);
  map.setBlocked(2, 0, true);
  auto grid = std::make_shared<const Grid>(map, 4);
  const auto row1 = [&](const std::string& shape, double r) {
    Agent a = agent(grid->vertexAt(0, 1), grid->vertexAt(4, 1), shape, r);
    Problem p = makeGridProblem(grid, {a});
    TimedPath path;
    for (int x = 0; x <= 4; ++x) path.push_back({double(x), grid->vertexAt(x, 1)});
    return validateShapedPlan(p, Plan{{path}});
  };
  const ValidationReport clear = row1("box:0.8x0.8", std::sqrt(0.32));
  EXPECT_TRUE(clear.valid) << (clear.errors.empty() ? "" : clear.errors[0]);
  const ValidationReport hit = row1("box:0.8x1.4", std::hypot(0.4, 0.7));
  ASSERT_EQ(hit.errors.size(), 3u);
  EXPECT_EQ(hit.errors[0], "agent 0: box:0.8x1.4 at (2, 1) (t = 2) overlaps blocked cell (2, 0)");
  EXPECT_EQ(hit.errors[1],
            "agent 0: move at t = 1 from (1, 1) to (2, 1) sweeps its box:0.8x1.4 over blocked cell (2, 0)");
  EXPECT_EQ(hit.errors[2],
            "agent 0: move at t = 2 from (2, 1) to (3, 1) sweeps its box:0.8x1.4 over blocked cell (2, 0)");
  EXPECT_FALSE(hit.valid);
  // Yawed by pi/2 the box is 1.4 wide: at (0, 1) it sticks out of the map (x < -0.5), and
  // cells outside the map count as blocked.
  const ValidationReport border = row1("box:0.8x1.4@1.5707963267948966", std::hypot(0.4, 0.7));
  ASSERT_FALSE(border.errors.empty());
  EXPECT_EQ(border.errors[0],
            "agent 0: box:0.8x1.4@1.5707963267948966 at (0, 1) (t = 0) overlaps blocked cell (-1, 1)");
}

TEST(GeometryShapedValidation, DiscShapesAgreeWithTheDiscValidatorOnRandomPlans) {
  // The same random plans, once with unshaped agents of radius r (lib's disc validator) and
  // once with the shapes disc:r / sphere:r (this pass, through geometry): the same collisions.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0, 6), radius(0.2, 0.8), wait(0, 1.5);
  int compared = 0;
  for (int dim : {2, 3}) {
    for (int round = 0; round < 40; ++round) {
      auto g = std::make_shared<Graph>(dim);
      const int n = 7;
      for (int v = 0; v < n; ++v) g->addVertex(Point{coord(rng), coord(rng), dim == 3 ? coord(rng) : 0});
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v)
          if (u != v) g->addEdge(u, v);
      std::vector<Agent> discs, shapes;
      Plan plan;
      for (int i = 0; i < 4; ++i) {
        TimedPath path{{0, static_cast<VertexId>(rng() % n)}};
        double t = 0;
        for (int k = 0; k < 4; ++k) {
          if (rng() % 2) {
            t += wait(rng);
            path.push_back({t, path.back().v});
          }
          VertexId next = static_cast<VertexId>(rng() % n);
          if (next == path.back().v) next = (next + 1) % n;
          t += g->distance(path.back().v, next);
          path.push_back({t, next});
        }
        const double r = radius(rng);
        discs.push_back(agent(path.front().v, path.back().v, "", r));
        shapes.push_back(agent(path.front().v, path.back().v,
                               (dim == 2 ? "disc:" : "sphere:") + json::formatNumber(r), r));
        plan.paths.push_back(path);
      }
      const ValidationReport expected = validateTimedPlan(makeGraphProblem(g, discs), plan);
      const ValidationReport got = validateShapedPlan(makeGraphProblem(g, shapes), plan);
      SCOPED_TRACE("dimension " + std::to_string(dim) + ", round " + std::to_string(round));
      EXPECT_TRUE(got.errors.empty()) << got.errors[0];
      ASSERT_EQ(got.collisions.size(), expected.collisions.size());
      compared += static_cast<int>(got.collisions.size());
      for (size_t c = 0; c < got.collisions.size(); ++c) {
        const CollisionReport& e = expected.collisions[c];
        expectCollision(got.collisions[c], e.kind, e.agents[0], e.agents[1], e.tEnter, e.tExit);
      }
    }
  }
  EXPECT_GT(compared, 40) << "the random plans should collide often";
}
