// Unsafe start times (CCBS) and swept volumes: hand-computed cases and sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/convex_hull.hpp>

using namespace mapf;
using namespace mapf::geometry;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

Point P(double x, double y, double z = 0) { return Point{x, y, z}; }

Shape randomShape(std::mt19937& gen, int dim) {
  std::uniform_real_distribution<double> u(0.15, 1.0), angle(-kPi, kPi), c(-0.8, 0.8);
  const int pick = std::uniform_int_distribution<int>(0, 2)(gen);
  if (dim == 3) {
    if (pick == 0) return Shape::sphere(u(gen));
    if (pick == 1) return Shape::box(u(gen), u(gen), u(gen), angle(gen));
    return Shape::capsule(u(gen) / 2, u(gen));
  }
  if (pick == 0) return Shape::disc(u(gen));
  if (pick == 1) return Shape::rectangle(u(gen), u(gen), angle(gen));
  for (;;) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 5; ++i) pts.emplace_back(c(gen), c(gen), 0);
    const auto hull = convexHull2(pts);
    if (hull.size() >= 3) return Shape::polygon(hull);
  }
}

Point randomPoint(std::mt19937& gen, int dim) {
  std::uniform_real_distribution<double> u(-2, 2);
  return Point{u(gen), u(gen), dim == 3 ? u(gen) : 0};
}

}  // namespace

TEST(GeometryConflictKinds, UnsafeStartTimesAgainstAWait) {
  // Discs of radius 0.5; a moves 10 along x in 10 s and meets b (waiting at x = 5 during
  // [0, 10]) while 4 < x < 6, i.e. during (tau + 4, tau + 6), which meets [0, 10] for
  // tau in (-6, 6).
  const ShapePair discs(Shape::disc(0.5), Shape::disc(0.5));
  const auto iv = unsafeStartTimes(discs, P(0, 0), P(10, 0), 10, Motion::wait(P(5, 0), 0, 10));
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->enter, -6, 1e-9);
  EXPECT_NEAR(iv->exit, 6, 1e-9);
  // Waiting forever from t = 3: every start after -3 collides.
  const auto forever = unsafeStartTimes(discs, P(0, 0), P(10, 0), 10, Motion::wait(P(5, 0), 3, kInf));
  ASSERT_TRUE(forever);
  EXPECT_NEAR(forever->enter, -3, 1e-9);
  EXPECT_EQ(forever->exit, kInf);
  // Waiting 1.0 off the line: touching at best, never unsafe.
  EXPECT_FALSE(unsafeStartTimes(discs, P(0, 0), P(10, 0), 10, Motion::wait(P(5, 1), 0, 10)));
}

TEST(GeometryConflictKinds, UnsafeStartTimesOfCrossingMoves) {
  // Radius 0.25 each; a goes up the y axis, b along the x axis, both 10 long in 10 s, b from
  // t = 0. With u = t - 5 the relative position is (-u, u - tau), closest at u = tau / 2 where
  // |r|^2 = tau^2 / 2: unsafe while |tau| < sqrt(1/2) (both mid-edge: the tangency case).
  const ShapePair discs(Shape::disc(0.25), Shape::disc(0.25));
  const auto iv =
      unsafeStartTimes(discs, P(0, -5), P(0, 5), 10, Motion::move(P(-5, 0), P(5, 0), 0, 10));
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->enter, -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(iv->exit, std::sqrt(0.5), 1e-9);
  // Boxes 0.5 x 0.5 on the same crossing: the Minkowski difference is the square of
  // half-width 0.5, r = (-u, u - tau) inside it needs |u| < 0.5 and |u - tau| < 0.5: |tau| < 1.
  const ShapePair boxes(Shape::rectangle(0.5, 0.5), Shape::rectangle(0.5, 0.5));
  const auto sq =
      unsafeStartTimes(boxes, P(0, -5), P(0, 5), 10, Motion::move(P(-5, 0), P(5, 0), 0, 10));
  ASSERT_TRUE(sq);
  EXPECT_NEAR(sq->enter, -1, 1e-9);
  EXPECT_NEAR(sq->exit, 1, 1e-9);
  EXPECT_THROW(unsafeStartTimes(boxes, P(0, 0), P(1, 0), 0, Motion::wait(P(0, 0), 0, 1)),
               std::invalid_argument);
}

