#include <gtest/gtest.h>

#include <mapf/search/constraint_table.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/search/space_time_astar.hpp>
#include "tiny_grids.hpp"

using namespace mapf;

namespace {

// One agent on a grid: the search with a constraint table the test fills.
struct Single {
  explicit Single(const std::vector<std::string>& rows)
      : problem(test::gridProblem(rows)),
        graph(problem.g()),
        steps(stepsToTarget(graph, problem.agents[0].goal)),
        table(problem.g().numVertices()),
        search(graph) {}
  VertexId at(int x, int y) const { return problem.grid->vertexAt(x, y); }
  PathResult run(AtTarget atTarget = AtTarget::Stay, StepCost cost = StepCost::Time,
                 const ConflictAvoidanceTable* avoid = nullptr, int maxArrival = -1) {
    PathQuery q;
    q.start = problem.agents[0].start;
    q.goal = problem.agents[0].goal;
    q.stepsToGoal = &steps;
    q.constraints = &table;
    q.avoid = avoid;
    q.atTarget = atTarget;
    q.cost = cost;
    q.maxArrival = maxArrival;
    return search.findPath(q, Deadline::in(5));
  }
  Problem problem;
  StepGraph graph;
  std::vector<int> steps;
  ConstraintTable table;
  SpaceTimeAStar search;
};

}  // namespace

TEST(SearchDistanceTable, ReverseBfsSteps) {
  Single s({"A..", ".@.", "..a"});
  EXPECT_EQ(s.steps[s.at(0, 0)], 4);
  EXPECT_EQ(s.steps[s.at(2, 1)], 1);
  EXPECT_EQ(s.steps[s.at(2, 2)], 0);
  Single cut({"A@a"});
  EXPECT_GE(cut.steps[cut.at(0, 0)], kUnreachable);
}

TEST(SearchSpaceTimeAStar, ShortestPathWithoutConstraints) {
  Single s({"A..", ".@.", "..a"});
  const PathResult r = s.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 4);
  ASSERT_EQ(r.path.size(), 5u);
  EXPECT_EQ(r.path.front(), s.at(0, 0));
  EXPECT_EQ(r.path.back(), s.at(2, 2));
}

TEST(SearchSpaceTimeAStar, VertexAndEdgeConstraintsForceAWait) {
  Single s({"A..a"});
  s.table.add(Constraint::vertex(0, s.at(1, 0), 1));
  PathResult r = s.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 4);
  EXPECT_NE(r.path[1], s.at(1, 0));

  s.table.clear();
  s.table.add(Constraint::edge(0, s.at(1, 0), s.at(2, 0), 2));
  r = s.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 4);
  EXPECT_FALSE(r.path[1] == s.at(1, 0) && r.path[2] == s.at(2, 0));
}

TEST(SearchSpaceTimeAStar, EnterConstraintAllowsWaitingButNotArriving) {
  Single s({"A.a"});
  s.table.add(Constraint::enter(0, s.at(1, 0), 1));
  PathResult r = s.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 3);  // wait at the source, then go
  // starting on the constrained vertex, waiting there is allowed
  Single w({".Aa"});
  w.table.add(Constraint::enter(0, w.at(1, 0), 1));
  w.table.add(Constraint::vertex(0, w.at(2, 0), 1));
  r = w.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 2);
  EXPECT_EQ(r.path[1], w.at(1, 0));
}

TEST(SearchSpaceTimeAStar, StayAtTargetWaitsOutLaterBlocksButDisappearDoesNot) {
  Single s({"A..a"});
  s.table.add(Constraint::vertex(0, s.at(3, 0), 5));
  PathResult stay = s.run(AtTarget::Stay);
  ASSERT_EQ(stay.status, PathResult::Status::Found);
  EXPECT_EQ(stay.cost, 6);  // at the target by 3, away at 5, back at 6
  EXPECT_EQ(pathCost(stay.path, s.at(3, 0)), 6);
  PathResult gone = s.run(AtTarget::Disappear);
  ASSERT_EQ(gone.status, PathResult::Status::Found);
  EXPECT_EQ(gone.cost, 3);
}

