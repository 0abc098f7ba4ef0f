// The pieces of sipp-pp's reservations: the closed-form unsafe start interval of a disc move
// (disc_motion.hpp's unsafeStarts) against sampling and against the bisection CCBS uses; the
// points' headway form; the reservation table's filing (every segment that could touch an
// element is under it); interval merging; lazy goal distances against the full Dijkstra.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "io_test_util.hpp"
#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/disc_motion.hpp>
#include <mapf/continuous/goal_distances.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/point_headway.hpp>
#include <mapf/continuous/reservation_table.hpp>
#include <mapf/continuous/reserved_intervals.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/model/point_agents.hpp>

using namespace mapf;

namespace {

DiscMotion shiftedTo(DiscMotion m, double start) {
  const double d = m.t1 - m.t0;
  m.t0 = start;
  m.t1 = start + d;
  return m;
}

// Random moves among the points of a 3 x 3 lattice and its diagonals' midpoints (so that
// paths cross, meet head-on and follow each other), and waits; durations from 0.3 to 3.
struct RandomMotions {
  std::mt19937 rng{7};
  Vector3 point() {
    std::uniform_int_distribution<int> c(0, 4);
    return {0.5 * c(rng), 0.5 * c(rng), 0};
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  DiscMotion move(double radius) {
    Vector3 a = point(), b = point();
    while (a.x == b.x && a.y == b.y) b = point();
    return DiscMotion::move(a, b, 0, uniform(0.3, 3), radius);
  }
  DiscMotion any(double radius) {
    if (uniform(0, 1) < 0.3) {
      const double t0 = uniform(-2, 4);
      return DiscMotion::wait(point(), t0, uniform(0, 1) < 0.3 ? kInf : t0 + uniform(0.1, 3), radius);
    }
    return shiftedTo(move(radius), uniform(-2, 4));
  }
};

}  // namespace

TEST(ContinuousReservations, DiscUnsafeStartsMatchSampling) {
  RandomMotions gen;
  int colliding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const DiscMotion a = gen.move(gen.uniform(0.05, 0.5));
    const DiscMotion b = gen.any(gen.uniform(0.05, 0.5));
    const TimeInterval u = unsafeStarts(a, b);
    // Every start away from the interval's ends collides exactly when it lies inside.
    for (double s = -8; s <= 10; s += 0.01) {
      if (!u.empty() && (std::fabs(s - u.lo) < 1e-6 || std::fabs(s - u.hi) < 1e-6)) continue;
      const bool inside = !u.empty() && u.lo < s && s < u.hi;
      ASSERT_EQ(collide(shiftedTo(a, s), b), inside)
          << "trial " << trial << " start " << s << " interval (" << u.lo << ", " << u.hi << ")";
    }
    if (!u.empty()) {
      ++colliding;
      // Its end is where CCBS's bisection, started inside, ends (b waiting: closed form).
      const double mid = u.hi < kInf ? 0.5 * (std::max(u.lo, -1e6) + u.hi) : u.lo + 1;
      const double end = unsafeIntervalEnd(shiftedTo(a, mid), b, 0);
      if (u.hi == kInf) {
        EXPECT_EQ(end, kInf) << "trial " << trial;
      } else {
        EXPECT_NEAR(end, u.hi, 1e-7) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(colliding, 300);  // the sample exercises collisions, not only misses
}

TEST(ContinuousReservations, PointUnsafeStartsKeepTheHeadway) {
  RandomMotions gen;
  const DiscPairGeometry points({0, 0}, kPointHeadway);
  int colliding = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const DiscMotion a = gen.move(0), b = gen.any(0);
    const TimeInterval u = points.unsafeStarts(0, a, 1, b);
    for (double s = -8; s <= 10; s += 0.01) {
      if (!u.empty() && (std::fabs(s - u.lo) < 1e-6 || std::fabs(s - u.hi) < 1e-6)) continue;
      const bool inside = !u.empty() && u.lo < s && s < u.hi;
      ASSERT_EQ(headwayGaps(shiftedTo(a, s), b).collide(kPointHeadway), inside)
          << "trial " << trial << " start " << s;
    }
    colliding += u.empty() ? 0 : 1;
  }
  EXPECT_GT(colliding, 200);
}

TEST(ContinuousReservations, MergingJoinsOverlappingAndTouchingIntervals) {
  std::vector<TimeInterval> ivs{{5, 6}, {1, 2}, {2, 3}, {7, 7}, {2.5, 4}, {8, kInf}, {9, 10}};
  mergeIntervals(ivs);
  ASSERT_EQ(ivs.size(), 3u);  // (1, 4), (5, 6), (8, inf); the empty (7, 7) is dropped
  EXPECT_EQ(ivs[0].lo, 1);
  EXPECT_EQ(ivs[0].hi, 4);
  EXPECT_EQ(ivs[1].lo, 5);
  EXPECT_EQ(ivs[2].hi, kInf);
}

TEST(ContinuousReservations, TheTableFilesEverySegmentNearAnElement) {
  // A 16-neighbour grid with blocked cells, random segments along its edges and waits; an
  // element must list every segment within the agents' reaches (brute force).
  GridMap m(12, 9);
  std::mt19937 rng(3);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 12; ++x) m.setBlocked(x, y, rng() % 7 == 0);
  auto grid = std::make_shared<const Grid>(m, 16);
  const Graph& g = grid->graph();
  const std::vector<double> reach{0.2, 0.45, 0};
  ReservationTable table(g, reach);
  auto pos = [&](VertexId v) { return Vector3{g.position(v).x, g.position(v).y, 0}; };
  std::vector<std::pair<int, TimedPath>> paths;
  for (int agent = 0; agent < 3; ++agent) {
    TimedPath path;
    VertexId v = 0;
    while (g.neighbors(v).empty()) ++v;
    path.push_back({0, v});
    for (int k = 0; k < 30; ++k) {
      const auto& out = g.neighbors(v);
      const Edge& e = out[rng() % out.size()];
      if (rng() % 4 == 0) path.push_back({path.back().t + 0.5, v});
      path.push_back({path.back().t + e.weight, e.to});
      v = e.to;
    }
    table.reserve(agent, path);
    paths.push_back({agent, path});
  }
  // Brute force: segments of a path (its last waypoint rests forever).
  auto near = [&](Vector3 p0, Vector3 p1, Vector3 q0, Vector3 q1, double range) {
    if (std::min(p0.x, p1.x) - std::max(q0.x, q1.x) > range ||
        std::min(q0.x, q1.x) - std::max(p0.x, p1.x) > range ||
        std::min(p0.y, p1.y) - std::max(q0.y, q1.y) > range ||
        std::min(q0.y, q1.y) - std::max(p0.y, p1.y) > range)
      return false;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j) {
        const double s = i / 200.0, t = j / 200.0;
        const double dx = p0.x + s * (p1.x - p0.x) - q0.x - t * (q1.x - q0.x);
        const double dy = p0.y + s * (p1.y - p0.y) - q0.y - t * (q1.y - q0.y);
        if (dx * dx + dy * dy < range * range) return true;
      }
    return false;
  };
  int filed = 0;
  for (int id = 0; id < table.numSegments(); ++id) {
    const ReservedSegment& s = table.segment(id);
    const double range = reach[s.agent] + 0.45 - 0.01;  // within, not at the edge of the range
    for (VertexId v = 0; v < g.numVertices(); ++v) {
      const auto& list = table.nearVertex(v);
      const bool listed = std::find(list.begin(), list.end(), id) != list.end();
      if (near(s.motion.from, s.motion.to, pos(v), pos(v), range)) {
        EXPECT_TRUE(listed) << id << " " << v;
      }
      filed += listed ? 1 : 0;
    }
    for (VertexId u = 0; u < g.numVertices(); ++u)
      for (const Edge& e : g.neighbors(u)) {
        const int edge = table.edgeOf(u, e.to);
        ASSERT_GE(edge, 0);
        EXPECT_EQ(table.edgeOf(e.to, u), edge);
        const auto& list = table.nearEdge(edge);
        if (near(s.motion.from, s.motion.to, pos(u), pos(e.to), range)) {
          EXPECT_TRUE(std::find(list.begin(), list.end(), id) != list.end()) << id << " " << u;
        }
      }
  }
  EXPECT_GT(filed, 0);
  EXPECT_EQ(table.edgeOf(0, 0), -1);
  table.clear();
  EXPECT_EQ(table.numSegments(), 0);
  EXPECT_TRUE(table.nearVertex(0).empty());
}