// The unsafe interval against dense sampling of start times with the timed pair query.
TEST(GeometryConflictKinds, UnsafeStartTimesMatchSampling) {
  std::mt19937 gen(77);
  std::uniform_real_distribution<double> dur(0.5, 3), start(0, 2);
  int unsafe = 0, total = 0;
  for (int i = 0; i < 600; ++i) {
    const int dim = i % 3 == 0 ? 3 : 2;
    const ShapePair pair(randomShape(gen, dim), randomShape(gen, dim));
    const Point from = randomPoint(gen, dim);
    const Point to = i % 7 == 0 ? from : randomPoint(gen, dim);
    const double dA = dur(gen), t0 = start(gen);
    const Point bFrom = randomPoint(gen, dim);
    const Motion b = i % 11 == 0 ? Motion::wait(bFrom, t0, kInf)
                     : i % 5 == 0 ? Motion::wait(bFrom, t0, t0 + dur(gen))
                                  : Motion::move(bFrom, randomPoint(gen, dim), t0, t0 + dur(gen));
    const auto iv = unsafeStartTimes(pair, from, to, dA, b);
    ++total;
    if (iv) ++unsafe;
    const double lo = b.t0 - dA - 0.5, hi = std::min(b.t1, b.t0 + 5) + 0.5;
    constexpr int kSamples = 80;
    for (int k = 0; k <= kSamples; ++k) {
      const double tau = lo + (hi - lo) * k / kSamples;
      if (iv && std::min(std::abs(tau - iv->enter), std::abs(tau - iv->exit)) < 1e-6) continue;
      const bool expected = iv && tau > iv->enter && tau < iv->exit;
      ASSERT_EQ(pair.collide(Motion::move(from, to, tau, tau + dA), b), expected)
          << "case " << i << " " << pair.a().describe() << " vs " << pair.b().describe()
          << " tau " << tau;
    }
  }
  EXPECT_GT(unsafe, total / 10);
  EXPECT_LT(unsafe, total * 9 / 10);
}

TEST(GeometryConflictKinds, SweptVolumes) {
  const ShapePair discs(Shape::disc(0.5), Shape::disc(0.5));
  // Parallel edges 1 apart: the swept strips touch; 0.9 apart they overlap.
  EXPECT_FALSE(sweptVolumesIntersect(discs, P(0, 0), P(5, 0), P(0, 1), P(5, 1)));
  EXPECT_TRUE(sweptVolumesIntersect(discs, P(0, 0), P(5, 0), P(0, 0.9), P(5, 0.9)));
  // Crossing edges; a vertex beside an edge's end; two vertices.
  EXPECT_TRUE(sweptVolumesIntersect(discs, P(0, 0), P(5, 5), P(0, 5), P(5, 0)));
  EXPECT_TRUE(sweptVolumesIntersect(discs, P(0, 0), P(5, 0), P(5.9, 0), P(5.9, 0)));
  EXPECT_FALSE(sweptVolumesIntersect(discs, P(0, 0), P(5, 0), P(6, 0), P(6, 0)));
  EXPECT_FALSE(sweptVolumesIntersect(discs, P(0, 0), P(0, 0), P(1, 0), P(1, 0)));
  // Collinear edges end to end, and end to end with a gap wider than the shapes.
  EXPECT_TRUE(sweptVolumesIntersect(discs, P(0, 0), P(1, 0), P(1, 0), P(2, 0)));
  EXPECT_FALSE(sweptVolumesIntersect(discs, P(0, 0), P(1, 0), P(2.5, 0), P(3, 0)));

  // Against sampling of positions along both segments: a sampled collision means the swept
  // volumes intersect; and an intersection is found by sampling finely enough in most cases.
  std::mt19937 gen(5);
  int agree = 0, intersecting = 0;
  for (int i = 0; i < 300; ++i) {
    const int dim = i % 4 == 0 ? 3 : 2;
    const ShapePair pair(randomShape(gen, dim), randomShape(gen, dim));
    const Point pa = randomPoint(gen, dim), qa = randomPoint(gen, dim);
    const Point pb = randomPoint(gen, dim), qb = i % 3 == 0 ? pb : randomPoint(gen, dim);
    const bool swept = sweptVolumesIntersect(pair, pa, qa, pb, qb);
    bool sampled = false;
    constexpr int kSteps = 24;
    for (int j = 0; j <= kSteps && !sampled; ++j)
      for (int k = 0; k <= kSteps && !sampled; ++k) {
        const Vec3 a = toVec(pa) + (toVec(qa) - toVec(pa)) * j / kSteps;
        const Vec3 b = toVec(pb) + (toVec(qb) - toVec(pb)) * k / kSteps;
        sampled = pair.collideAt(a, b);
      }
    if (sampled) {
      ASSERT_TRUE(swept) << "case " << i;
    }
    intersecting += swept;
    agree += swept == sampled;
  }
  EXPECT_GE(agree, 295);
  EXPECT_GT(intersecting, 30);
}
