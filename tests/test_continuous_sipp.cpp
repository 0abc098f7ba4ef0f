#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/disc_motion.hpp>
#include <mapf/continuous/sipp.hpp>
#include <mapf/model/problem.hpp>

using namespace mapf;

namespace {

// A line 0 - 1 - 2 (unit edges, both ways) and an isolated vertex 3.
Problem lineProblem() {
  auto g = std::make_shared<Graph>(2);
  for (int x = 0; x < 3; ++x) g->addVertex({double(x), 0, 0});
  g->addVertex({10, 10, 0});
  for (int x = 0; x < 2; ++x) {
    g->addEdge(x, x + 1);
    g->addEdge(x + 1, x);
  }
  return makeGraphProblem(g, {Agent{0, 2, 0.25, 1}});
}

struct Fixture {
  Problem p = lineProblem();
  AgentGraph ag{p, 0.25};
  Sipp sipp{ag};
  SippResult run(VertexId s, VertexId goal, const AgentConstraints& c, double speed = 1) {
    return sipp.plan(s, goal, speed, ag.distancesTo(goal), c, Deadline::never());
  }
};

}  // namespace

TEST(ContinuousSipp, ShortestPathWithoutConstraints) {
  Fixture f;
  SippResult r = f.run(0, 2, {});
  ASSERT_EQ(r.status, SippResult::Status::Found);
  EXPECT_DOUBLE_EQ(r.cost, 2);
  ASSERT_EQ(r.path.size(), 3u);
  EXPECT_EQ(r.path[2].v, 2);
  // Speed 2 halves the time.
  EXPECT_DOUBLE_EQ(f.run(0, 2, {}, 2).cost, 1);
}

TEST(ContinuousSipp, MoveConstraintDelaysDeparture) {
  Fixture f;
  AgentConstraints c;
  c.moves.push_back({0, 1, 0, 1.5});
  SippResult r = f.run(0, 2, c);
  ASSERT_EQ(r.status, SippResult::Status::Found);
  EXPECT_DOUBLE_EQ(r.cost, 3.5);
  ASSERT_EQ(r.path.size(), 4u);  // wait at 0 as two waypoints
  EXPECT_EQ(r.path[0].v, 0);
  EXPECT_EQ(r.path[1].v, 0);
  EXPECT_DOUBLE_EQ(r.path[1].t, 1.5);
}

TEST(ContinuousSipp, VertexConstraintIsOpenInterval) {
  Fixture f;
  AgentConstraints c;
  c.vertices.push_back({1, 0.5, 2});  // may not be at 1 during (0.5, 2): arrive at 2 exactly
  SippResult r = f.run(0, 2, c);
  ASSERT_EQ(r.status, SippResult::Status::Found);
  EXPECT_DOUBLE_EQ(r.cost, 3);
  // Leaving exactly at the start of a forbidden interval is allowed: (1, 2) at vertex 1
  // forbids nothing of a path that passes vertex 1 at t = 1.
  AgentConstraints d;
  d.vertices.push_back({1, 1, 2});
  EXPECT_DOUBLE_EQ(f.run(0, 2, d).cost, 2);
}

TEST(ContinuousSipp, GoalNeedsUnboundedSafeInterval) {
  Fixture f;
  AgentConstraints c;
  c.vertices.push_back({2, 5, 6});  // the goal is occupied later on: arrive at 6 or after
  SippResult r = f.run(0, 2, c);
  ASSERT_EQ(r.status, SippResult::Status::Found);
  EXPECT_DOUBLE_EQ(r.cost, 6);
  for (const Waypoint& w : r.path) EXPECT_FALSE(w.v == 2 && w.t > 5 && w.t < 6);
}

TEST(ContinuousSipp, LandmarkForcesMoveInWindow) {
  Fixture f;
  AgentConstraints c;
  c.landmarks.push_back({1, 2, 3, 4});  // must start 1 -> 2 in [3, 4)
  SippResult r = f.run(0, 2, c);
  ASSERT_EQ(r.status, SippResult::Status::Found);
  EXPECT_DOUBLE_EQ(r.cost, 4);
  // A landmark that is also negatively constrained up to 3.5 starts at 3.5.
  c.moves.push_back({1, 2, 0, 3.5});
  EXPECT_DOUBLE_EQ(f.run(0, 2, c).cost, 4.5);
  // Two landmarks in time order: go 0 -> 1 in [0, 1), back 1 -> 0 in [2, 3), then to 2.
  AgentConstraints two;
  two.landmarks.push_back({1, 0, 2, 3});
  two.landmarks.push_back({0, 1, 0, 1});
  SippResult t = f.run(0, 2, two);
  ASSERT_EQ(t.status, SippResult::Status::Found);
  EXPECT_DOUBLE_EQ(t.cost, 5);
}

TEST(ContinuousSipp, NoPathAndTimeout) {
  Fixture f;
  EXPECT_EQ(f.run(0, 3, {}).status, SippResult::Status::NoPath);
  AgentConstraints never;
  never.moves.push_back({1, 2, 0, kInf});
  EXPECT_EQ(f.run(0, 2, never).status, SippResult::Status::NoPath);
  SippResult r = f.sipp.plan(0, 2, 1, f.ag.distancesTo(2), {}, Deadline::in(1e-12));
  EXPECT_EQ(r.status, SippResult::Status::Timeout);
}

TEST(ContinuousAgentGraph, GridRadiusFilter) {
  // 3x3 grid with the centre blocked.
  GridMap m(3, 3);
  m.setBlocked(1, 1, true);
  auto grid = std::make_shared<const Grid>(m, 8);
  Problem p = makeGridProblem(grid, {});
  AgentGraph small(p, 0.3), big(p, 0.6);
  const VertexId corner = grid->vertexAt(0, 0), side = grid->vertexAt(1, 0);
  EXPECT_TRUE(small.usable(corner));
  EXPECT_TRUE(small.usable(side));
  // Radius 0.6 at (1, 0) reaches 0.1 into the blocked centre square (distance 0.5).
  EXPECT_FALSE(big.usable(side));
  // Corner (0, 0): distance to the centre square is sqrt(0.5) > 0.6, but the border is a wall.
  EXPECT_FALSE(big.usable(corner));
  // Radius 0.5 exactly touches: allowed.
  AgentGraph half(p, 0.5);
  EXPECT_TRUE(half.usable(side));
  EXPECT_EQ(half.end(side) - half.begin(side), 2);  // (0,0) and (2,0); diagonals cut the block
  // Every edge of the radius-0.3 graph keeps the swept disc clear of the centre square.
  EXPECT_TRUE(sweptDiscClear(m, {0, 0}, {1, 0}, 0.3));
  EXPECT_FALSE(sweptDiscClear(m, {0, 1}, {1, 0}, 0.3));
}
