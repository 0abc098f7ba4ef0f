#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <mapf/continuous/disc_motion.hpp>

using namespace mapf;

namespace {
constexpr double kEps = 1e-9;
DiscMotion mv(double x0, double y0, double x1, double y1, double t0, double dur, double r) {
  return DiscMotion::move({x0, y0}, {x1, y1}, t0, dur, r);
}
}  // namespace

TEST(ContinuousDiscMotion, HeadOn) {
  // Unit speed towards each other on y = 0; |4 - 2t| < 1 for t in (1.5, 2.5).
  const DiscMotion a = mv(0, 0, 4, 0, 0, 4, 0.5), b = mv(4, 0, 0, 0, 0, 4, 0.5);
  const TimeInterval c = collisionInterval(a, b);
  ASSERT_FALSE(c.empty());
  EXPECT_NEAR(c.lo, 1.5, kEps);
  EXPECT_NEAR(c.hi, 2.5, kEps);
  // Delaying a by x: they still meet at t = 2 + x/2 while b moves, i.e. for every x < 4.
  EXPECT_NEAR(unsafeIntervalEnd(a, b, 0), 4.0, 1e-12);
}

TEST(ContinuousDiscMotion, Crossing) {
  // Perpendicular through the origin, both at the origin at t = 2: distance sqrt2 |t - 2|.
  const DiscMotion a = mv(0, -2, 0, 2, 0, 4, 0.25), b = mv(-2, 0, 2, 0, 0, 4, 0.25);
  const TimeInterval c = collisionInterval(a, b);
  ASSERT_FALSE(c.empty());
  EXPECT_NEAR(c.lo, 2 - 0.5 / std::sqrt(2.0), kEps);
  EXPECT_NEAR(c.hi, 2 + 0.5 / std::sqrt(2.0), kEps);
  // Delay x gives minimum distance x / sqrt2: unsafe while x < 0.5 sqrt2.
  EXPECT_NEAR(unsafeIntervalEnd(a, b, 0), 0.5 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(unsafeIntervalEnd(b, a, 0), 0.5 * std::sqrt(2.0), 1e-9);
  // With a positive precision the end is an upper bracket within that precision.
  const double coarse = unsafeIntervalEnd(a, b, 1e-3);
  EXPECT_GE(coarse, 0.5 * std::sqrt(2.0));
  EXPECT_LE(coarse, 0.5 * std::sqrt(2.0) + 1e-3);
}

TEST(ContinuousDiscMotion, Overtaking) {
  // a at speed 2 catches b at speed 1 from behind: distance |t - 1|.
  const DiscMotion a = mv(0, 0, 4, 0, 0, 2, 0.25), b = mv(1, 0, 3, 0, 0, 2, 0.25);
  const TimeInterval c = collisionInterval(a, b);
  ASSERT_FALSE(c.empty());
  EXPECT_NEAR(c.lo, 0.5, kEps);
  EXPECT_NEAR(c.hi, 1.5, kEps);
}

TEST(ContinuousDiscMotion, ParallelAndTouchingExactly) {
  // Parallel lanes 1 apart: radii 0.4 never meet, 0.5 touch exactly (no conflict), 0.51 overlap
  // the whole time.
  EXPECT_FALSE(collide(mv(0, 0, 4, 0, 0, 4, 0.4), mv(0, 1, 4, 1, 0, 4, 0.4)));
  EXPECT_FALSE(collide(mv(0, 0, 4, 0, 0, 4, 0.5), mv(0, 1, 4, 1, 0, 4, 0.5)));
  const TimeInterval c = collisionInterval(mv(0, 0, 4, 0, 0, 4, 0.51), mv(0, 1, 4, 1, 0, 4, 0.51));
  ASSERT_FALSE(c.empty());
  EXPECT_NEAR(c.lo, 0, kEps);
  EXPECT_NEAR(c.hi, 4, kEps);
  // Head-on on lanes 1 apart: closest approach is exactly r1 + r2 = 1: touching only.
  EXPECT_FALSE(collide(mv(0, 0, 4, 0, 0, 4, 0.5), mv(4, 1, 0, 1, 0, 4, 0.5)));
  // Time windows that only share an instant do not collide.
  EXPECT_FALSE(collide(mv(0, 0, 1, 0, 0, 1, 0.5), mv(1, 0, 2, 0, 1, 1, 0.5)));
}

TEST(ContinuousDiscMotion, OneAgentWaiting) {
  const DiscMotion a = mv(0, 0, 4, 0, 0, 4, 0.5);
  const DiscMotion w = DiscMotion::wait({2, 0}, 0, kInf, 0.5);
  const TimeInterval c = collisionInterval(a, w);
  ASSERT_FALSE(c.empty());
  EXPECT_NEAR(c.lo, 1, kEps);
  EXPECT_NEAR(c.hi, 3, kEps);
  const TimeInterval p = presenceOverlap(a, {2, 0}, 0.5);
  EXPECT_NEAR(p.lo, 1, kEps);
  EXPECT_NEAR(p.hi, 3, kEps);
  // Start times that hit a wait over [0, 5]: the overlap (s + 1, s + 3) meets (0, 5).
  const TimeInterval s = unsafeStartsVsWait(a, {2, 0}, 0.5, 0, 5);
  EXPECT_NEAR(s.lo, -3, kEps);
  EXPECT_NEAR(s.hi, 4, kEps);
  EXPECT_NEAR(unsafeIntervalEnd(a, DiscMotion::wait({2, 0}, 0, 5, 0.5), 0), 4, kEps);
  // Waiting forever: every later start collides.
  EXPECT_EQ(unsafeStartsVsWait(a, {2, 0}, 0.5, 0, kInf).hi, kInf);
  // Beside the path at distance 1 with radii summing to 1: touching, no conflict.
  EXPECT_TRUE(unsafeStartsVsWait(a, {2, 1}, 0.5, 0, kInf).empty());
}

TEST(ContinuousDiscMotion, DifferentRadiiAndSpeeds) {
  // Speed 3, radius 0.2 passing a resting disc of radius 1 at distance 1 from the line:
  // (3t - 3)^2 + 1 < 1.44.
  const DiscMotion a = mv(0, 0, 6, 0, 0, 2, 0.2);
  const TimeInterval c = collisionInterval(a, DiscMotion::wait({3, 1}, 0, kInf, 1.0));
  ASSERT_FALSE(c.empty());
  const double half = std::sqrt(0.44) / 3;
  EXPECT_NEAR(c.lo, 1 - half, kEps);
  EXPECT_NEAR(c.hi, 1 + half, kEps);
  // Head-on at speeds 2 and 1, radii 0.3 and 0.7: |3t - 6| < 1.
  const DiscMotion f = mv(0, 0, 6, 0, 0, 3, 0.3), s = mv(6, 0, 0, 0, 0, 6, 0.7);
  const TimeInterval h = collisionInterval(f, s);
  ASSERT_FALSE(h.empty());
  EXPECT_NEAR(h.lo, 5.0 / 3, kEps);
  EXPECT_NEAR(h.hi, 7.0 / 3, kEps);
  // Delaying the fast one by x they meet at t = 2 + 2x/3, inside both windows for x < 6.
  EXPECT_NEAR(unsafeIntervalEnd(f, s, 0), 6, 1e-9);
  // Delaying the slow one by y: the offset 3t - 6 - y ranges over (2y - 6, 3 - y) on the
  // shared window (y, 3), which meets (-1, 1) for every y < 3; from y = 3 on f has arrived.
  EXPECT_NEAR(unsafeIntervalEnd(s, f, 0), 3, 1e-9);
}

TEST(ContinuousDiscMotion, UnsafeIntervalHoldsOnlyCollidingStarts) {
  // Property: on random move pairs every sampled start in [t0, end) collides, and the start
  // at `end` does not.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  int checked = 0;
  for (int it = 0; it < 400; ++it) {
    const DiscMotion a = mv(U(rng), U(rng), U(rng), U(rng), 0, 2 + U(rng) / 2, 0.4);
    const DiscMotion b = mv(U(rng), U(rng), U(rng), U(rng), U(rng) / 3, 2 + U(rng) / 2, 0.3);
    if (!collide(a, b)) continue;
    ++checked;
    const double end = unsafeIntervalEnd(a, b, 0);
    ASSERT_GT(end, a.t0);
    for (int k = 0; k < 20; ++k) {
      DiscMotion s = a;
      const double shift = (end - a.t0) * k / 20.0;
      s.t0 += shift;
      s.t1 += shift;
      EXPECT_TRUE(collide(s, b)) << it << " " << k;
    }
    DiscMotion e = a;
    e.t1 += end - e.t0;
    e.t0 = end;
    EXPECT_FALSE(collide(e, b));
  }
  EXPECT_GT(checked, 20);
}
