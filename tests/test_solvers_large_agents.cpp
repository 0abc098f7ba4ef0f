// Large agents in the discrete grid solvers (cbs, pp): shapes that must wait or detour where
// point agents pass, CBS's optimality against an exhaustive joint-state search whose every
// collision answer comes from the exact validator, mixed shapes, refusals, and `mapf solve`
// with --shape end to end.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include <mapf/geometry/grid_footprints.hpp>
#include "large_agent_oracle.hpp"
#include <mapf/model/plan.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/search/footprint_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/solvers/large_agents.hpp>
#include <mapf/solvers/solver.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include "tiny_grids.hpp"
#include "tool_runner.hpp"
#include "scratch_path.hpp"

namespace mapf {
namespace {

class LargeAgents : public ::testing::Test {
 protected:
  void SetUp() override {
    registerBuiltinSolvers();
    geometry::registerGridFootprints();
  }

  static SolveResult solve(const std::string& solver, const Problem& p, double seconds = 2) {
    auto s = makeSolver(solver);
    return s->solve(p, Deadline::in(seconds));
  }

  /// Solves with `solver` and checks the plan with the exact validator.
  static SolveResult solveValid(const std::string& solver, const Problem& p) {
    SolveResult r = solve(solver, p);
    EXPECT_EQ(r.status, SolveStatus::Solved) << solver << ": " << r.message;
    if (r.status == SolveStatus::Solved) {
      const ValidationReport v = geometry::validateShapedPlan(p, r.plan);
      EXPECT_TRUE(v.valid) << solver << ": " << (v.errors.empty() ? "" : v.errors[0])
                           << (v.collisions.empty() ? "" : " collision");
      EXPECT_EQ(v.soc, r.costs.soc);
    }
    return r;
  }
};

void setShapes(Problem& p, const std::vector<std::string>& shapes) {
  for (size_t i = 0; i < shapes.size(); ++i) {
    if (shapes[i].rfind("radius:", 0) == 0) {
      p.agents[i].shape.clear();
      p.agents[i].radius = std::stod(shapes[i].substr(7));
      continue;
    }
    p.agents[i].shape = shapes[i];
    p.agents[i].radius = shapes[i].empty() ? 0 : geometry::parseShapeSpec(shapes[i]).boundingRadius();
  }
}

// A 7 x 5 room. Points: A goes straight along y = 2, B goes down x = 3 just ahead of it (B
// leaves (3, 2) as A enters: allowed), so both take their distances, 4 + 2. Boxes 2 x 2 at
// (2, 2) and (3, 2) overlap: someone must wait or detour.
Problem crossingRoom() {
  return test::gridProblem({
      ".......",
      "...B...",
      ".A...a.",
      "...b...",
      ".......",
  });
}

TEST_F(LargeAgents, BoxesAndDiscsPayWherePointsPass) {
  Problem points = crossingRoom();
  EXPECT_EQ(solveValid("cbs", points).costs.soc, 6);
  for (const std::string shape : {"box:2x2", "disc:0.8"}) {
    Problem p = crossingRoom();
    setShapes(p, {shape, shape});
    const SolveResult r = solveValid("cbs", p);
    ASSERT_EQ(r.status, SolveStatus::Solved);
    const auto best = test::LargeAgentOracle(p).optimalSoc();
    ASSERT_TRUE(best.has_value());
    EXPECT_EQ(r.costs.soc, *best) << shape;
    EXPECT_GT(r.costs.soc, 6) << shape;
    // The point plan collides when read with the shapes.
    Plan pointPlan = solve("cbs", points).plan;
    EXPECT_FALSE(geometry::validateShapedPlan(p, pointPlan).valid) << shape;
    // pp plans A first, straight through; B then has no way around it: prioritized
    // planning is incomplete, and says so.
    const SolveResult q = solve("pp", p);
    EXPECT_EQ(q.status, SolveStatus::Error) << shape;
    EXPECT_EQ(q.message, "prioritized planning found no plan for agent 1");
  }
}

TEST_F(LargeAgents, ADiscDetoursAroundAGapAPointPasses) {
  // A point crosses the wall through the one-cell gap at x = 5: 5 + 5 steps. A disc of
  // radius 0.8 (or a 2 x 2 box) overlaps all 8 cells around its centre, so it can rest only
  // where all of them are free: it crosses the wall at x = 9 (the three-cell gap), rows
  // y = 2, 3, 4 usable there only: 7 + 4 + 7 = 18 steps.
  const std::vector<std::string> rows = {
      "...........",
      "..A........",
      "...........",
      "@@@@@.@@...",
      "...........",
      "..a........",
      "...........",
  };
  EXPECT_EQ(solveValid("cbs", test::gridProblem(rows)).costs.soc, 10);
  for (const std::string shape : {"disc:0.8", "box:2x2"}) {
    Problem p = test::gridProblem(rows);
    setShapes(p, {shape});
    EXPECT_EQ(solveValid("cbs", p).costs.soc, 18) << shape;
    EXPECT_EQ(solveValid("pp", p).costs.soc, 18) << shape;
  }
  // A unit box fits the one-cell gap exactly (touching the wall is no collision).
  Problem unit = test::gridProblem(rows);
  setShapes(unit, {"box:1x1"});
  EXPECT_EQ(solveValid("cbs", unit).costs.soc, 10);
}

// Random tiny rooms with 2-3 agents of the given shapes; CBS against the exhaustive search.
void compareWithBruteForce(const std::vector<std::string>& shapes, int seed, int rounds,
                           int width, int height, int obstacles) {
  std::mt19937 rng(seed);
  int compared = 0, interacting = 0;
  for (int round = 0; round < 10 * rounds && compared < rounds; ++round) {
    GridMap map(width, height);
    std::uniform_int_distribution<int> cx(0, width - 1), cy(0, height - 1);
    for (int k = 0; k < obstacles; ++k) map.setBlocked(cx(rng), cy(rng), true);
    auto grid = std::make_shared<const Grid>(map, 4);
    Problem p = makeGridProblem(grid, std::vector<Agent>(shapes.size()));
    setShapes(p, shapes);
    test::LargeAgentOracle oracle(p);
    // Random sources and targets where each shape can rest, not overlapping each other.
    bool ok = true;
    for (int i = 0; i < p.numAgents() && ok; ++i) {
      for (VertexId* v : {&p.agents[i].start, &p.agents[i].goal}) {
        std::vector<VertexId> choices;
        for (VertexId u = 0; u < p.g().numVertices(); ++u) {
          if (!oracle.usable(i, u, u)) continue;
          bool clash = false;
          for (int j = 0; j < i && !clash; ++j) {
            const VertexId w = v == &p.agents[i].start ? p.agents[j].start : p.agents[j].goal;
            clash = oracle.collide(i, u, u, j, w, w);
          }
          if (!clash) choices.push_back(u);
        }
        if (choices.empty()) {
          ok = false;
          break;
        }
        *v = choices[std::uniform_int_distribution<size_t>(0, choices.size() - 1)(rng)];
      }
    }
    if (!ok) continue;
    const auto best = oracle.optimalSoc();
    if (!best) continue;  // CBS cannot prove that: it would run to its deadline
    // Multi-constraint branching and target reasoning on and off.
    for (const auto& [multi, target] : {std::pair{"on", "on"}, std::pair{"off", "off"},
                                        std::pair{"on", "off"}, std::pair{"off", "on"}}) {
      auto cbs = makeSolver("cbs");
      cbs->setParam("multi_constraint", multi);
      cbs->setParam("large_target", target);
      const SolveResult r = cbs->solve(p, Deadline::in(2));
      ASSERT_EQ(r.status, SolveStatus::Solved) << "round " << round << ": " << r.message;
      EXPECT_EQ(r.costs.soc, *best) << "round " << round << ", multi_constraint " << multi
                                    << ", large_target " << target;
      EXPECT_TRUE(geometry::validateShapedPlan(p, r.plan).valid) << "round " << round;
    }
    auto pp = makeSolver("pp");
    const SolveResult q = pp->solve(p, Deadline::in(2));
    if (q.status == SolveStatus::Solved) {
      EXPECT_TRUE(geometry::validateShapedPlan(p, q.plan).valid) << "pp, round " << round;
      EXPECT_GE(q.costs.soc, *best);
    }
    ++compared;
    // Whether the agents got in each other's way: the optimum exceeds their lone optima.
    int alone = 0;
    for (int i = 0; i < p.numAgents(); ++i) {
      Problem one = p;
      one.agents = {p.agents[i]};
      alone += *test::LargeAgentOracle(one).optimalSoc();
    }
    interacting += *best > alone;
  }
  EXPECT_EQ(compared, rounds) << "too few instances could be compared";
  EXPECT_GE(interacting, 1) << "no instance made the agents interact";
}

TEST_F(LargeAgents, CbsIsOptimalForBoxes) { compareWithBruteForce({"box:2x2", "box:2x2"}, 1, 8, 6, 6, 2); }

TEST_F(LargeAgents, CbsIsOptimalForDiscs) {
  compareWithBruteForce({"disc:0.8", "disc:0.8"}, 2, 8, 7, 6, 1);
}

TEST_F(LargeAgents, CbsIsOptimalForMixedShapes) {
  // A disc, a rotated rectangle and a triangle.
  compareWithBruteForce({"disc:0.6", "box:1.4x0.7@0.5", "polygon:-0.7,-0.4;0.6,-0.5;0.2,0.7"}, 3,
                        4, 6, 5, 3);
}

// A unit box, an unshaped disc (a radius: lib's DiscFootprints rules) and a point.
TEST_F(LargeAgents, CbsIsOptimalForUnitBoxesDiscsAndPoints) {
  compareWithBruteForce({"box:1x1", "radius:0.45", ""}, 4, 3, 5, 5, 3);
}

TEST_F(LargeAgents, FootprintTableListsExactlyTheCollidingActions) {
  // collidingActions (used by pp) against collide (used by cbs), both from the same table,
  // and against the validator-backed oracle.
  Problem p = crossingRoom();
  setShapes(p, {"box:2x2", "polygon:-0.7,-0.4;0.6,-0.5;0.2,0.7"});
  FootprintTable table = FootprintTable(p, makeFootprintGeometry(p));
  test::LargeAgentOracle oracle(p);
  const Grid& grid = *p.grid;
  const VertexId b = grid.vertexAt(3, 2), b2 = grid.vertexAt(4, 2);
  std::vector<GridAction> hits;
  table.collidingActions(table.footprintOf(0), table.footprintOf(1), {b, b2}, hits);
  int expected = 0;
  for (VertexId u = 0; u < p.g().numVertices(); ++u) {
    std::vector<VertexId> to{u};
    for (const Edge& e : p.g().neighbors(u)) to.push_back(e.to);
    for (VertexId v : to) {
      if (!table.usableVertex(table.footprintOf(0), u) || !table.usableVertex(table.footprintOf(0), v))
        continue;
      const bool hit = oracle.collide(0, u, v, 1, b, b2);
      EXPECT_EQ(table.collide(table.footprintOf(0), {u, v}, table.footprintOf(1), {b, b2}), hit);
      const bool listed = std::any_of(hits.begin(), hits.end(), [&](const GridAction& a) {
        return a.from == u && a.to == v;
      });
      EXPECT_EQ(listed, hit) << u << " -> " << v;
      expected += hit;
    }
  }
  EXPECT_GT(expected, 5);
}

TEST_F(LargeAgents, ConflictsBranchAsTheModelSays) {
  Problem p = crossingRoom();
  setShapes(p, {"box:2x2", "box:2x2"});
  const FootprintTable table(p, makeFootprintGeometry(p));
  const Grid& g = *p.grid;
  auto v = [&](int x, int y) { return g.vertexAt(x, y); };
  const int fa = table.footprintOf(0), fb = table.footprintOf(1);  // equal shapes: one footprint
  // a rests at its target (3, 2) from t = 0; b reaches (2, 1) at t = 1, overlapping it.
  const DiscretePath pa{v(3, 2)}, pb{v(1, 1), v(2, 1), v(3, 1)};
  ConflictPtr plain = largeAgentConflict(table, 0, pa, 1, pb, false, false);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->t, 1);
  ASSERT_EQ(plain->branches.size(), 2u);
  EXPECT_EQ(plain->branches[0].size(), 1u);
  EXPECT_EQ(plain->branches[0][0].kind, Constraint::Kind::Vertex);
  EXPECT_EQ(plain->branches[1][0].to, v(2, 1));
  // Target reasoning: a's cost must exceed 1, or b keeps off all 9 cells around (3, 2)
  // (the 2 x 2 boxes overlap when both |dx| < 2 and |dy| < 2) from t = 1 on.
  ConflictPtr target = largeAgentConflict(table, 0, pa, 1, pb, false, true);
  ASSERT_TRUE(target && target->target);
  EXPECT_EQ(target->branches[0].size(), 1u);
  EXPECT_EQ(target->branches[0][0].kind, Constraint::Kind::Unfinished);
  EXPECT_EQ(target->branches[0][0].t, 1);
  EXPECT_EQ(target->branches[1].size(), 9u);
  for (const Constraint& c : target->branches[1]) {
    EXPECT_EQ(c.kind, Constraint::Kind::VertexFrom);
    EXPECT_EQ(c.agent, 1);
    EXPECT_TRUE(table.restingOverlap(fa, v(3, 2), fb, c.to));
  }
  // Multi-constraint: every constraint of one child collides with every one of the other.
  const DiscretePath qa{v(1, 2), v(2, 2), v(3, 2)}, qb{v(4, 3), v(4, 2), v(4, 1)};
  ConflictPtr multi = largeAgentConflict(table, 0, qa, 1, qb, true, false);
  ASSERT_TRUE(multi);
  EXPECT_GT(multi->branches[0].size() + multi->branches[1].size(), 2u);
  for (const Constraint& x : multi->branches[0])
    for (const Constraint& y : multi->branches[1]) {
      EXPECT_EQ(x.t, y.t);
      const bool resting = x.kind == Constraint::Kind::Vertex;
      const GridAction ax = resting ? GridAction{x.to, x.to} : GridAction{x.from, x.to};
      const GridAction ay = resting ? GridAction{y.to, y.to} : GridAction{y.from, y.to};
      EXPECT_TRUE(table.collide(fa, ax, fb, ay));
    }
}

TEST_F(LargeAgents, BranchesForcedByTheCheapestPathsAreCardinal) {
  // Box A's only 4-step path from (1, 2) to (5, 2) runs straight along y = 2.
  Problem p = crossingRoom();
  setShapes(p, {"box:2x2", "box:2x2"});
  const FootprintTable table(p, makeFootprintGeometry(p));
  const StepGraph& g = table.usableGraph(table.footprintOf(0));
  const Grid& grid = *p.grid;
  auto v = [&](int x, int y) { return grid.vertexAt(x, y); };
  ConstraintTable none(p.g().numVertices());
  const std::vector<int> steps = stepsToTarget(g, p.agents[0].goal);
  const Mdd mdd = buildMdd(g, p.agents[0].start, p.agents[0].goal, 4, steps, none, AtTarget::Stay);
  ASSERT_EQ(mdd.depth(), 4);
  EXPECT_TRUE(largeBranchForced(g, mdd, {Constraint::vertex(0, v(2, 2), 1)}));
  EXPECT_FALSE(largeBranchForced(g, mdd, {Constraint::vertex(0, v(2, 1), 1)}));
  EXPECT_TRUE(largeBranchForced(g, mdd, {Constraint::edge(0, v(1, 2), v(2, 2), 1)}));
  EXPECT_FALSE(largeBranchForced(g, mdd, {Constraint::edge(0, v(1, 2), v(1, 2), 1)}));
  EXPECT_TRUE(largeBranchForced(g, mdd, {Constraint::vertex(0, v(5, 2), 9)}));  // resting
  EXPECT_TRUE(largeBranchForced(g, mdd, {Constraint::unfinished(0, 4)}));
  EXPECT_FALSE(largeBranchForced(g, mdd, {Constraint::unfinished(0, 3)}));
  EXPECT_TRUE(largeBranchForced(g, mdd, {Constraint::vertexFrom(0, v(4, 2), 2),
                                         Constraint::vertexFrom(0, v(3, 2), 2)}));
  EXPECT_FALSE(largeBranchForced(g, mdd, {Constraint::vertexFrom(0, v(4, 1), 2)}));
}

TEST_F(LargeAgents, PrioritizedPlansAvoidEarlierShapes) {
  Problem p = test::gridProblem({
      "..........",
      ".A......b.",
      "..........",
      "..........",
      ".C......d.",
      "..........",
      "..........",
      ".c......D.",
      ".B......a.",
      "..........",
  });
  setShapes(p, {"box:2x2", "disc:0.8", "box:1.5x0.8@0.4", "polygon:-0.7,-0.4;0.6,-0.5;0.2,0.7"});
  const SolveResult pp = solveValid("pp", p);
  const SolveResult cbs = solveValid("cbs", p);
  ASSERT_EQ(cbs.status, SolveStatus::Solved);
  EXPECT_LE(cbs.costs.soc, pp.costs.soc);
}

TEST_F(LargeAgents, InfeasibleWhenAShapeDoesNotFit) {
  Problem p = crossingRoom();
  setShapes(p, {"box:4x4", "box:2x2"});  // a 4 x 4 box at (1, 2) reaches out of the map
  const SolveResult r = solve("cbs", p);
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_NE(r.message.find("agent 0 (box:4x4) cannot rest at its source (1, 2)"), std::string::npos)
      << r.message;
  Problem q = crossingRoom();
  test::setAgent(q, 1, 2, 1, 3, 3);  // sources one cell apart diagonally
  setShapes(q, {"disc:0.8", "disc:0.8"});
  EXPECT_EQ(solve("pp", q).status, SolveStatus::Infeasible);
  EXPECT_NE(solve("pp", q).message.find("agents 0 and 1 overlap at their sources"),
            std::string::npos);
}

TEST_F(LargeAgents, RefusedWhereTheModelDoesNotApply) {
  Problem p = crossingRoom();
  setShapes(p, {"box:2x2", "box:2x2"});
  for (const std::string solver : {"icbs", "cbsh", "icts", "joint-astar"}) {
    const SolveResult r = solve(solver, p);
    EXPECT_EQ(r.status, SolveStatus::Error) << solver;
    EXPECT_NE(r.message.find(solver + " plans point agents only"), std::string::npos) << r.message;
  }
  Problem disappear = p;
  disappear.rules.atTarget = AtTarget::Disappear;
  Problem fast = p;
  fast.agents[1].speed = 2;
  Problem eight = makeGridProblem(std::make_shared<const Grid>(p.grid->map(), 8), p.agents);
  for (const std::string solver : {"cbs", "pp"}) {
    for (const auto& [q, why] : {std::pair{&disappear, "stay-at-target only"},
                                 std::pair{&fast, "needs speed 1"},
                                 std::pair{&eight, "4-neighbour grids only"}}) {
      const SolveResult r = solve(solver, *q);
      EXPECT_EQ(r.status, SolveStatus::Error) << solver << " " << why;
      EXPECT_NE(r.message.find(why), std::string::npos) << r.message;
    }
  }
}

// `mapf solve --shape` reaches cbs and pp, and their plans pass `mapf validate --shape`.
TEST(ToolLargeAgents, SolvePlansTheShapeAndValidateAccepts) {
  const std::string problem =
      "-m tests/data/large_agents/room-10-10.map -a tests/data/large_agents/room-10-10.scen -k 4";
  const std::string plan = mapf::testing::scratchPath("large_agents_plan.json");
  for (const std::string solver : {"cbs", "pp"}) {
    const auto s = testing::runTool("solve --solver " + solver + " " + problem +
                                        " --shape box:2x2 --plan " + plan,
                                    "large_solve_" + solver);
    ASSERT_EQ(s.exitCode, 0) << s.out << s.err;
    const auto v = testing::runTool("validate " + problem + " --shape box:2x2 --plan " + plan,
                                    "large_validate_" + solver);
    EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("valid: yes"), std::string::npos) << v.out;
  }
  // The plan of point agents (the old behaviour of --shape) is caught by the validator.
  const auto s = testing::runTool("solve --solver cbs " + problem + " --plan " + plan, "large_pts");
  ASSERT_EQ(s.exitCode, 0) << s.err;
  const auto v = testing::runTool("validate " + problem + " --shape box:2x2 --plan " + plan,
                                  "large_pts_validate");
  EXPECT_EQ(v.exitCode, 1) << v.out;
  // A shaped agent reaches icbs as a refusal, not as a point plan.
  const auto r = testing::runTool("solve --solver icbs " + problem + " --shape box:2x2", "large_icbs");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE((r.out + r.err).find("icbs plans point agents only"), std::string::npos) << r.out << r.err;
}

}  // namespace
}  // namespace mapf
