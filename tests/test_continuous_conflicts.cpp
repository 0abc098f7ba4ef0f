#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <mapf/continuous/conflicts.hpp>

using namespace mapf;

namespace {
double dist(Vector3 a, Vector3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// A random graph of `vertices` points and a conflict whose first segment is agent 0's move
// 0 -> 1; the caller sets agent 1's segment (c.sj). tj is drawn for it.
struct RandomCase {
  Graph g{2};
  double ri = 0, rj = 0, tj = 0;
  MotionConflict c;
};
RandomCase randomCase(std::mt19937& rng, int vertices) {
  std::uniform_real_distribution<double> U(0, 3), T(0, 2);
  RandomCase r;
  for (int k = 0; k < vertices; ++k) r.g.addVertex({U(rng), U(rng), 0});
  r.ri = 0.2 + U(rng) / 6;
  r.rj = 0.2 + U(rng) / 6;
  r.c.i = 0;
  r.c.j = 1;
  const double ti = T(rng);
  r.tj = T(rng);
  r.c.si = {0, 1, ti, ti + r.g.distance(0, 1)};
  return r;
}
}  // namespace

TEST(ContinuousConflicts, FirstConflictHeadOnOnALine) {
  Graph g(2);
  for (int x = 0; x < 5; ++x) g.addVertex({double(x), 0, 0});
  // Agent 0 goes 0 -> 4 and agent 1 4 -> 0, unit speed; radii 0.25 each: they meet at x = 2.
  TimedPath a, b;
  for (int x = 0; x < 5; ++x) a.push_back({double(x), x}), b.push_back({double(x), 4 - x});
  auto c = firstConflict(0, a, 0.25, 1, b, 0.25, g);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->time, 1.75, 1e-9);  // |4 - 2t| < 0.5
  EXPECT_EQ(c->si.from, 1);
  EXPECT_EQ(c->si.to, 2);
  EXPECT_EQ(c->sj.from, 3);
  EXPECT_EQ(c->sj.to, 2);
  // A path that waits at its end for good is met by the other agent's final approach.
  TimedPath stay{{0, 2}};
  auto w = firstConflict(0, a, 0.25, 1, stay, 0.25, g);
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(w->time, 1.5, 1e-9);
  EXPECT_FALSE(w->sj.isMove());
  EXPECT_EQ(w->sj.t1, kInf);
  // Far apart: none.
  TimedPath far{{0, 4}};
  TimedPath near{{0, 0}, {1, 1}};
  EXPECT_FALSE(firstConflict(0, near, 0.25, 1, far, 0.25, g).has_value());
}

TEST(ContinuousConflicts, SplitsAreInsideTheCollisionSet) {
  // Random graphs of 6 points; any violation of both constraints of a split must collide.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> T(0, 2);
  int moveMove = 0, moveWait = 0;
  for (int it = 0; it < 500; ++it) {
    RandomCase rc = randomCase(rng, 4);
    const Graph& g = rc.g;
    const double ri = rc.ri, rj = rc.rj, tj = rc.tj;
    MotionConflict& c = rc.c;
    const bool wait = it % 2 == 1;
    c.sj = wait ? TimedSegment{2, 2, tj, it % 4 == 1 ? kInf : tj + T(rng)}
                : TimedSegment{2, 3, tj, tj + g.distance(2, 3)};
    if (!collide(segmentMotion(c.si, g, ri), segmentMotion(c.sj, g, rj))) continue;
    const ConflictSplit s = splitConflict(c, ri, rj, g, 0);
    ASSERT_TRUE(s.ok);
    ASSERT_TRUE(s.ci.isMove);
    EXPECT_GT(s.ci.move.t2, s.ci.move.t1);
    for (int k = 0; k < 12; ++k) {
      const double si = s.ci.move.t1 + (s.ci.move.t2 - s.ci.move.t1) * k / 12.0;
      const DiscMotion mi = DiscMotion::move({g.position(0).x, g.position(0).y},
                                             {g.position(1).x, g.position(1).y}, si,
                                             g.distance(0, 1), ri);
      if (!wait) {
        ++moveMove;
        ASSERT_TRUE(s.cj.isMove);
        const double sj = s.cj.move.t1 + (s.cj.move.t2 - s.cj.move.t1) * (11 - k) / 12.0;
        TimedSegment shifted = c.sj;
        shifted.t1 += sj - shifted.t0;
        shifted.t0 = sj;
        EXPECT_TRUE(collide(mi, segmentMotion(shifted, g, rj))) << it;
      } else {
        ++moveWait;
        ASSERT_FALSE(s.cj.isMove);
        EXPECT_EQ(s.cj.vertex.v, 2);
        // Any presence at vertex 2 during (t1, t2) overlaps the mover at that time.
        for (int q = 1; q < 8; ++q) {
          const double tau = s.cj.vertex.t1 + (s.cj.vertex.t2 - s.cj.vertex.t1) * q / 8.0;
          ASSERT_GE(tau, mi.t0);
          ASSERT_LE(tau, mi.t1);
          EXPECT_LT(dist(mi.positionAt(tau), {g.position(2).x, g.position(2).y}), ri + rj) << it;
        }
      }
    }
  }
  EXPECT_GT(moveMove, 50);
  EXPECT_GT(moveWait, 50);
}

