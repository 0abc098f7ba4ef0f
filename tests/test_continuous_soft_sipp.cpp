// Soft SIPP (lib/continuous/soft_sipp.hpp), the low level of sipp-lns's repair: timelines of
// collision counts; a path around every reservation whenever SIPP finds one (the same arrival
// time); the fewest collisions before the earliest arrival on a hand-checked roadmap; the
// counts it reports against the validator's pairwise rule (paths_collide.hpp), which that
// rule's own test checks against the validator.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <vector>

#include "fleet_problems.hpp"
#include "io_test_util.hpp"
#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/conflicts.hpp>
#include <mapf/continuous/goal_distances.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/paths_collide.hpp>
#include <mapf/continuous/reservation_table.hpp>
#include <mapf/continuous/reserved_intervals.hpp>
#include <mapf/continuous/sipp.hpp>
#include <mapf/continuous/soft_sipp.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/validate/continuous_validator.hpp>

using namespace mapf;
using mapf::testing::roadmap;

namespace {

// The agents (other than `a`) whose paths collide with path p of agent a (the validator's rule).
std::set<int> collidingAgents(const Problem& p, const PairGeometry& geo, int a, const TimedPath& path,
                              const std::vector<TimedPath>& paths) {
  std::set<int> agents;
  for (int b = 0; b < static_cast<int>(paths.size()); ++b)
    if (b != a && !paths[b].empty() && pathsCollide(p, geo, a, path, b, paths[b]))
      agents.insert(b);
  return agents;
}

// Each step of the path is a wait or a move along an edge at the agent's speed.
void expectWellFormed(const Problem& p, const Agent& ag, const TimedPath& path) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front().v, ag.start);
  EXPECT_EQ(path.front().t, 0);
  EXPECT_EQ(path.back().v, ag.goal);
  for (size_t k = 1; k < path.size(); ++k) {
    EXPECT_GE(path[k].t, path[k - 1].t);
    if (path[k].v == path[k - 1].v) continue;
    double weight = kInf;
    for (const Edge& e : p.g().neighbors(path[k - 1].v))
      if (e.to == path[k].v) weight = std::min(weight, e.weight);
    ASSERT_LT(weight, kInf) << "no edge " << path[k - 1].v << " -> " << path[k].v;
    EXPECT_NEAR(path[k].t - path[k - 1].t, weight / ag.speed, 1e-9);
  }
}


}  // namespace

TEST(ContinuousSoftSipp, TimelinesCountEachAgentOncePerPiece) {
  // Agent 1's two overlapping intervals are one; agent 3 stays forever from t = 6.
  const CollisionTimeline t = collisionTimeline(
      {{1, {1, 3}}, {2, {3, 5}}, {1, {2, 4}}, {3, {6, kInf}}, {2, {-4, -1}}}, 0);
  const std::vector<double> start{0, 1, 3, 4, 5, 6};
  const std::vector<int> count{0, 1, 2, 1, 0, 1};
  EXPECT_EQ(t.start, start);
  EXPECT_EQ(t.count, count);
  EXPECT_EQ(t.end(5), kInf);
  // Touching intervals of two agents: the count drops and rises at one instant (one piece
  // each side); from -inf, as for a move's start times.
  const CollisionTimeline u = collisionTimeline({{4, {2, 3}}, {5, {3, 7}}}, -kInf);
  EXPECT_EQ(u.start, (std::vector<double>{-kInf, 2, 7}));
  EXPECT_EQ(u.count, (std::vector<int>{0, 1, 0}));
}