TEST(SearchSpaceTimeAStar, NoPathTerminates) {
  Single s({"A..a"});
  s.table.addVertex(s.at(2, 0), 0, kForever);
  EXPECT_EQ(s.run().status, PathResult::Status::NoPath);
  s.table.clear();
  s.table.addVertex(s.at(3, 0), 4, kForever);  // the target is taken for good from t = 4
  EXPECT_EQ(s.run(AtTarget::Stay).status, PathResult::Status::NoPath);
  EXPECT_EQ(s.run(AtTarget::Disappear).status, PathResult::Status::Found);
}

TEST(SearchSpaceTimeAStar, FuelCostPrefersWaitingToADetour) {
  Single s({"A.a", "..."});
  for (int t = 1; t <= 3; ++t) s.table.add(Constraint::vertex(0, s.at(1, 0), t));
  PathResult time = s.run(AtTarget::Stay, StepCost::Time);
  ASSERT_EQ(time.status, PathResult::Status::Found);
  EXPECT_EQ(time.cost, 4);  // the detour through the second row
  EXPECT_EQ(pathFuel(time.path), 4);
  PathResult fuel = s.run(AtTarget::Stay, StepCost::Fuel);
  ASSERT_EQ(fuel.status, PathResult::Status::Found);
  EXPECT_EQ(fuel.cost, 2);  // wait, then straight on
  EXPECT_EQ(pathFuel(fuel.path), 2);
}

TEST(SearchSpaceTimeAStar, BoundedSearchAvoidsOtherPaths) {
  Single s({"A.a", "..."});
  ConflictAvoidanceTable avoid;
  avoid.reset(s.problem.g().numVertices());
  avoid.addPath(1, {s.at(1, 1), s.at(1, 0), s.at(1, 0), s.at(1, 1)}, false);
  PathResult r = s.run(AtTarget::Stay, StepCost::Time, &avoid, 4);
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_LE(r.cost, 4);
  for (int t = 0; t < static_cast<int>(r.path.size()); ++t)
    EXPECT_EQ(avoid.count(r.path[t], t), 0) << "t=" << t;
}

TEST(SearchMoveReservations, ClosesCycle) {
  MoveReservations m;
  m.add(1, 2, 3);
  m.add(2, 0, 3);
  EXPECT_TRUE(m.closesCycle(0, 1, 3));
  EXPECT_FALSE(m.closesCycle(0, 1, 2));
  EXPECT_FALSE(m.closesCycle(5, 1, 3));
}

TEST(SearchSpaceTimeAStar, ExpansionBudgetGivesUp) {
  Single s({"A.....a"});
  PathQuery q;
  q.start = s.problem.agents[0].start;
  q.goal = s.problem.agents[0].goal;
  q.stepsToGoal = &s.steps;
  q.constraints = &s.table;
  q.expansionBudget = 2;
  EXPECT_EQ(s.search.findPath(q, Deadline::in(5)).status, PathResult::Status::GaveUp);
  q.expansionBudget = -1;
  EXPECT_EQ(s.search.findPath(q, Deadline::in(5)).status, PathResult::Status::Found);
}

TEST(SearchConflictAvoidanceTable, CountsVisitsStaysAndSwaps) {
  ConflictAvoidanceTable cat;
  cat.reset(5);
  cat.addPath(0, {1, 2, 3}, true);  // at 3 from t = 2 on
  cat.addPath(1, {3, 3}, false);
  EXPECT_EQ(cat.count(2, 1), 1);
  EXPECT_EQ(cat.count(2, 1, 0), 0);  // its own path is skipped
  EXPECT_EQ(cat.count(3, 1), 1);
  EXPECT_EQ(cat.count(3, 2), 1);    // agent 0 arrives; agent 1's path is over
  EXPECT_EQ(cat.count(3, 9), 1);    // agent 0 stays
  EXPECT_EQ(cat.swaps(3, 2, 2), 1);  // a move 3 -> 2 arriving at 2 swaps with agent 0
  EXPECT_EQ(cat.swaps(2, 3, 2), 0);
  cat.removePath(0, {1, 2, 3});
  EXPECT_EQ(cat.count(3, 9), 0);
  EXPECT_EQ(cat.swaps(3, 2, 2), 0);
}

