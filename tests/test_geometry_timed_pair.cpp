// Regression scenes with hand-computed contact intervals.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/timed_pair.hpp>

using namespace mapf;
using namespace mapf::geometry;

namespace {

constexpr double kTimeTol = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kHalfDiagonal = std::sqrt(0.5);

Point P(double x, double y, double z = 0) { return Point{x, y, z}; }

void expectInterval(const std::optional<Interval>& got, double enter, double exit) {
  ASSERT_TRUE(got.has_value()) << "expected [" << enter << ", " << exit << "]";
  EXPECT_NEAR(got->enter, enter, kTimeTol);
  EXPECT_NEAR(got->exit, exit, kTimeTol);
}

std::optional<Interval> query(const std::string& a, const Motion& ma, const std::string& b,
                              const Motion& mb) {
  const auto got = ShapePair(parseShapeSpec(a), parseShapeSpec(b)).overlapInterval(ma, mb);
  // The pair seen the other way round has the same interval.
  const auto swapped = ShapePair(parseShapeSpec(b), parseShapeSpec(a)).overlapInterval(mb, ma);
  EXPECT_EQ(got.has_value(), swapped.has_value());
  if (got && swapped) {
    EXPECT_NEAR(got->enter, swapped->enter, kTimeTol);
    EXPECT_NEAR(got->exit, swapped->exit, kTimeTol);
  }
  return got;
}

}  // namespace

TEST(GeometryTimedPair, DiscsHeadOn) {
  // Relative position (2t - 10, 0): closer than 1 for t in (4.5, 5.5).
  expectInterval(query("disc:0.5", Motion::move(P(0, 0), P(10, 0), 0, 10), "disc:0.5",
                       Motion::move(P(10, 0), P(0, 0), 0, 10)),
                 4.5, 5.5);
}

TEST(GeometryTimedPair, AxisAlignedBoxes) {
  // A 2x1 box moves along x; a unit box waits at (5, 0.5): overlap while |x - 5| < 1.5.
  const Motion a = Motion::move(P(0, 0), P(10, 0), 0, 10);
  expectInterval(query("box:2x1", a, "box:1x1", Motion::wait(P(5, 0.5), 0, kInf)), 3.5, 6.5);
  // Moved up to y = 1 the waiting box only touches the moving one's side: no collision.
  EXPECT_FALSE(query("box:2x1", a, "box:1x1", Motion::wait(P(5, 1), 0, kInf)));
  // A hair lower it is a collision, over the same times.
  expectInterval(query("box:2x1", a, "box:1x1", Motion::wait(P(5, 1 - 1e-6), 0, kInf)), 3.5, 6.5);
}

TEST(GeometryTimedPair, RotatedBoxes) {
  // A unit square turned by 45 degrees (a diamond, half-diagonal sqrt(1/2)) passes an upright
  // unit square at (5, 0): contact from x = 4.5 - sqrt(1/2) to x = 5.5 + sqrt(1/2).
  const Motion a = Motion::move(P(0, 0), P(10, 0), 0, 10);
  expectInterval(query("box:1x1@0.7853981633974483", a, "box:1x1", Motion::wait(P(5, 0), 0, 20)),
                 4.5 - kHalfDiagonal, 5.5 + kHalfDiagonal);
  // Passing 0.5 + sqrt(1/2) above it, the diamond's lower corner just touches the top side.
  EXPECT_FALSE(query("box:1x1@0.7853981633974483", a, "box:1x1",
                     Motion::wait(P(5, -0.5 - kHalfDiagonal), 0, 20)));
  // Two turned boxes, 2x1 at 90 degrees (so 1 wide, 2 high) against a 1x1 at 45 degrees,
  // meeting head-on: the gap between centres closes at speed 2 from 10.
  expectInterval(query("box:2x1@1.5707963267948966", Motion::move(P(0, 0), P(10, 0), 0, 10),
                       "box:1x1@0.7853981633974483", Motion::move(P(10, 0), P(0, 0), 0, 10)),
                 (10 - 0.5 - kHalfDiagonal) / 2, (10 + 0.5 + kHalfDiagonal) / 2);
}

TEST(GeometryTimedPair, PolygonAndDisc) {
  // A disc of radius 0.5 falls along x = 1.5 past the triangle (0,0), (2,0), (0,2): it meets
  // the hypotenuse x + y = 2 when its centre is at y = 0.5 + 0.5 sqrt(2) and leaves below the
  // bottom side at y = -0.5. y(t) = 5 - t.
  expectInterval(query("disc:0.5", Motion::move(P(1.5, 5), P(1.5, -5), 0, 10),
                       "polygon:0,0;2,0;0,2", Motion::wait(P(0, 0), 0, 10)),
                 4.5 - kHalfDiagonal, 5.5);
  // Passing right of the corner (2, 0), at x = 2.3: coming down, the disc first meets the
  // hypotenuse (whose nearest point is interior while y > 0.3), at distance (0.3 + y)/sqrt(2)
  // = 0.5, i.e. y = sqrt(1/2) - 0.3; below y = 0 only the vertex (2, 0) is within reach, while
  // 0.3^2 + y^2 < 0.5^2, i.e. down to y = -0.4.
  expectInterval(query("disc:0.5", Motion::move(P(2.3, 5), P(2.3, -5), 0, 10),
                       "polygon:0,0;2,0;0,2", Motion::wait(P(0, 0), 0, 10)),
                 5 - (kHalfDiagonal - 0.3), 5.4);
}