TEST(ContinuousReservations, AnAgentRestingForeverClosesTheVertex) {
  // One reserved path that ends at vertex 1 at t = 2: a disc of radius 0.3 may be at vertex 1
  // only until the resting one comes within 0.6 (t = 1.4, on its way from vertex 0), and never
  // after; a move 2 -> 1 may never start late enough.
  auto g = std::make_shared<Graph>(2);
  for (int x = 0; x < 3; ++x) g->addVertex({double(x), 0, 0});
  for (int x = 0; x < 2; ++x) {
    g->addEdge(x, x + 1);
    g->addEdge(x + 1, x);
  }
  const Problem p = makeGraphProblem(g, {Agent{0, 1, 0.3, 1}, Agent{2, 1, 0.3, 1}});
  ReservationTable table(*g, {0.3, 0.3});
  table.reserve(0, TimedPath{{0, 0}, {1, 0}, {2, 1}});
  const AgentGraph graph(p, 0.3);
  const DiscPairGeometry discs({0.3, 0.3});
  ReservedIntervals iv(table, *g, graph, discs, 1);
  iv.setAgent(1);
  int count = 0;
  const SafeInterval* safe = iv.safeIntervals(1, count);
  ASSERT_EQ(count, 1);
  EXPECT_EQ(safe[0].lo, 0);
  EXPECT_NEAR(safe[0].hi, 1.4, 1e-9);
  // Vertex 2 is 1 away from the resting disc: always safe.
  safe = iv.safeIntervals(2, count);
  ASSERT_EQ(count, 1);
  EXPECT_EQ(safe[0].hi, kInf);
  int e21 = -1;
  for (int e = graph.begin(2); e < graph.end(2); ++e)
    if (graph.to(e) == 1) e21 = e;
  ASSERT_GE(e21, 0);
  EXPECT_EQ(iv.earliestDeparture(2, e21, 0), 0);  // arrives at 1 at t = 1: still clear
  EXPECT_EQ(iv.earliestDeparture(2, e21, 5), kInf);
  // A later reservation is taken into account by the same cache: a disc at vertex 2 from
  // t = 0 on leaves only the instant t = 0 there.
  table.reserve(1, TimedPath{{0, 2}, {10, 2}});
  safe = iv.safeIntervals(2, count);
  ASSERT_EQ(count, 1);
  EXPECT_EQ(safe[0].lo, 0);
  EXPECT_EQ(safe[0].hi, 0);
}

