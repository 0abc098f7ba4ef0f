// The discrete validator on small hand-built grids and hand-written plans.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/discrete_validator.hpp>

using namespace mapf;

namespace {

// A grid from rows of '.' (passable) and '@' (blocked); row 0 first.
std::shared_ptr<const Grid> gridOf(const std::vector<std::string>& rows, int neighborhood = 4) {
  GridMap map(int(rows[0].size()), int(rows.size()));
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) map.setBlocked(x, y, rows[y][x] == '@');
  return std::make_shared<const Grid>(map, neighborhood);
}

using Cells = std::vector<std::pair<int, int>>;  // (x, y) per time step

DiscretePath pathOf(const Grid& grid, const Cells& cells) {
  DiscretePath p;
  for (auto [x, y] : cells) p.push_back(grid.vertexAt(x, y));
  return p;
}

Rules forbid(const std::string& kinds, AtTarget atTarget = AtTarget::Stay) {
  Rules r;
  r.forbidden = ConflictSet::parse(kinds);
  r.atTarget = atTarget;
  return r;
}

// Each agent's source and target are the first and last cell of its path.
struct Scene {
  Problem problem;
  DiscretePlan plan;
};
Scene sceneOf(std::shared_ptr<const Grid> grid, const std::vector<Cells>& paths, Rules rules) {
  Scene s;
  std::vector<Agent> agents;
  for (const Cells& c : paths) {
    Agent a;
    a.start = grid->vertexAt(c.front().first, c.front().second);
    a.goal = grid->vertexAt(c.back().first, c.back().second);
    agents.push_back(a);
    s.plan.paths.push_back(pathOf(*grid, c));
  }
  s.problem = makeGridProblem(std::move(grid), agents, rules);
  return s;
}

ValidationReport validate(std::shared_ptr<const Grid> grid, const std::vector<Cells>& paths,
                          Rules rules) {
  Scene s = sceneOf(std::move(grid), paths, rules);
  return validateDiscretePlan(s.problem, s.plan);
}

// "kind[a,b]@t" per conflict, in the report's order.
std::vector<std::string> conflictsOf(const ValidationReport& r) {
  std::vector<std::string> out;
  for (const ConflictReport& c : r.conflicts) {
    std::string s = std::string(conflictKindName(c.kind)) + "[";
    for (size_t k = 0; k < c.agents.size(); ++k) s += (k ? "," : "") + std::to_string(c.agents[k]);
    out.push_back(s + "]@" + std::to_string(c.t));
  }
  return out;
}

using Strings = std::vector<std::string>;

const std::vector<std::string> kOpen3x3 = {"...", "...", "..."};
const std::vector<std::string> kRow5 = {"....."};

}  // namespace

// ---- vertex conflicts --------------------------------------------------------------------

// Agents 0 and 1 both enter (1, 0) at step 1 from opposite sides.
const std::vector<Cells> kMeet = {{{0, 0}, {1, 0}, {1, 1}}, {{2, 0}, {1, 0}, {2, 0}}};

TEST(ValidateDiscrete, VertexConflictDetectedWhenForbidden) {
  const ValidationReport r = validate(gridOf(kOpen3x3), kMeet, forbid("vertex"));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@1"}));
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.errors.empty());
}

