// The solver's headway geometry of two point agents (lib/continuous/point_headway.hpp, used by
// CCBS through DiscPairGeometry) on hand-computed cases, and against the validator's own code
// (lib/validate/point_headway.hpp) on random motions along a lattice's edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/point_headway.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/validate/point_headway.hpp>

using namespace mapf;

namespace {

constexpr double kEps = 1e-9;

DiscMotion move(double x0, double y0, double x1, double y1, double t0, double t1) {
  return DiscMotion{{x0, y0, 0}, {x1, y1, 0}, t0, t1, 0};
}
DiscMotion wait(double x, double y, double t0, double t1) {
  return DiscMotion::wait({x, y, 0}, t0, t1, 0);
}
MovingDisc asValidatorMotion(const DiscMotion& m) {
  return MovingDisc{m.t0, m.t1, Point{m.from.x, m.from.y, m.from.z},
                    Point{m.to.x, m.to.y, m.to.z}, 0};
}
// The smallest |gap| of a gap range (0 when it holds 0).
double smallestGap(const HeadwayGaps& g) {
  if (g.lo <= 0 && g.hi >= 0) return 0;
  return std::min(std::fabs(g.lo), std::fabs(g.hi));
}

}  // namespace

TEST(ContinuousPointHeadway, CrossingAtAPoint) {
  // Perpendicular through the origin: a there at t = 2, b at t = 2.5.
  const DiscMotion a = move(-2, 0, 2, 0, 0, 4), b = move(0, -2, 0, 2, 0.5, 4.5);
  const HeadwayGaps g = headwayGaps(a, b);
  EXPECT_NEAR(g.lo, 0.5, kEps);
  EXPECT_NEAR(g.hi, 0.5, kEps);
  EXPECT_TRUE(g.collide(kPointHeadway));
  EXPECT_FALSE(g.collide(0.5));  // exactly the headway apart: no collision
  // a delayed by d collides for d in (0.5 - h, 0.5 + h): the move/move window ends at 1.5.
  const DiscPairGeometry points({0, 0}, 1);
  EXPECT_NEAR(points.unsafeIntervalEnd(0, a, 1, b, 0), 1.5, kEps);
  // b, 0.5 after a there, may start no earlier than 1: b's gaps are -0.5, its window ends at
  // 0.5 + (-0.5 + 1).
  EXPECT_NEAR(points.unsafeIntervalEnd(1, b, 0, a, 0), 1, kEps);
  // Parallel lines one unit apart share no point.
  EXPECT_TRUE(headwayGaps(a, move(-2, 1, 2, 1, 0, 4)).empty());
}

TEST(ContinuousPointHeadway, OneLineBothWays) {
  // Head-on on [0, 4] at unit speed: a at x at x, b at x at 4 - x + 1; the gap 5 - 2x runs
  // from 5 to -3 along the shared stretch, so they collide for any headway.
  const DiscMotion a = move(0, 0, 4, 0, 0, 4), b = move(4, 0, 0, 0, 1, 5);
  const HeadwayGaps g = headwayGaps(a, b);
  EXPECT_NEAR(g.lo, -3, kEps);
  EXPECT_NEAR(g.hi, 5, kEps);
  EXPECT_NEAR(g.firstA, 0, kEps);
  EXPECT_NEAR(g.firstB, 1, kEps);
  // Same direction one unit behind on an overlapping stretch [1, 4]: a constant gap.
  const HeadwayGaps f = headwayGaps(a, move(1, 0, 6, 0, 1.2, 6.2));
  EXPECT_NEAR(f.lo, 0.2, kEps);
  EXPECT_NEAR(f.hi, 0.2, kEps);
}