TEST(GeometryTimedPair, PolygonAndPolygon) {
  // The triangle (0,0), (1,0), (0,1) slides right along y = 0 through the unit square standing
  // on [2, 3] x [0, 1]: overlap while its x-range (x, x+1) meets (2, 3), x(t) = t - 5.
  const Motion a = Motion::move(P(-5, 0), P(5, 0), 0, 10);
  expectInterval(query("polygon:0,0;1,0;0,1", a, "polygon:0,0;1,0;1,1;0,1",
                       Motion::wait(P(2, 0), 0, 10)),
                 6, 8);
  // With the square lifted to [2, 3] x [1, 2] only the triangle's apex slides along its
  // bottom side: touching, never overlapping.
  EXPECT_FALSE(query("polygon:0,0;1,0;0,1", a, "polygon:0,0;1,0;1,1;0,1",
                     Motion::wait(P(2, 1), 0, 10)));
}

TEST(GeometryTimedPair, SphereAndBoxIn3D) {
  // A sphere of radius 0.5 moves along the x axis under a unit cube centred at (5, 0, 0.8)
  // (bottom face z = 0.3, 0.3 above the sphere's centre line): overlap while the distance from
  // the centre to the cube, sqrt(dx^2 + 0.3^2) with dx the distance past the cube's x-range,
  // is below 0.5, i.e. dx < 0.4: x in (4.1, 5.9).
  expectInterval(query("sphere:0.5", Motion::move(P(0, 0, 0), P(10, 0, 0), 0, 10), "box:1x1x1",
                       Motion::wait(P(5, 0, 0.8), 0, 10)),
                 4.1, 5.9);
  // Cube turned by 45 degrees about z: its x-extent grows to sqrt(1/2) either side.
  expectInterval(query("sphere:0.5", Motion::move(P(0, 0, 0), P(10, 0, 0), 0, 10),
                       "box:1x1x1@0.7853981633974483", Motion::wait(P(5, 0, 0.8), 0, 10)),
                 5 - kHalfDiagonal - 0.4, 5 + kHalfDiagonal + 0.4);
}

TEST(GeometryTimedPair, CapsulesIn3D) {
  // Vertical capsules (radius 0.2, axis length 1); the moving one passes 1.2 higher, so the
  // axes come within 0.2 vertically: overlap while dx^2 + 0.04 < 0.16.
  expectInterval(query("capsule:0.2x1", Motion::wait(P(0, 0, 0), 0, 10), "capsule:0.2x1",
                       Motion::move(P(-5, 0, 1.2), P(5, 0, 1.2), 0, 10)),
                 5 - std::sqrt(0.12), 5 + std::sqrt(0.12));
}

TEST(GeometryTimedPair, WaitingAgentGrazedByMovingOne) {
  const Motion mover = Motion::move(P(0, 0), P(10, 0), 0, 10);
  const ShapePair discs(Shape::disc(0.5), Shape::disc(0.5));
  // Centres 0.9 apart at the closest: overlap while (x - 5)^2 + 0.81 < 1.
  const auto c = findConflict(discs, mover, Motion::wait(P(5, 0.9), 0, kInf));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, ConflictKind::EdgeVertex);
  EXPECT_STREQ(conflictKindName(c->kind), "edge-vertex");
  EXPECT_NEAR(c->t.enter, 5 - std::sqrt(0.19), kTimeTol);
  EXPECT_NEAR(c->t.exit, 5 + std::sqrt(0.19), kTimeTol);
}

TEST(GeometryTimedPair, TouchingExactlyIsNotACollision) {
  const Motion mover = Motion::move(P(0, 0), P(10, 0), 0, 10);
  const ShapePair discs(Shape::disc(0.5), Shape::disc(0.5));
  // Tangent at t = 5 only.
  EXPECT_FALSE(discs.overlapInterval(mover, Motion::wait(P(5, 1), 0, kInf)));
  // Penetration 1e-10 stays below the tolerance (1e-9): still no collision ...
  EXPECT_FALSE(discs.overlapInterval(mover, Motion::wait(P(5, 1 - 1e-10), 0, kInf)));
  // ... 1e-6 is a collision, reported over the exact interval of positive depth.
  const auto hit = discs.overlapInterval(mover, Motion::wait(P(5, 1 - 1e-6), 0, kInf));
  ASSERT_TRUE(hit);
  const double half = std::sqrt(1 - (1 - 1e-6) * (1 - 1e-6));
  EXPECT_NEAR(hit->enter, 5 - half, kTimeTol);
  EXPECT_NEAR(hit->exit, 5 + half, kTimeTol);
  // Boxes face to face, standing still: touching.
  const ShapePair boxes(Shape::rectangle(1, 1), Shape::rectangle(1, 1));
  EXPECT_FALSE(boxes.collideAt(Vec3(0, 0, 0), Vec3(1, 0, 0)));
  EXPECT_TRUE(boxes.collideAt(Vec3(0, 0, 0), Vec3(1 - 1e-6, 0, 0)));
  // Corner to corner.
  EXPECT_FALSE(boxes.collideAt(Vec3(0, 0, 0), Vec3(1, 1, 0)));
}