TEST(ContinuousSoftSipp, AroundEveryReservationWheneverSippIsAndFewestOtherwise) {
  // The sparse Continuous-CBS roadmap, 60 large discs planned one after another in the given
  // order, each against those before it: where SIPP finds a path soft SIPP finds one without
  // collisions arriving as early; where SIPP finds none (this order fails for several agents)
  // soft SIPP's path collides, and its count covers every agent the exact check finds.
  Problem p = loadRoadmapProblem(mapf::testing::benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"),
                                 mapf::testing::benchmarkData("ccbs/Instances/roadmaps/sparse/1_task.xml"),
                                 60);
  const double r = std::sqrt(2.0) / 4;
  for (Agent& a : p.agents) a.radius = r;
  const AgentGraph graph(p, r);
  const DiscPairGeometry discs(std::vector<double>(p.numAgents(), r));
  ReservationTable table(p.g(), std::vector<double>(p.numAgents(), r));
  Sipp sipp(graph);
  SoftSipp soft(table, p.g(), graph, discs);
  GoalDistances dist(p.g(), graph);
  std::vector<TimedPath> paths(p.numAgents());
  int blocked = 0;
  for (int a = 0; a < p.numAgents(); ++a) {
    SCOPED_TRACE("agent " + std::to_string(a));
    const Agent& ag = p.agents[a];
    ReservedIntervals hard(table, p.g(), graph, discs, ag.speed);
    hard.setAgent(a);
    dist.reset(ag.goal, ag.start);
    const SippResult h = sipp.plan(ag.start, ag.goal, ag.speed, dist, hard, Deadline::never());
    dist.reset(ag.goal, ag.start);
    const SoftSippResult s = soft.plan(a, ag.start, ag.goal, ag.speed, dist, Deadline::never());
    ASSERT_EQ(s.status, SippResult::Status::Found);
    expectWellFormed(p, ag, s.path);
    const std::set<int> met = collidingAgents(p, discs, a, s.path, paths);
    if (h.status == SippResult::Status::Found) {
      EXPECT_EQ(s.collisions, 0);
      EXPECT_TRUE(met.empty());
      EXPECT_NEAR(s.path.back().t, h.path.back().t, 1e-9);
    } else {
      ASSERT_EQ(h.status, SippResult::Status::NoPath);
      ++blocked;
      EXPECT_GT(s.collisions, 0);
      EXPECT_FALSE(met.empty());
      EXPECT_GE(s.collisions, static_cast<long long>(met.size()));
    }
    paths[a] = h.status == SippResult::Status::Found ? h.path : s.path;
    table.reserve(a, paths[a]);
  }
  EXPECT_GT(blocked, 0);  // (the case of interest occurs)
}

TEST(ContinuousSoftSipp, FewestCollisionsFirstThenEarliestArrival) {
  // Agent 0 goes from vertex 0 to vertex 2. The direct way 0 - 1 - 2 (length 2) passes
  // vertex 1, which the discs resting at vertices 3 and 4 (0.55 from it, radius 0.3) both
  // overlap: the move into 1, the rest at 1 and the move out each meet both, 6 collisions.
  // The detour 0 - 5 - 6 - 2 (length 8) passes vertex 6, overlapped by the disc resting at 7:
  // the move into 6, the rest there and the move out meet it, 3 collisions.
  const std::vector<Point> points{{0, 0}, {1, 0}, {2, 0}, {1, 0.55}, {1, -0.55},
                                  {0, -3}, {2, -3}, {2, -2.45}};
  const std::vector<std::pair<int, int>> edges{{0, 1}, {1, 2}, {0, 5}, {5, 6}, {6, 2}};
  const double r = 0.3;
  auto solve = [&](const std::vector<int>& resting, std::set<int>& met) {
    std::vector<Agent> agents{Agent{0, 2, r, 1}};
    for (int v : resting) agents.push_back(Agent{v, v, r, 1});
    const Problem p = roadmap(points, edges, agents);
    const AgentGraph graph(p, r);
    const DiscPairGeometry discs(std::vector<double>(p.numAgents(), r));
    ReservationTable table(p.g(), std::vector<double>(p.numAgents(), r));
    std::vector<TimedPath> paths(p.numAgents());
    for (int b = 1; b < p.numAgents(); ++b) {
      paths[b] = {{0, agents[b].start}};
      table.reserve(b, paths[b]);
    }
    SoftSipp soft(table, p.g(), graph, discs);
    GoalDistances dist(p.g(), graph);
    dist.reset(2, 0);
    SoftSippResult s = soft.plan(0, 0, 2, 1, dist, Deadline::never());
    EXPECT_EQ(s.status, SippResult::Status::Found);
    if (s.status == SippResult::Status::Found) {
      expectWellFormed(p, agents[0], s.path);
      met = collidingAgents(p, discs, 0, s.path, paths);
    }
    return s;
  };
  std::set<int> met;
  // Fewer collisions on the detour, though it arrives four times later.
  SoftSippResult s = solve({3, 4, 7}, met);
  EXPECT_EQ(s.collisions, 3);
  EXPECT_NEAR(s.path.back().t, 8, 1e-9);
  EXPECT_EQ(met, (std::set<int>{3}));  // the agent resting at vertex 7 (agent index 3)
  // One disc beside vertex 1: 3 collisions either way, the direct way arrives first.
  s = solve({3, 7}, met);
  EXPECT_EQ(s.collisions, 3);
  EXPECT_NEAR(s.path.back().t, 2, 1e-9);
  EXPECT_EQ(met, (std::set<int>{1}));
  // Nobody on the detour: no collision, however long.
  s = solve({3, 4}, met);
  EXPECT_EQ(s.collisions, 0);
  EXPECT_NEAR(s.path.back().t, 8, 1e-9);
  EXPECT_TRUE(met.empty());
}