TEST(ContinuousConflicts, FullDelaySplitIsInsideTheCollisionSetUpToTheSliver) {
  // Random move vs finite wait conflicts: the mover's window runs until the waiter has gone,
  // and a mover starting in it (less than kSliverTime before its end) collides with any
  // presence of the waiter at its vertex during the vacate window. The conflict's own plan
  // violates both constraints.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> T(0, 2);
  int checked = 0;
  for (int it = 0; it < 800; ++it) {
    RandomCase rc = randomCase(rng, 3);
    const Graph& g = rc.g;
    const double ri = rc.ri, rj = rc.rj, tj = rc.tj;
    MotionConflict& c = rc.c;
    const double ti = c.si.t0;
    c.sj = {2, 2, tj, tj + T(rng)};
    if (!collide(segmentMotion(c.si, g, ri), segmentMotion(c.sj, g, rj))) continue;
    const ConflictSplit s = fullDelaySplit(c, ri, rj, g);
    if (!s.ok) continue;  // a sliver window: splitConflict's rule applies
    ++checked;
    ASSERT_TRUE(s.ci.isMove);
    ASSERT_FALSE(s.cj.isMove);
    EXPECT_EQ(s.ci.move.t1, ti);  // the current start is forbidden
    EXPECT_EQ(s.cj.vertex.v, 2);
    EXPECT_LT(s.cj.vertex.t1, c.sj.t1);  // the current wait meets the vacate window
    EXPECT_GT(s.cj.vertex.t2, c.sj.t0);
    // When the waiter leaves before the mover's disc has passed, the mover waits until it
    // has left: started at the window's end it overlaps the waiter's vertex only afterwards.
    const DiscMotion late = DiscMotion::move({g.position(0).x, g.position(0).y},
                                             {g.position(1).x, g.position(1).y}, s.ci.move.t2,
                                             g.distance(0, 1), ri);
    const TimeInterval first = presenceOverlap(segmentMotion(c.si, g, ri),
                                               {g.position(2).x, g.position(2).y}, rj);
    if (c.sj.t1 <= first.hi) {
      const TimeInterval after = collisionInterval(late, segmentMotion(c.sj, g, rj));
      EXPECT_TRUE(after.empty() || after.hi - after.lo < 1e-9) << it;
    }
    for (int k = 0; k < 12; ++k) {
      const double end = s.ci.move.t2 - 2 * kSliverTime;
      const double si = s.ci.move.t1 + (end - s.ci.move.t1) * k / 11.0;
      const DiscMotion mi = DiscMotion::move({g.position(0).x, g.position(0).y},
                                             {g.position(1).x, g.position(1).y}, si,
                                             g.distance(0, 1), ri);
      for (int q = 1; q < 8; ++q) {
        const double tau = s.cj.vertex.t1 + (s.cj.vertex.t2 - s.cj.vertex.t1) * q / 8.0;
        EXPECT_LT(dist(mi.positionAt(tau), {g.position(2).x, g.position(2).y}), ri + rj) << it;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(ContinuousConflicts, RespectsReadsWaitsPassesAndTheFinalStay) {
  // 0 -> 1 at t = 1, waits at 1 until 3, then 2 at t = 4 (and stays there for good).
  const TimedPath p{{0, 0}, {1, 1}, {3, 1}, {4, 2}};
  EXPECT_FALSE(respects(p, {1, 2, 2.5}));   // inside the wait
  EXPECT_TRUE(respects(p, {1, 3, 5}));      // leaving exactly at t1 is allowed
  EXPECT_TRUE(respects(p, {1, 0, 1}));      // arriving exactly at t2 is allowed
  EXPECT_FALSE(respects(p, {1, 0.5, 1.5})); // arrives inside
  EXPECT_FALSE(respects(p, {2, 10, 11}));   // the final stay lasts forever
  EXPECT_TRUE(respects(p, {2, 0, 4}));
  const TimedPath pass{{0, 0}, {1, 1}, {2, 2}};
  EXPECT_FALSE(respects(pass, {1, 0.5, 1.5}));  // passing through at t = 1
  EXPECT_TRUE(respects(pass, {1, 1.5, 2}));
}

namespace {
// A line u - v with a far point beyond each end, so that an agent can leave the edge at
// full speed in the direction that separates fastest.
struct SwapLine {
  Graph g{2};
  VertexId u, v, beyondV, beyondU;
  SwapLine(Vector3 a, Vector3 b) {
    const double L = dist(a, b);
    const Vector3 d{(b.x - a.x) / L, (b.y - a.y) / L, 0};
    u = g.addVertex({a.x, a.y, 0});
    v = g.addVertex({b.x, b.y, 0});
    beyondV = g.addVertex({b.x + 5 * d.x, b.y + 5 * d.y, 0});
    beyondU = g.addVertex({a.x - 5 * d.x, a.y - 5 * d.y, 0});
  }
};
}  // namespace

TEST(ContinuousConflicts, SwapSplitIsInsideTheCollisionSet) {
  // Mover i on u -> v against j waiting at v and leaving back to u. For starts X in i's
  // window and Y in j's, the two collide even when each goes on away from the other at full
  // speed after its move (and waits before it at its start vertex).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 4), S(0.5, 2), T(0, 3);
  int checked = 0;
  for (int it = 0; it < 300; ++it) {
    SwapLine line({U(rng), U(rng), 0}, {U(rng) + 4, U(rng), 0});
    const Graph& g = line.g;
    const double ri = 0.2 + U(rng) / 10, rj = 0.2 + U(rng) / 10, vi = S(rng), vj = S(rng);
    const double L = g.distance(line.u, line.v), Di = L / vi, Dj = L / vj;
    const double X0 = T(rng), arrive = X0 + Di, Y0 = arrive - T(rng) / 2;
    if (!(Y0 > 0)) continue;
    const TimedPath pi{{0, line.u}, {X0, line.u}, {arrive, line.v}, {arrive + 5 / vi, line.beyondV}};
    const TimedPath pj{{0, line.v}, {Y0, line.v}, {Y0 + Dj, line.u}, {Y0 + Dj + 5 / vj, line.beyondU}};
    auto c = firstConflict(0, pi, ri, 1, pj, rj, g);
    ASSERT_TRUE(c.has_value()) << it;
    DiscPairGeometry geo({ri, rj});
    const ConflictSplit s = swapSplit(*c, pi, pj, g, geo);
    if (!s.ok) continue;  // the first conflict is another kind
    ++checked;
    ASSERT_TRUE(s.swap && s.ci.isMove && s.cj.isMove);
    EXPECT_EQ(s.ci.move.from, line.u);
    EXPECT_EQ(s.cj.move.from, line.v);
    EXPECT_EQ(s.ci.move.t1, X0);
    EXPECT_EQ(s.cj.move.t1, Y0);
    for (int a = 0; a < 7; ++a)
      for (int b = 0; b < 7; ++b) {
        const double X = s.ci.move.t1 + (s.ci.move.t2 - s.ci.move.t1 - 1e-7) * a / 6.0;
        const double Y = s.cj.move.t1 + (s.cj.move.t2 - s.cj.move.t1 - 1e-7) * b / 6.0;
        const TimedPath qi{{0, line.u}, {X, line.u}, {X + Di, line.v}, {X + Di + 5 / vi, line.beyondV}};
        const TimedPath qj{{0, line.v}, {Y, line.v}, {Y + Dj, line.u}, {Y + Dj + 5 / vj, line.beyondU}};
        EXPECT_TRUE(firstConflict(0, qi, ri, 1, qj, rj, g).has_value()) << it << " " << a << " " << b;
      }
  }
  EXPECT_GT(checked, 50);
}

TEST(ContinuousConflicts, MoveWaitSplitCountsTheMoverLingeringAtTheVertex) {
  // The mover ends its move at the waiter's vertex: the vacate window runs past its arrival
  // by R / speed, and any presence of the waiter there collides even with a mover that
  // leaves again at full speed.
  SwapLine line({0, 0, 0}, {3, 0, 0});
  const Graph& g = line.g;
  const double r = 0.3, speed = 1.5, D = 3 / speed;
  MotionConflict c;
  c.i = 0;
  c.j = 1;
  c.si = {line.u, line.v, 1, 1 + D};
  c.sj = {line.v, line.v, 0, 10};  // waits at v until 10
  const DiscPairGeometry geo({r, r});
  EXPECT_NEAR(splitConflict(c, g, geo, 0, 0.5, false, false).cj.vertex.t2, 1 + D, 1e-9);
  const ConflictSplit s = splitConflict(c, g, geo, 0, 0.5, false, true);
  ASSERT_TRUE(s.ok);
  ASSERT_FALSE(s.cj.isMove);
  EXPECT_NEAR(s.cj.vertex.t2, 1 + D + 2 * r / speed, 1e-9);
  for (int q = 1; q < 10; ++q) {
    const double t = s.cj.vertex.t1 + (s.cj.vertex.t2 - s.cj.vertex.t1) * q / 10.0;
    // The mover starts as early or as late as its constraint allows, and leaves v again
    // towards beyondV at once; its distance to v at time t:
    for (double start : {s.ci.move.t1, s.ci.move.t2 - 1e-9}) {
      const double at = t <= start + D ? (start + D - t) * speed : (t - start - D) * speed;
      EXPECT_LT(at, 2 * r) << q << " " << start;
    }
  }
}