TEST(GeometryTimedPair, BothWaitingIsVertexVertexOverTheCommonWindow) {
  const ShapePair pair(Shape::rectangle(1, 1, 0.3), Shape::disc(0.4));
  const auto c = findConflict(pair, Motion::wait(P(0, 0), 2, 9), Motion::wait(P(0.5, 0.2), 0, 7));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, ConflictKind::VertexVertex);
  EXPECT_DOUBLE_EQ(c->t.enter, 2);
  EXPECT_DOUBLE_EQ(c->t.exit, 7);
  EXPECT_EQ(conflictKind(Motion::move(P(0, 0), P(1, 0), 0, 1), Motion::move(P(0, 0), P(1, 0), 0, 1)),
            ConflictKind::EdgeEdge);
  // Windows that do not meet, or meet at one instant.
  EXPECT_FALSE(pair.overlapInterval(Motion::wait(P(0, 0), 0, 1), Motion::wait(P(0, 0), 2, 3)));
  expectInterval(pair.overlapInterval(Motion::wait(P(0, 0), 0, 1), Motion::wait(P(0, 0), 1, 3)), 1, 1);
}

TEST(GeometryTimedPair, Rejects2DWith3D) {
  EXPECT_THROW(ShapePair(Shape::disc(1), Shape::sphere(1)), std::invalid_argument);
}

TEST(GeometryTimedPair, PointAgentsAgainstShapes) {
  // A point agent moving through a unit box at the origin: inside while |x| < 0.5.
  const ShapePair pointBox(Shape::point(2), Shape::rectangle(1, 1));
  expectInterval(pointBox.overlapInterval(Motion::move(P(-5, 0), P(5, 0), 0, 10),
                                          Motion::wait(P(0, 0), 0, 10)),
                 4.5, 5.5);
  // Along the box's side: touching only.
  EXPECT_FALSE(pointBox.overlapInterval(Motion::move(P(-5, 0.5), P(5, 0.5), 0, 10),
                                        Motion::wait(P(0, 0), 0, 10)));
  // Two points have no volume: never an overlap here (lib/validate has its own rule).
  const ShapePair points(Shape::point(3), Shape::point(3));
  EXPECT_FALSE(points.overlapInterval(Motion::wait(P(0, 0, 0), 0, 1), Motion::wait(P(0, 0, 0), 0, 1)));
  EXPECT_EQ(Shape::point(3).describe(), "point:3");
  EXPECT_THROW(ShapePair(Shape::point(3), Shape::disc(1)), std::invalid_argument);
}

TEST(GeometryTimedPair, ShapePairCacheReusesPairs) {
  ShapePairCache cache;
  const ShapePair& first = cache.get(Shape::disc(0.5), Shape::rectangle(1, 2));
  EXPECT_EQ(&cache.get(Shape::disc(0.5), Shape::rectangle(1, 2)), &first);
  EXPECT_NE(&cache.get(Shape::rectangle(1, 2), Shape::disc(0.5)), &first);
  EXPECT_EQ(first.a().describe(), "disc:0.5");
}

TEST(GeometryTimedPair, BoxesAndMeshIn3D) {
  // Unit cubes, one moving along x through the other: |x - 5| < 1.
  const Motion a = Motion::move(P(0, 0, 0), P(10, 0, 0), 0, 10);
  expectInterval(query("box:1x1x1", a, "box:1x1x1", Motion::wait(P(5, 0, 0.5), 0, 10)), 4, 6);
  // Stacked face to face (z offset 1): sliding across the top face is touching only.
  EXPECT_FALSE(query("box:1x1x1", a, "box:1x1x1", Motion::wait(P(5, 0, 1), 0, 10)));
  // A sphere of radius 0.2 falls along (0.25, 0.25, z) onto the tetrahedron (0,0,0), (1,0,0),
  // (0,1,0), (0,0,1): it meets the slanted face x + y + z = 1 at distance 0.2 when
  // z = 0.5 + 0.2 sqrt(3), and leaves through the bottom face at z = -0.2. z(t) = 5 - t.
  expectInterval(query("sphere:0.2", Motion::move(P(0.25, 0.25, 5), P(0.25, 0.25, -5), 0, 10),
                       "mesh:0,0,0;1,0,0;0,1,0;0,0,1", Motion::wait(P(0, 0, 0), 0, 10)),
                 4.5 - 0.2 * std::sqrt(3.0), 5.2);
}