TEST(ContinuousSoftSipp, WaitsOutAPassingAgentRatherThanMeetIt) {
  // A line 0 - 1 - 2 crossed at vertex 1 by agent 1 (3 -> 1 -> 4, through [1, 3]): agent 0
  // waits at vertex 0 rather than meet it (no collision), where SIPP waits as long.
  const Problem p = roadmap({{0, 0}, {1, 0}, {2, 0}, {1, 2}, {1, -2}}, {{0, 1}, {1, 2}, {3, 1}, {1, 4}},
                            {Agent{0, 2, 0.4, 1}, Agent{3, 4, 0.4, 1}});
  const AgentGraph graph(p, 0.4);
  const DiscPairGeometry discs({0.4, 0.4});
  ReservationTable table(p.g(), {0.4, 0.4});
  const TimedPath crossing{{0, 3}, {2, 1}, {4, 4}};
  table.reserve(1, crossing);
  SoftSipp soft(table, p.g(), graph, discs);
  GoalDistances dist(p.g(), graph);
  dist.reset(2, 0);
  const SoftSippResult s = soft.plan(0, 0, 2, 1, dist, Deadline::never());
  ASSERT_EQ(s.status, SippResult::Status::Found);
  EXPECT_EQ(s.collisions, 0);
  EXPECT_FALSE(firstConflict(0, s.path, 1, crossing, p.g(), discs));
  Sipp sipp(graph);
  ReservedIntervals hard(table, p.g(), graph, discs, 1);
  hard.setAgent(0);
  dist.reset(2, 0);
  const SippResult h = sipp.plan(0, 2, 1, dist, hard, Deadline::never());
  ASSERT_EQ(h.status, SippResult::Status::Found);
  EXPECT_NEAR(s.path.back().t, h.path.back().t, 1e-9);
  EXPECT_GT(s.path.back().t, 2 + 1e-6);  // (it waited: going at once, it would come within 0.71)
}

TEST(ContinuousSoftSipp, PathsCollideByTheValidatorsRule) {
  // Agent 0 moves 0 -> 1 into the vertex agent 1 leaves along 1 -> 2 (it waits at 1 until
  // t = 10 to 14), starting at times around the unsafe interval of start times that the
  // closed form gives (disc_motion.hpp): pathsCollide says what the validator says, and
  // starting at that interval's end (the earliest departure SIPP takes) is no collision for
  // either. Random positions, radii and waits.
  std::mt19937 rng(3);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  int collisions = 0, clear = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const double r = uniform(0.1, 0.5);
    const std::vector<Point> points{{uniform(-9, -3), uniform(-3, 3)}, {0, 0}, {uniform(3, 9), uniform(-3, 3)}};
    const Problem p = roadmap(points, {{0, 1}, {1, 2}}, {Agent{0, 1, r, 1}, Agent{1, 2, r, 1}});
    const DiscPairGeometry discs({r, r});
    const double wait = uniform(10, 14);  // (longer than the move in: the starts are at t >= 0)
    const double d01 = p.g().distance(0, 1), d12 = p.g().distance(1, 2);
    const TimedPath leaving{{0, 1}, {wait, 1}, {wait + d12, 2}};
    auto at = [&](VertexId v) { return Vector3{p.g().position(v).x, p.g().position(v).y, 0}; };
    const TimeInterval unsafe = discs.unsafeStarts(0, DiscMotion::move(at(0), at(1), 0, d01, 0), 1,
                                                   DiscMotion::move(at(1), at(2), wait, wait + d12, 0));
    ASSERT_FALSE(unsafe.empty());
    for (int k = 0; k <= 40; ++k) {
      const double start = k == 40 ? unsafe.hi : unsafe.lo - 1 + k * (unsafe.hi - unsafe.lo + 2) / 40;
      if (start < 0) continue;
      const TimedPath coming{{0, 0}, {start, 0}, {start + d01, 1}};
      Plan plan;
      plan.paths = {coming, leaving};
      const bool validatorSees = !validateTimedPlan(p, plan).collisions.empty();
      EXPECT_EQ(pathsCollide(p, discs, 0, coming, 1, leaving), validatorSees) << "start " << start;
      if (k == 40) {
        EXPECT_FALSE(validatorSees);
      }
      (validatorSees ? collisions : clear)++;
    }
  }
  EXPECT_GT(collisions, 200);  // (both cases occur)
  EXPECT_GT(clear, 200);
}