TEST(ContinuousReservations, LazyGoalDistancesAreExact) {
  const Problem grid = loadGridProblem(mapf::testing::benchmarkData("movingai/maps/den520d.map"),
                                       mapf::testing::benchmarkData("movingai/scen-random/den520d-random-1.scen"),
                                       20, 8);
  const Problem roadmap = loadRoadmapProblem(
      mapf::testing::benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
      mapf::testing::benchmarkData("ccbs/Instances/roadmaps/sparse/1_task.xml"), 20);
  // The same roadmap with edges that weigh less than their length (down to a third): the
  // heuristic must shrink with them to stay consistent.
  auto cheap = std::make_shared<Graph>(2);
  std::mt19937 rng(5);
  for (VertexId v = 0; v < roadmap.g().numVertices(); ++v) cheap->addVertex(roadmap.g().position(v));
  for (VertexId v = 0; v < roadmap.g().numVertices(); ++v)
    for (const Edge& e : roadmap.g().neighbors(v))
      cheap->addEdge(v, e.to, e.weight * (v < e.to ? 1.0 : 1.0 / (1 + rng() % 3)));
  const Problem weighted = makeGraphProblem(cheap, roadmap.agents);
  for (const Problem* p : {&grid, &roadmap, &weighted}) {
    const AgentGraph graph(*p, std::sqrt(2.0) / 4);
    GoalDistances lazy(p->g(), graph);
    for (const Agent& a : p->agents) {
      const std::vector<double> full = graph.distancesTo(a.goal);
      lazy.reset(a.goal, a.start);
      EXPECT_DOUBLE_EQ(lazy(a.start), full[a.start]);
      for (int k = 0; k < 200; ++k) {
        const VertexId v = static_cast<VertexId>(rng() % graph.numVertices());
        if (full[v] == kInf) {
          EXPECT_EQ(lazy(v), kInf) << v;
        } else {
          EXPECT_NEAR(lazy(v), full[v], 1e-9 * std::max(1.0, full[v])) << v;
        }
      }
    }
  }
}