// Target reasoning's constraints: Unfinished delays finishing without blocking the target;
// VertexFrom blocks a vertex for good from a time on.
TEST(SearchSpaceTimeAStar, UnfinishedAndVertexFromConstraints) {
  Single s({"A..a"});
  s.table.add(Constraint::unfinished(0, 5));
  PathResult r = s.run(AtTarget::Stay);
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 6);
  EXPECT_EQ(pathCost(r.path, s.at(3, 0)), 6);
  s.table.clear();
  s.table.add(Constraint::vertexFrom(0, s.at(2, 0), 3));  // the cell before the target, t >= 3
  r = s.run(AtTarget::Stay);
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 3);  // passes it at t = 2
  s.table.clear();
  s.table.add(Constraint::vertexFrom(0, s.at(2, 0), 2));
  EXPECT_EQ(s.run(AtTarget::Stay).status, PathResult::Status::NoPath);
}

// Disjoint splitting's positive constraint: the agent must be at a vertex at a time.
TEST(SearchSpaceTimeAStar, AtConstraintIsAWaypoint) {
  Single s({"A..a", "...."});
  s.table.add(Constraint::at(0, s.at(0, 1), 2));  // below the start, at t = 2
  PathResult r = s.run(AtTarget::Stay);
  ASSERT_EQ(r.status, PathResult::Status::Found);
  ASSERT_GT(r.path.size(), 2u);
  EXPECT_EQ(r.path[2], s.at(0, 1));
  EXPECT_EQ(r.cost, 6);  // 2 steps there (wait + down), then 4 to the target
  s.table.clear();
  s.table.add(Constraint::at(0, s.at(3, 1), 6));  // below the target, after it could finish
  r = s.run(AtTarget::Stay);
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.path[6], s.at(3, 1));
  EXPECT_EQ(r.cost, 7);
}

// Corridor reasoning's range constraint: not at a vertex at any time of [t0, t].
TEST(SearchSpaceTimeAStar, RangeConstraintDelaysPassing) {
  Single s({"A...a"});
  s.table.add(Constraint::range(0, s.at(2, 0), 0, 5));
  PathResult r = s.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 8);  // at (2,0) first at 6, then two more steps
  for (int t = 0; t <= 5 && t < static_cast<int>(r.path.size()); ++t)
    EXPECT_NE(r.path[t], s.at(2, 0)) << t;
  // a range over the target: the agent may arrive only after it
  s.table.clear();
  s.table.add(Constraint::range(0, s.at(4, 0), 2, 6));
  r = s.run();
  ASSERT_EQ(r.status, PathResult::Status::Found);
  EXPECT_EQ(r.cost, 7);
  // the MDD of the only cost-8 paths avoids the range too, and mddAllPathsHit sees ranges
  s.table.clear();
  s.table.add(Constraint::range(0, s.at(2, 0), 0, 5));
  const Mdd m = buildMdd(s.graph, s.at(0, 0), s.at(4, 0), 8, s.steps, s.table, AtTarget::Stay);
  ASSERT_EQ(m.depth(), 8);
  for (int t = 0; t <= 5; ++t) EXPECT_FALSE(m.contains(t, s.at(2, 0))) << t;
  ConstraintTable none(s.problem.g().numVertices());
  const Mdd free = buildMdd(s.graph, s.at(0, 0), s.at(4, 0), 4, s.steps, none, AtTarget::Stay);
  EXPECT_TRUE(mddAllPathsHit(s.graph, free, {Constraint::range(0, s.at(2, 0), 1, 3)}));
  EXPECT_FALSE(mddAllPathsHit(s.graph, free, {Constraint::range(0, s.at(2, 0), 3, 9)}));
}