TEST(ContinuousPointHeadway, MoveAgainstWait) {
  // b rests at (2, 0) from t = 3 on; a passes there at t = 2.
  const DiscMotion a = move(0, 0, 4, 0, 0, 4), b = wait(2, 0, 3, kInf);
  const HeadwayGaps g = headwayGaps(a, b);
  EXPECT_NEAR(g.lo, 1, kEps);
  EXPECT_EQ(g.hi, kInf);
  EXPECT_FALSE(g.collide(1));  // b arrives exactly one headway after a's passage
  EXPECT_TRUE(g.collide(1.5));
  const DiscPairGeometry points({0, 0}, 1.5);
  // a's presence at (2, 0): any presence of b within the headway of t = 2 collides.
  const TimeInterval over = points.presenceOverlap(0, a, 1, {2, 0, 0});
  EXPECT_NEAR(over.lo, 0.5, kEps);
  EXPECT_NEAR(over.hi, 3.5, kEps);
  EXPECT_TRUE(points.presenceOverlap(0, a, 1, {2, 1, 0}).empty());
  EXPECT_EQ(points.headway(0, 1), 1.5);
  EXPECT_EQ(DiscPairGeometry({0, 0.1}, 1.5).headway(0, 1), 0);  // a point and a disc
}

TEST(ContinuousPointHeadway, AgreesWithTheValidatorOnRandomLatticeMotions) {
  // Motions along the edges and diagonals of a 3 x 3 lattice (so that they often share
  // points: vertices, stretches of one line, crossings of diagonals) and waits at its
  // vertices. The solver's gap range and the validator's closest passage must agree on
  // whether the motions share a point and on the smallest gap; and a start delayed to the
  // solver's unsafe interval end must keep the headway exactly (valid), just before it not.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(0, 2), step(-1, 1);
  std::uniform_real_distribution<double> start(0, 3), speed(0.5, 2);
  const double h = kPointHeadway;
  int shared = 0, colliding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    DiscMotion m[2];
    for (DiscMotion& x : m) {
      const int x0 = coord(rng), y0 = coord(rng);
      int x1 = std::clamp(x0 + step(rng), 0, 2), y1 = std::clamp(y0 + step(rng), 0, 2);
      if (rng() % 5 == 0) x1 = x0, y1 = y0;  // a wait
      const double t0 = start(rng);
      const double len = std::hypot(x1 - x0, y1 - y0);
      const double rest = rng() % 4 == 0 ? kInf : t0 + start(rng) + 0.1;  // a final wait, or not
      const double t1 = len > 0 ? t0 + len / speed(rng) : rest;
      x = DiscMotion{{double(x0), double(y0), 0}, {double(x1), double(y1), 0}, t0, t1, 0};
    }
    const HeadwayGaps g = headwayGaps(m[0], m[1]);
    const auto v = closestPassage(asValidatorMotion(m[0]), asValidatorMotion(m[1]), 1e-9);
    ASSERT_EQ(!g.empty(), v.has_value()) << "trial " << trial;
    if (g.empty()) continue;
    ++shared;
    EXPECT_NEAR(smallestGap(g), v->gap, 1e-9) << "trial " << trial;
    if (!g.collide(h) || m[0].waiting()) continue;
    ++colliding;
    // Delay m[0] (a move) to the end of its unsafe window: exactly the headway apart.
    const DiscPairGeometry points({0, 0}, h);
    const double end = points.unsafeIntervalEnd(0, m[0], 1, m[1], 0);
    if (!(end < kInf)) continue;  // m[1] rests there for ever: no delay helps
    for (auto [shift, valid] : {std::pair{end - m[0].t0, true}, {end - m[0].t0 - 1e-6, false}}) {
      DiscMotion later = m[0];
      later.t0 += shift;
      later.t1 += shift;
      const auto w = closestPassage(asValidatorMotion(later), asValidatorMotion(m[1]), 1e-9);
      ASSERT_TRUE(w.has_value());
      EXPECT_EQ(w->gap >= h - 1e-9, valid) << "trial " << trial << " gap " << w->gap;
    }
  }
  EXPECT_GT(shared, 300);
  EXPECT_GT(colliding, 100);
}