TEST(ValidateDiscrete, VertexConflictAcceptedWhenOnlyEdgeForbidden) {
  // --forbid edge alone: the paper's least constrained setting allows vertex conflicts.
  const ValidationReport r = validate(gridOf(kOpen3x3), kMeet, forbid("edge"));
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

TEST(ValidateDiscrete, VertexConflictLastingThreeStepsCountsThree) {
  const std::vector<Cells> paths = {{{0, 0}, {1, 0}, {1, 0}, {1, 0}, {1, 1}},
                                    {{2, 0}, {1, 0}, {1, 0}, {1, 0}, {2, 0}}};
  const ValidationReport r = validate(gridOf(kOpen3x3), paths, forbid("vertex"));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@1", "vertex[0,1]@2", "vertex[0,1]@3"}));
}

TEST(ValidateDiscrete, ThreeAgentsOnOneVertexGiveEveryPair) {
  const std::vector<Cells> paths = {
      {{0, 1}, {1, 1}, {0, 1}}, {{2, 1}, {1, 1}, {2, 1}}, {{1, 0}, {1, 1}, {1, 0}}};
  const ValidationReport r = validate(gridOf(kOpen3x3), paths, forbid("vertex"));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@1", "vertex[0,2]@1", "vertex[1,2]@1"}));
}

// ---- edge conflicts ----------------------------------------------------------------------

// Agents 0 and 1 start on the same cell and make the same move (0, 0) -> (1, 0).
const std::vector<Cells> kSameMove = {{{0, 0}, {1, 0}, {2, 0}}, {{0, 0}, {1, 0}, {1, 1}}};

TEST(ValidateDiscrete, EdgeConflictDetectedWhenForbidden) {
  const ValidationReport r = validate(gridOf(kOpen3x3), kSameMove, forbid("edge"));
  EXPECT_EQ(conflictsOf(r), Strings({"edge[0,1]@1"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, EdgeConflictAcceptedWhenAllowed) {
  const ValidationReport r = validate(gridOf(kOpen3x3), kSameMove, forbid("following"));
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

TEST(ValidateDiscrete, ForbiddingVertexForbidsEdge) {
  const ValidationReport r = validate(gridOf(kOpen3x3), kSameMove, forbid("vertex"));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@0", "vertex[0,1]@1", "edge[0,1]@1"}));
}

// ---- following conflicts -----------------------------------------------------------------

// Agent 1 follows agent 0 along the row: it enters each cell agent 0 has just left.
const std::vector<Cells> kTrain = {{{1, 0}, {2, 0}, {3, 0}}, {{0, 0}, {1, 0}, {2, 0}}};

TEST(ValidateDiscrete, FollowingConflictDetectedWhenForbidden) {
  const ValidationReport r = validate(gridOf(kRow5), kTrain, forbid("following"));
  // [follower, leader]
  EXPECT_EQ(conflictsOf(r), Strings({"following[1,0]@1", "following[1,0]@2"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, FollowingAcceptedUnderStandardRules) {
  const ValidationReport r = validate(gridOf(kRow5), kTrain, Rules{});
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

TEST(ValidateDiscrete, FollowingIntoAWaitingAgentIsBothVertexAndFollowing) {
  const std::vector<Cells> paths = {{{1, 0}, {1, 0}}, {{0, 0}, {1, 0}}};
  const ValidationReport r = validate(gridOf(kRow5), paths, forbid("vertex,following"));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@1", "following[1,0]@1"}));
}

// ---- cycle conflicts ---------------------------------------------------------------------

// Four agents rotate clockwise around the 2x2 square at the top left.
const std::vector<Cells> kRotation4 = {{{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}, {{1, 1}, {0, 1}},
                                       {{0, 1}, {0, 0}}};

TEST(ValidateDiscrete, CycleConflictDetectedOnceWhenForbidden) {
  const ValidationReport r = validate(gridOf(kOpen3x3), kRotation4, forbid("cycle"));
  EXPECT_EQ(conflictsOf(r), Strings({"cycle[0,1,2,3]@1"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, CycleAcceptedUnderStandardRules) {
  const ValidationReport r = validate(gridOf(kOpen3x3), kRotation4, Rules{});
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

TEST(ValidateDiscrete, ThreeCycleOnEightNeighbourGrid) {
  // (0,0) -> (1,0) -> (1,1) -> (0,0): the last move is diagonal.
  const std::vector<Cells> paths = {{{1, 1}, {0, 0}}, {{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}};
  const ValidationReport r = validate(gridOf(kOpen3x3, 8), paths, forbid("cycle"));
  EXPECT_EQ(conflictsOf(r), Strings({"cycle[0,1,2]@1"}));
}

TEST(ValidateDiscrete, TwoSeparateRotationsAreTwoCycles) {
  // Two 2x2 rotations side by side on a 2x4 grid, plus one over two steps.
  const std::vector<Cells> paths = {{{0, 0}, {1, 0}, {1, 1}}, {{1, 0}, {1, 1}, {0, 1}},
                                    {{1, 1}, {0, 1}, {0, 0}}, {{0, 1}, {0, 0}, {1, 0}},
                                    {{2, 0}, {3, 0}, {3, 0}}, {{3, 0}, {3, 1}, {3, 1}},
                                    {{3, 1}, {2, 1}, {2, 1}}, {{2, 1}, {2, 0}, {2, 0}}};
  const ValidationReport r = validate(gridOf({"....", "...."}), paths, forbid("cycle"));
  EXPECT_EQ(conflictsOf(r),
            Strings({"cycle[0,1,2,3]@1", "cycle[4,5,6,7]@1", "cycle[0,1,2,3]@2"}));
}

TEST(ValidateDiscrete, AgentsSharingAMoveOfARotationGiveOneCycleEach) {
  // With vertex conflicts allowed, agents 0 and 4 both sit on (0, 0) and both move to (1, 0)
  // in the rotation: two simple cycles, {0,1,2,3} and {1,2,3,4}.
  std::vector<Cells> paths = kRotation4;
  paths.push_back({{0, 0}, {1, 0}});
  const ValidationReport r = validate(gridOf(kOpen3x3), paths, forbid("cycle"));
  EXPECT_EQ(conflictsOf(r), Strings({"cycle[0,1,2,3]@1", "cycle[1,2,3,4]@1"}));
}

TEST(ValidateDiscrete, ChainThatDoesNotCloseIsNoCycle) {
  // A train of three agents moving along a row: following, but no rotation.
  const std::vector<Cells> paths = {{{2, 0}, {3, 0}}, {{1, 0}, {2, 0}}, {{0, 0}, {1, 0}}};
  const ValidationReport r = validate(gridOf(kRow5), paths, forbid("cycle"));
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

// ---- swapping conflicts ------------------------------------------------------------------

const std::vector<Cells> kSwap = {{{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}};

TEST(ValidateDiscrete, SwappingConflictDetectedWhenForbidden) {
  const ValidationReport r = validate(gridOf(kRow5), kSwap, forbid("swapping"));
  EXPECT_EQ(conflictsOf(r), Strings({"swapping[0,1]@1"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, SwappingAcceptedWhenOnlyEdgeForbidden) {
  const ValidationReport r = validate(gridOf(kRow5), kSwap, forbid("edge"));
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

TEST(ValidateDiscrete, SwapIsNotACycle) {
  // Forbidding cycle forbids swapping too; a 2-cycle is reported as a swap only.
  const ValidationReport r = validate(gridOf(kRow5), kSwap, forbid("cycle"));
  EXPECT_EQ(conflictsOf(r), Strings({"swapping[0,1]@1"}));
}

// ---- the dominance closure ---------------------------------------------------------------

TEST(ValidateDiscrete, ForbiddingFollowingReportsFollowingCycleAndSwapping) {
  // Agents 0-3 rotate in the left 2x2 square; agents 4 and 5 swap on the right.
  std::vector<Cells> paths = kRotation4;
  paths.push_back({{3, 0}, {4, 0}});
  paths.push_back({{4, 0}, {3, 0}});
  const ValidationReport r = validate(gridOf({".....", "....."}), paths, forbid("following"));
  EXPECT_EQ(conflictsOf(r),
            Strings({"following[0,1]@1", "following[1,2]@1", "following[2,3]@1",
                     "following[3,0]@1", "following[4,5]@1", "following[5,4]@1",
                     "cycle[0,1,2,3]@1", "swapping[4,5]@1"}));
}

TEST(ValidateDiscrete, ForbiddingNothingAcceptsEverything) {
  std::vector<Cells> paths = kRotation4;
  paths.push_back({{3, 0}, {4, 0}});
  paths.push_back({{4, 0}, {3, 0}});
  paths.push_back({{0, 0}, {1, 0}});  // shares (0, 0) and the move with agent 0
  const ValidationReport r = validate(gridOf({".....", "....."}), paths, Rules{ConflictSet()});
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

// ---- stay vs disappear at target ---------------------------------------------------------

// Agent 0 is at its target (2, 0) from the start; agent 1 passes through it at step 2.
const std::vector<Cells> kPassFinished = {{{2, 0}}, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}};

TEST(ValidateDiscrete, FinishedAgentIsHitUnderStayAtTarget) {
  const ValidationReport r =
      validate(gridOf(kRow5), kPassFinished, forbid("vertex,following", AtTarget::Stay));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@2", "following[1,0]@2"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, FinishedAgentIsGoneUnderDisappearAtTarget) {
  const ValidationReport r =
      validate(gridOf(kRow5), kPassFinished, forbid("vertex,following", AtTarget::Disappear));
  EXPECT_TRUE(r.conflicts.empty());
  EXPECT_TRUE(r.valid);
}

TEST(ValidateDiscrete, DisappearingAgentStillOccupiesItsTargetAtItsLastStep) {
  // Agent 0 arrives at (2, 0) at step 2, its last step; agent 1 arrives there too.
  const std::vector<Cells> paths = {{{0, 0}, {1, 0}, {2, 0}}, {{4, 0}, {3, 0}, {2, 0}, {3, 0}}};
  const ValidationReport r = validate(gridOf(kRow5), paths, forbid("vertex", AtTarget::Disappear));
  EXPECT_EQ(conflictsOf(r), Strings({"vertex[0,1]@2"}));
}

TEST(ValidateDiscrete, EnteringTheTargetADisappearingAgentJustReachedIsFollowing) {
  // Agent 0 reaches (2, 0) at step 1, its last step; agent 1 enters (2, 0) at step 2. Agent 0
  // occupied it at step 1, so this is a following conflict even though agent 0 is gone.
  const std::vector<Cells> paths = {{{1, 0}, {2, 0}}, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}};
  const ValidationReport gone =
      validate(gridOf(kRow5), paths, forbid("vertex,following", AtTarget::Disappear));
  EXPECT_EQ(conflictsOf(gone), Strings({"following[1,0]@1", "following[1,0]@2"}));
  const ValidationReport stay =
      validate(gridOf(kRow5), paths, forbid("vertex,following", AtTarget::Stay));
  EXPECT_EQ(conflictsOf(stay),
            Strings({"following[1,0]@1", "vertex[0,1]@2", "following[1,0]@2"}));
}

TEST(ValidateDiscrete, ReturningToAFinishedAgentsCellHitsItOnlyUnderStay) {
  // Agents 0 and 1 swap at step 1 (allowed here); agent 1's path ends there, at (1, 0).
  // Under stay-at-target it is still at (1, 0) at step 2, when agent 0 comes back.
  const std::vector<Cells> paths = {{{1, 0}, {0, 0}, {1, 0}, {2, 0}}, {{0, 0}, {1, 0}}};
  const ValidationReport stay = validate(gridOf(kRow5), paths, forbid("vertex", AtTarget::Stay));
  EXPECT_EQ(conflictsOf(stay), Strings({"vertex[0,1]@2"}));
  const ValidationReport gone =
      validate(gridOf(kRow5), paths, forbid("vertex", AtTarget::Disappear));
  EXPECT_TRUE(gone.conflicts.empty());
}

// ---- costs -------------------------------------------------------------------------------

TEST(ValidateDiscrete, CostsOfHandComputedPlan) {
  // One agent per row, so no two meet.
  const std::vector<std::string> rows = {".....", ".....", ".....", ".....", "....."};
  const std::vector<Cells> paths = {
      {{0, 0}, {1, 0}, {2, 0}},                  // cost 2, fuel 2
      {{0, 1}, {0, 1}, {1, 1}, {2, 1}},          // waits at the start: cost 3, fuel 2
      {{4, 2}, {4, 2}, {4, 2}},                  // at its target throughout: cost 0, fuel 0
      {{2, 3}, {3, 3}, {2, 3}, {2, 3}},          // leaves its target and comes back: 2, 2
      {{0, 4}, {1, 4}, {1, 4}, {2, 4}, {1, 4}},  // waits at its target, leaves, returns: 4, 3
  };
  const ValidationReport r = validate(gridOf(rows), paths, Rules{});
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.soc, 2 + 3 + 0 + 2 + 4);
  EXPECT_EQ(r.makespan, 4);
  EXPECT_EQ(r.fuel, 2 + 2 + 0 + 2 + 3);
}

TEST(ValidateDiscrete, WaitsAtTargetAfterArrivalDoNotCount) {
  const std::vector<Cells> paths = {{{0, 0}, {1, 0}, {1, 0}, {1, 0}, {1, 0}},
                                    {{0, 1}, {1, 1}, {2, 1}}};
  const ValidationReport r = validate(gridOf(kOpen3x3), paths, Rules{});
  EXPECT_EQ(r.soc, 1 + 2);
  EXPECT_EQ(r.makespan, 2);
  EXPECT_EQ(r.fuel, 1 + 2);
}

TEST(ValidateDiscrete, CostsAreTheSameUnderDisappearAtTarget) {
  // Agent 0 reaches its target, leaves, comes back at step 4 and waits there once more.
  const std::vector<Cells> paths = {{{0, 0}, {1, 0}, {1, 0}, {0, 0}, {1, 0}, {1, 0}},
                                    {{2, 2}, {2, 1}}};
  const ValidationReport r =
      validate(gridOf(kOpen3x3), paths, forbid("vertex,swapping", AtTarget::Disappear));
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.soc, 4 + 1);
  EXPECT_EQ(r.makespan, 4);
  EXPECT_EQ(r.fuel, 3 + 1);
}

// ---- path errors -------------------------------------------------------------------------

TEST(ValidateDiscrete, WrongStartIsAnError) {
  Scene s = sceneOf(gridOf(kOpen3x3), {{{0, 0}, {1, 0}}}, Rules{});
  s.problem.agents[0].start = s.problem.grid->vertexAt(2, 2);
  const ValidationReport r = validateDiscretePlan(s.problem, s.plan);
  EXPECT_EQ(r.errors, Strings({"agent 0: path starts at (0, 0), not at its source (2, 2)"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, WrongEndIsAnError) {
  Scene s = sceneOf(gridOf(kOpen3x3), {{{0, 0}, {1, 0}}, {{0, 2}, {1, 2}}}, Rules{});
  s.problem.agents[1].goal = s.problem.grid->vertexAt(2, 1);
  const ValidationReport r = validateDiscretePlan(s.problem, s.plan);
  EXPECT_EQ(r.errors, Strings({"agent 1: path ends at (1, 2), not at its target (2, 1)"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, JumpIsNotAnEdge) {
  const std::vector<Cells> paths = {{{0, 0}, {1, 0}, {3, 0}, {4, 0}}};
  const ValidationReport r = validate(gridOf(kRow5), paths, Rules{});
  EXPECT_EQ(r.errors,
            Strings({"agent 0: step 1 -> 2 moves from (1, 0) to (3, 0), which is not an edge"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, DiagonalIsNotAnEdgeOnFourNeighbourGridOrPastABlockedCorner) {
  const std::vector<Cells> paths = {{{0, 0}, {1, 1}}};
  EXPECT_FALSE(validate(gridOf({"..", ".."}, 4), paths, Rules{}).valid);
  EXPECT_TRUE(validate(gridOf({"..", ".."}, 8), paths, Rules{}).valid);
  // (1, 0) blocked: the diagonal touches its corner, which the grid does not allow.
  const ValidationReport r = validate(gridOf({".@", ".."}, 8), paths, Rules{});
  EXPECT_EQ(r.errors,
            Strings({"agent 0: step 0 -> 1 moves from (0, 0) to (1, 1), which is not an edge"}));
}

TEST(ValidateDiscrete, EmptyPathMissingPathAndUnknownVertex) {
  Scene s = sceneOf(gridOf(kOpen3x3), {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}, {{0, 2}}}, Rules{});
  s.plan.paths[0].clear();
  s.plan.paths[1][1] = 99;
  s.plan.paths.pop_back();
  const ValidationReport r = validateDiscretePlan(s.problem, s.plan);
  EXPECT_EQ(r.errors, Strings({"plan has 2 paths but the problem has 3 agents",
                               "agent 0: path is empty",
                               "agent 1: step 1 is vertex 99, which is not a vertex of the graph",
                               "agent 1: path ends at vertex 99, not at its target (1, 1)"}));
  EXPECT_FALSE(r.valid);
}

TEST(ValidateDiscrete, RoadmapVerticesAreNamedById) {
  auto g = std::make_shared<Graph>(2);
  for (int k = 0; k < 4; ++k) g->addVertex(Point{double(k), 0, 0});
  g->addEdge(0, 1);
  g->addEdge(1, 0);
  g->addEdge(1, 2);
  g->addEdge(2, 3);  // one way only
  Agent a;
  a.start = 3;
  a.goal = 1;
  const Problem p = makeGraphProblem(g, {a});
  const ValidationReport r = validateDiscretePlan(p, DiscretePlan{{{3, 2, 1}}});
  EXPECT_EQ(r.errors, Strings({"agent 0: step 0 -> 1 moves from vertex 3 to vertex 2, which is "
                               "not an edge",
                               "agent 0: step 1 -> 2 moves from vertex 2 to vertex 1, which is "
                               "not an edge"}));
  EXPECT_TRUE(validateDiscretePlan(p, DiscretePlan{{{3}}}).errors.size() == 1);  // wrong end
}

// ---- report formatting -------------------------------------------------------------------

TEST(ValidateDiscrete, JsonReport) {
  const ValidationReport r = validate(gridOf(kRow5), kSwap, Rules{});
  EXPECT_EQ(validationReportJson(r),
            "{\"valid\": false, \"conflicts\": [{\"kind\": \"swapping\", \"agents\": [0, 1], "
            "\"t\": 1}], \"soc\": 2, \"makespan\": 1, \"fuel\": 2, \"errors\": [], "
            "\"collisions\": []}");
}

TEST(ValidateDiscrete, JsonEscapesStringsAndPrintsNumbers) {
  ValidationReport r;
  r.errors.push_back("a \"quoted\" \\ name\nline\t\x01");
  r.collisions.push_back(CollisionReport{"edge-edge", {2, 5}, 1.5, 2});
  r.soc = 12.25;
  r.makespan = 0.1;
  EXPECT_EQ(validationReportJson(r),
            "{\"valid\": true, \"conflicts\": [{\"kind\": \"edge-edge\", \"agents\": [2, 5], "
            "\"t\": [1.5, 2]}], \"soc\": 12.25, \"makespan\": 0.1, "
            "\"fuel\": 0, \"errors\": [\"a \\\"quoted\\\" \\\\ name\\nline\\t\\u0001\"], "
            "\"collisions\": [{\"kind\": \"edge-edge\", \"agents\": [2, 5], \"t\": [1.5, 2]}]}");
  EXPECT_EQ(formatReportNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatReportNumber(-7), "-7");
  EXPECT_EQ(formatReportNumber(1.0 / 0.0), "null");
}

TEST(ValidateDiscrete, TextReport) {
  Scene s = sceneOf(gridOf(kRow5), kTrain, forbid("following"));
  s.problem.agents[0].goal = s.problem.grid->vertexAt(4, 0);
  const ValidationReport r = validateDiscretePlan(s.problem, s.plan);
  EXPECT_EQ(validationReportText(r, s.problem),
            "rules: forbid following,cycle,swapping, at target: stay\n"
            "error: agent 0: path ends at (3, 0), not at its target (4, 0)\n"
            "following conflict at step 1: agent 1 follows agent 0\n"
            "following conflict at step 2: agent 1 follows agent 0\n"
            "valid: no, soc 4, makespan 2, fuel 4\n");
}
