#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <mapf/io/grid_problem.hpp>
#include "io_test_util.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"
#include <mapf/search/distance_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/cbs_corridor_reasoning.hpp>
#include <mapf/solvers/cbs_generalized_rectangle.hpp>
#include <mapf/solvers/cbs_rectangle_reasoning.hpp>
#include <mapf/solvers/cbsh_vertex_cover.hpp>
#include <mapf/solvers/joint_state_search.hpp>
#include <mapf/solvers/solver.hpp>
#include "tiny_grids.hpp"

using namespace mapf;
using mapf::testing::benchmarkData;

namespace {

using Params = std::vector<std::pair<std::string, std::string>>;

struct Config {
  std::string solver;
  Params params;
  std::string label() const {
    std::string s = solver;
    for (const auto& [k, v] : params) s += " " + k + "=" + v;
    return s;
  }
};

std::vector<Config> configs() {
  std::vector<Config> out;
  out.push_back({"cbs", {}});
  const char* onOff[] = {"on", "off"};
  for (const char* bypass : onOff)
    for (const char* target : onOff)
      for (const char* rectangle : onOff)
        out.push_back(
            {"icbs", {{"bypass", bypass}, {"target", target}, {"rectangle", rectangle}}});
  for (const char* h : {"cg", "dg", "wdg"})
    for (const char* target : onOff)
      for (const char* rectangle : onOff)
        out.push_back({"cbsh", {{"heuristic", h}, {"target", target}, {"rectangle", rectangle}}});
  out.push_back({"cbsh", {{"bypass", "off"}}});
  for (const char* h : {"dg", "wdg"}) out.push_back({"cbsh", {{"heuristic", h}, {"triples", "off"}}});
  for (const char* target : onOff)
    out.push_back({"cbsh", {{"target", target}, {"rectangle", "generalized"}}});
  out.push_back({"icbs", {{"rectangle", "generalized"}}});
  // corridor reasoning is on by default in every configuration above
  for (const char* rectangle : onOff)
    out.push_back({"cbsh", {{"corridor", "off"}, {"rectangle", rectangle}}});
  out.push_back({"icbs", {{"corridor", "off"}, {"target", "off"}}});
  for (const char* h : {"cg", "wdg"})
    for (const char* target : onOff)
      out.push_back({"cbsh", {{"heuristic", h}, {"disjoint", "on"}, {"target", target}}});
  out.push_back({"icbs", {{"disjoint", "on"}}});
  out.push_back({"icbs", {{"disjoint", "on"}, {"bypass", "off"}, {"rectangle", "off"}}});
  out.push_back({"icts", {}});
  out.push_back({"icts", {{"pairwise", "off"}}});
  return out;
}

SolveResult solveWith(const Config& c, const Problem& p, double seconds) {
  registerBuiltinSolvers();
  std::unique_ptr<Solver> s = makeSolver(c.solver);
  EXPECT_TRUE(s) << c.solver;
  for (const auto& [k, v] : c.params) s->setParam(k, v);
  return s->solve(p, Deadline::in(seconds));
}

// Every configuration against the joint-state brute force on random small instances.
void compareWithBruteForce(AtTarget atTarget, Objective objective, unsigned seed) {
  std::mt19937 rng(seed);
  int compared = 0;
  const std::vector<Config> all = configs();
  for (const ConflictSet& forbid : test::allClosedConflictSets()) {
    Rules rules;
    rules.forbidden = forbid;
    rules.atTarget = atTarget;
    rules.objective = objective;
    for (int k = 0; k < 4; ++k) {
      const int agents = 2 + k % 3;
      const int w = 3 + k % 2, h = 3 + (k / 2) % 2;
      Problem p = test::randomGridProblem(rng, w, h, (w * h) / 5, agents, rules);
      const std::string what = "forbid=" + forbid.toString() + " at_target=" +
                               atTargetName(atTarget) + " objective=" + objectiveName(objective) +
                               " instance " + std::to_string(k);
      const SolveResult best = solveJointState(p, Deadline::in(1), 200'000);
      if (best.status != SolveStatus::Solved) continue;
      const bool ictsSupports = objective == Objective::SumOfCosts &&
                                atTarget == AtTarget::Stay &&
                                !forbid.forbids(ConflictKind::Following) &&
                                !forbid.forbids(ConflictKind::Cycle);
      for (const Config& c : all) {
        const SolveResult r = solveWith(c, p, 0.3);
        if (c.solver == "icts" && !ictsSupports) {
          EXPECT_EQ(r.status, SolveStatus::Error) << what;  // refused, with a message
          EXPECT_NE(r.message.find("icts"), std::string::npos) << what;
          continue;
        }
        if (r.status == SolveStatus::Timeout) continue;  // plain CBS on a rare hard case
        ASSERT_EQ(r.status, SolveStatus::Solved) << what << " " << c.label() << ": " << r.message;
        const test::PlanCheck check = test::checkPlan(p, r.plan);
        EXPECT_TRUE(check.valid()) << what << " " << c.label() << ": " << check.problems;
        EXPECT_EQ(check.costs.value(objective), best.costs.value(objective))
            << what << " " << c.label();
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 100);
}

}  // namespace

TEST(SolversIcbsCbsh, MatchBruteForceStaySoc) {
  compareWithBruteForce(AtTarget::Stay, Objective::SumOfCosts, 11);
}
TEST(SolversIcbsCbsh, MatchBruteForceDisappearSoc) {
  compareWithBruteForce(AtTarget::Disappear, Objective::SumOfCosts, 12);
}
TEST(SolversIcbsCbsh, MatchBruteForceStayMakespan) {
  compareWithBruteForce(AtTarget::Stay, Objective::Makespan, 13);
}
TEST(SolversIcbsCbsh, MatchBruteForceDisappearMakespan) {
  compareWithBruteForce(AtTarget::Disappear, Objective::Makespan, 14);
}

// Every configuration agrees with CBS on the sum of costs of the instances make(k),
// k < instances (those CBS solves within 1 s), and every plan is valid; at least 40 runs.
void agreeWithCbs(int instances, const std::function<Problem(int)>& make) {
  int compared = 0;
  for (int k = 0; k < instances; ++k) {
    Problem p = make(k);
    const SolveResult ref = solveWith({"cbs", {}}, p, 1.0);
    if (ref.status != SolveStatus::Solved) continue;
    for (const Config& c : configs()) {
      const SolveResult r = solveWith(c, p, 1.0);
      if (r.status == SolveStatus::Timeout) continue;
      ASSERT_EQ(r.status, SolveStatus::Solved) << c.label() << ": " << r.message;
      EXPECT_TRUE(test::checkPlan(p, r.plan).valid()) << c.label();
      EXPECT_EQ(r.costs.soc, ref.costs.soc) << c.label() << " instance " << k;
      ++compared;
    }
  }
  EXPECT_GE(compared, 40);
}

// Denser random instances under the default rules: every configuration agrees with CBS.
TEST(SolversIcbsCbsh, AgreeWithCbsOnDenserGrids) {
  std::mt19937 rng(21);
  agreeWithCbs(12, [&](int k) { return test::randomGridProblem(rng, 6, 6, 6, 5 + k % 4, Rules{}); });
}

TEST(SolversIcbsCbsh, WeightedVertexCover) {
  EXPECT_EQ(minWeightedVertexCover(3, {}), 0);
  EXPECT_EQ(minWeightedVertexCover(2, {{0, 1, 3}}), 3);
  // triangle of unit edges: two vertices
  EXPECT_EQ(minWeightedVertexCover(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}), 2);
  // star: the centre covers all
  EXPECT_EQ(minWeightedVertexCover(4, {{0, 1, 2}, {0, 2, 2}, {0, 3, 2}}), 2);
  // path a-b-c with weights 2 and 1: x_b = 2
  EXPECT_EQ(minWeightedVertexCover(3, {{0, 1, 2}, {1, 2, 1}}), 2);
  // two components add up
  EXPECT_EQ(minWeightedVertexCover(5, {{0, 1, 1}, {2, 3, 2}, {3, 4, 2}}), 3);
  // triangle 1,2,2: x = (0,1,1)? 0-1 needs 1, 1-2 needs 2, 0-2 needs 2 -> (1,0,... ) = 3
  EXPECT_EQ(minWeightedVertexCover(3, {{0, 1, 1}, {1, 2, 2}, {0, 2, 2}}), 3);
}

TEST(SolversIcbsCbsh, MddOfACorridorAndAnOpenGrid) {
  // a corridor: one path, every level a single vertex
  Problem line = test::gridProblem({"A..a"});
  StepGraph g(line.g());
  ConstraintTable ct(line.g().numVertices());
  const VertexId s = line.agents[0].start, t = line.agents[0].goal;
  const std::vector<int> h = stepsToTarget(g, t);
  Mdd m = buildMdd(g, s, t, 3, h, ct, AtTarget::Stay);
  ASSERT_EQ(m.depth(), 3);
  for (int k = 0; k <= 3; ++k) EXPECT_NE(m.singleton(k), kNoVertex);
  EXPECT_EQ(m.singleton(7), t);  // stays at the target
  // one step more: a wait anywhere, levels widen
  Mdd m4 = buildMdd(g, s, t, 4, h, ct, AtTarget::Stay);
  ASSERT_EQ(m4.depth(), 4);
  EXPECT_EQ(m4.levels[1].size(), 2u);
  // a vertex constraint on the only path: no MDD of that cost
  ConstraintTable blocked(line.g().numVertices());
  blocked.add(Constraint::vertex(0, m.levels[1][0], 1));
  EXPECT_TRUE(buildMdd(g, s, t, 3, h, blocked, AtTarget::Stay).levels.empty());
  // a 2x2 open square from corner to corner: two paths, the middle level has two vertices
  Problem sq = test::gridProblem({"A.", ".a"});
  StepGraph g2(sq.g());
  ConstraintTable ct2(sq.g().numVertices());
  Mdd m2 = buildMdd(g2, sq.agents[0].start, sq.agents[0].goal, 2,
                    stepsToTarget(g2, sq.agents[0].goal), ct2, AtTarget::Stay);
  ASSERT_EQ(m2.depth(), 2);
  EXPECT_EQ(m2.levels[1].size(), 2u);
  EXPECT_EQ(m2.singleton(1), kNoVertex);
}

TEST(SolversIcbsCbsh, UnknownHeuristicIsRefusedWhenSet) {
  registerBuiltinSolvers();
  std::unique_ptr<Solver> s = makeSolver("cbsh");
  EXPECT_THROW(s->setParam("heuristic", "xyz"), std::invalid_argument);
  EXPECT_EQ(s->param("heuristic"), "wdg");
}

// Sum of costs against the published optima (vertex, edge, swapping forbidden, stay at
// target): rows with at most 20 agents of scenario 1.
TEST(SolversIcbsCbsh, MatchPublishedOptimaOnMovingAiSample) {
  const std::string data = benchmarkData("");
  std::ifstream csv(data + "reference/svancaj_sat_optimal_soc_movingai.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);  // header
  std::map<std::string, std::shared_ptr<const Grid>> grids;
  int checked = 0;
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string map, scen, agents, lowerBound, optimum;
    std::getline(fields, map, ',');
    std::getline(fields, scen, ',');
    std::getline(fields, agents, ',');
    std::getline(fields, lowerBound, ',');
    std::getline(fields, optimum, ',');
    const int k = std::stoi(agents);
    const bool sampled = scen.find("-random-1.") != std::string::npos;
    if (k > 20 || !sampled) continue;
    auto& grid = grids[map];
    if (!grid) grid = loadGrid(data + "movingai/maps/" + map + ".map");
    const std::string scenPath = data + "movingai/scen-random/" + scen;
    const Problem p = makeGridProblem(
        grid, agentsFromScenario(*grid, readMovingAiScenario(scenPath), scenPath, k));
    for (const Config& c : {Config{"icbs", {}}, Config{"cbsh", {}}}) {
      const SolveResult r = solveWith(c, p, 30);
      ASSERT_EQ(r.status, SolveStatus::Solved) << scen << " " << k << " " << c.label();
      EXPECT_EQ(r.costs.soc, std::stod(optimum)) << scen << " " << k << " " << c.label();
      EXPECT_TRUE(test::checkPlan(p, r.plan).valid()) << scen << " " << k;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 12);  // 5, 10, 15 and 20 agents on brc202d, den520d, ost003d
}

// Rectangle reasoning on an open grid where two agents cross: the barriers replace the vertex
// conflict, and every configuration keeps the optimum of CBS.
TEST(SolversIcbsCbsh, RectangleConflictOnAnOpenGrid) {
  // A goes right to a, B goes up to b: their Manhattan paths cross inside the 5x5 square
  Problem p = test::gridProblem({"....b",
                                 ".....",
                                 "A...a",
                                 ".....",
                                 "....B"});
  const SolveResult ref = solveWith({"cbs", {}}, p, 2);
  ASSERT_EQ(ref.status, SolveStatus::Solved);
  for (const Config& c : configs()) {
    const SolveResult r = solveWith(c, p, 2);
    ASSERT_EQ(r.status, SolveStatus::Solved) << c.label();
    EXPECT_EQ(r.costs.soc, ref.costs.soc) << c.label();
    EXPECT_TRUE(test::checkPlan(p, r.plan).valid()) << c.label();
  }
}

// Open grids make many Manhattan-optimal crossings (rectangle conflicts): all agree with CBS.
TEST(SolversIcbsCbsh, AgreeWithCbsOnOpenGrids) {
  std::mt19937 rng(33);
  int compared = 0;
  for (int k = 0; k < 10; ++k) {
    Problem p = test::randomGridProblem(rng, 7, 7, k % 3, 6 + k % 3, Rules{});
    const SolveResult ref = solveWith({"cbs", {}}, p, 1.0);
    if (ref.status != SolveStatus::Solved) continue;
    for (const Config& c : configs()) {
      const SolveResult r = solveWith(c, p, 1.0);
      if (r.status == SolveStatus::Timeout) continue;
      ASSERT_EQ(r.status, SolveStatus::Solved) << c.label() << ": " << r.message;
      EXPECT_TRUE(test::checkPlan(p, r.plan).valid()) << c.label();
      EXPECT_EQ(r.costs.soc, ref.costs.soc) << c.label() << " instance " << k;
      ++compared;
    }
  }
  EXPECT_GE(compared, 40);
}

TEST(SolversIcbsCbsh, RectangleBarriers) {
  Problem p = test::gridProblem({".....", ".....", ".....", ".....", "....."});
  const Grid& g = *p.grid;
  auto at = [&](int x, int y) { return g.vertexAt(x, y); };
  // agent 0 from (0,1) right then down to (4,3); agent 1 from (1,0) down then right to (3,4)
  const DiscretePath pa = {at(0, 1), at(1, 1), at(2, 1), at(3, 1), at(4, 1), at(4, 2), at(4, 3)};
  const DiscretePath pb = {at(1, 0), at(1, 1), at(1, 2), at(1, 3), at(1, 4), at(2, 4), at(3, 4)};
  ConflictPtr c = rectangleConflict(g, 0, pa, 1, pb, 1);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->rectangle);
  ASSERT_EQ(c->branches.size(), 2u);
  // agent 0: the far column x = 3, rows 1..3, at its Manhattan times 3, 4, 5
  ASSERT_EQ(c->branches[0].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c->branches[0][k].agent, 0);
    EXPECT_EQ(c->branches[0][k].to, at(3, 1 + k));
    EXPECT_EQ(c->branches[0][k].t, 3 + k);
  }
  // agent 1: the far row y = 3, columns 1..3, at times 3, 4, 5
  ASSERT_EQ(c->branches[1].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c->branches[1][k].agent, 1);
    EXPECT_EQ(c->branches[1][k].to, at(1 + k, 3));
    EXPECT_EQ(c->branches[1][k].t, 3 + k);
  }
  // a path with a wait is not Manhattan-optimal: no rectangle
  DiscretePath waits = pa;
  waits.insert(waits.begin(), pa.front());
  EXPECT_FALSE(rectangleConflict(g, 0, waits, 1, pb, 2));
  // opposite directions: no rectangle
  DiscretePath back(pb.rbegin(), pb.rend());
  EXPECT_FALSE(rectangleConflict(g, 0, pa, 1, back, 1));
}

namespace {

// Two agents cross a corridor of degree-2 cells in opposite directions: one of them has to
// wait until the other is through.
Problem corridorCrossing() {
  return test::gridProblem({"A.@@@@@@@.B",
                            "...........",
                            "b.@@@@@@@.a"});
}

}  // namespace

TEST(SolversIcbsCbsh, CorridorOfDegreeTwoCells) {
  Problem p = corridorCrossing();
  StepGraph g(p.g());
  CorridorReasoning cr(g);
  const Grid& grid = *p.grid;
  EXPECT_TRUE(cr.inner(grid.vertexAt(5, 1)));
  EXPECT_FALSE(cr.inner(grid.vertexAt(1, 1)));  // three neighbours: an end
  const std::vector<VertexId> chain = cr.corridorThrough(grid.vertexAt(5, 1));
  ASSERT_EQ(chain.size(), 9u);  // the ends (1,1) and (9,1) and the 7 cells between
  EXPECT_TRUE(chain.front() == grid.vertexAt(1, 1) || chain.front() == grid.vertexAt(9, 1));
  EXPECT_TRUE(chain.back() == grid.vertexAt(1, 1) || chain.back() == grid.vertexAt(9, 1));
  EXPECT_TRUE(cr.corridorThrough(grid.vertexAt(1, 1)).empty());  // not inner
  // the corner (0,0) is inner too: its chain runs from (0,1) to (1,1)
  EXPECT_EQ(cr.corridorThrough(grid.vertexAt(0, 0)).size(), 4u);
  // a ring of degree-2 cells has no ends: no corridor
  Problem ring = test::gridProblem({"A..", ".@.", "..a"});
  StepGraph rg(ring.g());
  CorridorReasoning rr(rg);
  EXPECT_TRUE(rr.inner(ring.grid->vertexAt(1, 0)));
  EXPECT_TRUE(rr.corridorThrough(ring.grid->vertexAt(1, 0)).empty());
}

// The corridor split replaces the vertex conflict; the range constraints are the ones of the
// theory: agent 0 enters at (1,1) and leaves at (9,1) (k = 8), agent 1 the other way.
TEST(SolversIcbsCbsh, CorridorConflictRanges) {
  Problem p = corridorCrossing();
  StepGraph g(p.g());
  CorridorReasoning cr(g);
  const Grid& grid = *p.grid;
  auto at = [&](int x, int y) { return grid.vertexAt(x, y); };
  DiscretePath pa, pb;
  pa.push_back(at(0, 0));
  pb.push_back(at(10, 0));
  for (int x = 0; x <= 10; ++x) pa.push_back(at(x, 1));
  for (int x = 10; x >= 0; --x) pb.push_back(at(x, 1));
  pa.push_back(at(10, 2));
  pb.push_back(at(0, 2));
  // they meet at (5,1) at t = 6
  ASSERT_EQ(pa[6], at(5, 1));
  ASSERT_EQ(pb[6], at(5, 1));
  Conflict c;
  c.kind = ConflictKind::Vertex;
  c.t = 6;
  c.agents = {0, 1};
  c.branches = {{Constraint::vertex(0, at(5, 1), 6)}, {Constraint::vertex(1, at(5, 1), 6)}};
  auto none = [](int, ConstraintTable& t) { t.clear(); };
  ConflictPtr r = cr.find(c, pa, pb, true, none, *std::make_unique<SpaceTimeAStar>(g),
                          Deadline::in(5));
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->corridor);
  ASSERT_EQ(r->branches.size(), 2u);
  // earliest arrivals: agent 0 at (9,1) at 10, agent 1 at (1,1) at 10; no way around, so
  // the ranges end at 10 + 8 = 18
  const Constraint& k0 = r->branches[0].at(0);
  const Constraint& k1 = r->branches[1].at(0);
  EXPECT_EQ(k0.kind, Constraint::Kind::Range);
  EXPECT_EQ(k0.agent, 0);
  EXPECT_EQ(k0.to, at(9, 1));
  EXPECT_EQ(k0.t0, 0);
  EXPECT_EQ(k0.t, 18);
  EXPECT_EQ(k1.agent, 1);
  EXPECT_EQ(k1.to, at(1, 1));
  EXPECT_EQ(k1.t, 18);
  // a conflict outside the corridor is not a corridor conflict
  Conflict outside = c;
  outside.t = 1;
  DiscretePath qa = {at(0, 0), at(0, 1)}, qb = {at(0, 2), at(0, 1)};
  EXPECT_FALSE(cr.find(outside, qa, qb, true, none, *std::make_unique<SpaceTimeAStar>(g),
                       Deadline::in(5)));
}

// A head-on crossing of one edge in the open (a pseudo-corridor): agent 0 goes on from the
// conflict vertex v = (3,1) to w = (4,1), where agent 1 came from. Ranges: agent 0 may not be
// at w until min(t' - 1, t_1 + 1) = min(6 - 1, 3 + 1) = 4, agent 1 not at v until
// min(5 - 1, 4 + 1) = 4 (t' avoids the edge into the exit: a detour over row 0).
TEST(SolversIcbsCbsh, PseudoCorridorRanges) {
  Problem p = test::gridProblem({".......", "A.....B", "......."});
  StepGraph g(p.g());
  CorridorReasoning cr(g);
  auto at = [&](int x, int y) { return p.grid->vertexAt(x, y); };
  DiscretePath pa, pb;
  for (int x = 0; x <= 6; ++x) pa.push_back(at(x, 1));
  for (int x = 6; x >= 0; --x) pb.push_back(at(x, 1));
  Conflict c;
  c.kind = ConflictKind::Vertex;
  c.t = 3;
  c.agents = {0, 1};
  c.branches = {{Constraint::vertex(0, at(3, 1), 3)}, {Constraint::vertex(1, at(3, 1), 3)}};
  auto none = [](int, ConstraintTable& t) { t.clear(); };
  SpaceTimeAStar search(g);
  ConflictPtr r = cr.find(c, pa, pb, true, none, search, Deadline::in(5));
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->corridor);
  const Constraint& k0 = r->branches.at(0).at(0);
  const Constraint& k1 = r->branches.at(1).at(0);
  EXPECT_EQ(k0.agent, 0);
  EXPECT_EQ(k0.to, at(4, 1));
  EXPECT_EQ(k0.t, 4);
  EXPECT_EQ(k1.agent, 1);
  EXPECT_EQ(k1.to, at(3, 1));
  EXPECT_EQ(k1.t, 4);
  // agents that do not cross head-on (agent 1 waits at v): no split
  DiscretePath waits = {at(3, 0), at(3, 0), at(3, 0), at(3, 1), at(3, 1)};
  EXPECT_FALSE(cr.find(c, pa, waits, true, none, search, Deadline::in(5)));
}

namespace {
// `r` solved with the reference's sum of costs, and its plan passes the validator.
void expectOptimalAndValid(const Problem& p, const SolveResult& ref, const SolveResult& r,
                           const std::string& what) {
  ASSERT_EQ(r.status, SolveStatus::Solved) << what;
  EXPECT_EQ(r.costs.soc, ref.costs.soc) << what;
  EXPECT_TRUE(test::checkPlan(p, r.plan).valid()) << what;
}
}  // namespace

// Corridor reasoning needs far fewer constraint-tree nodes on the crossing, with the same
// optimum as CBS, and every plan is valid.
TEST(SolversIcbsCbsh, CorridorReasoningExpandsFewerNodes) {
  Problem p = corridorCrossing();
  const SolveResult ref = solveWith({"cbs", {}}, p, 5);
  ASSERT_EQ(ref.status, SolveStatus::Solved);
  for (const char* solver : {"icbs", "cbsh"}) {
    const SolveResult on = solveWith({solver, {{"corridor", "on"}}}, p, 5);
    const SolveResult off = solveWith({solver, {{"corridor", "off"}}}, p, 5);
    expectOptimalAndValid(p, ref, on, solver);
    expectOptimalAndValid(p, ref, off, solver);
    EXPECT_LE(on.stats.expanded, 3) << solver;
    EXPECT_GT(off.stats.expanded, 3 * on.stats.expanded) << solver;
  }
}

// Random instances of narrow maps (many corridors): every switch agrees with CBS.
TEST(SolversIcbsCbsh, AgreeWithCbsOnCorridorMaps) {
  std::mt19937 rng(44);
  agreeWithCbs(10, [&](int k) {
    return test::randomGridProblem(rng, 7, 5, 12 + k % 4, 3 + k % 3, Rules{});
  });
}

// rectangle=start-goal names today's rectangle reasoning: the same search as rectangle=on,
// on open grids where rectangle reasoning changes the search.
TEST(SolversIcbsCbsh, RectangleStartGoalIsOn) {
  std::mt19937 rng(33);
  int changed = 0;
  for (int k = 0; k < 10; ++k) {
    Problem p = test::randomGridProblem(rng, 8, 8, k % 3, 10, Rules{});
    // more crossings kept; no three-agent edges (they also end the rectangles' plateaus)
    const Params noTieBreak = {{"conflict_avoidance", "off"}, {"triples", "off"}};
    auto with = [&](const char* rectangle) {
      Params params = noTieBreak;
      params.push_back({"rectangle", rectangle});
      return solveWith({"cbsh", params}, p, 1);
    };
    const SolveResult on = with("on"), sg = with("start-goal"), off = with("off");
    if (on.status != SolveStatus::Solved) continue;
    ASSERT_EQ(sg.status, SolveStatus::Solved);
    EXPECT_EQ(on.costs.soc, sg.costs.soc);
    EXPECT_EQ(on.stats.generated, sg.stats.generated) << k;
    if (off.stats.generated != on.stats.generated) ++changed;
  }
  EXPECT_GE(changed, 1);
}

namespace {

// A's target lies behind a wall it passes below, so its path is not Manhattan-optimal and the
// start-goal rectangle does not apply; its monotone piece from its start to (4,4) and B's
// straight crossing span the rectangle x, y in [2, 4], where every pair of shortest paths meets.
Problem generalizedRectangleCrossing() {
  return test::gridProblem({"..B..@.",
                            ".....@.",
                            "A....@.",
                            ".....@a",
                            ".......",
                            ".......",
                            "....b.."});
}

}  // namespace

TEST(SolversIcbsCbsh, GeneralizedRectangleBarriers) {
  const Problem p = generalizedRectangleCrossing();
  const Grid& g = *p.grid;
  auto at = [&](int x, int y) { return g.vertexAt(x, y); };
  // A: right along row 2, down to row 4, right to (5,4), up to its target (6,3)
  const DiscretePath pa = {at(0, 2), at(1, 2), at(2, 2), at(3, 2), at(4, 2), at(4, 3),
                           at(4, 4), at(5, 4), at(6, 4), at(6, 3)};
  // B: down to row 1, right to column 4, down to its target (4,6); they meet at (4,2) at 4
  const DiscretePath pb = {at(2, 0), at(2, 1), at(3, 1), at(4, 1), at(4, 2), at(4, 3),
                           at(4, 4), at(4, 5), at(4, 6)};
  EXPECT_FALSE(rectangleConflict(g, 0, pa, 1, pb, 4));  // A is not Manhattan-optimal
  const std::vector<int> da = stepsToTarget(StepGraph(p.g()), p.agents[0].start);
  const std::vector<int> db = stepsToTarget(StepGraph(p.g()), p.agents[1].start);
  ConflictPtr c = generalizedRectangleConflict(g, 0, pa, da, 1, pb, db, 4);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->rectangle);
  ASSERT_EQ(c->branches.size(), 2u);
  // A may not be on the far column x = 4, rows 2..4, at times 4, 5, 6; B not on row 4
  const std::vector<Constraint> barrierA = {Constraint::vertex(0, at(4, 2), 4),
                                            Constraint::vertex(0, at(4, 3), 5),
                                            Constraint::vertex(0, at(4, 4), 6)};
  const std::vector<Constraint> barrierB = {Constraint::vertex(1, at(2, 4), 4),
                                            Constraint::vertex(1, at(3, 4), 5),
                                            Constraint::vertex(1, at(4, 4), 6)};
  auto same = [](const std::vector<Constraint>& x, const std::vector<Constraint>& y) {
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i)
      if (x[i].agent != y[i].agent || x[i].to != y[i].to || x[i].t != y[i].t) return false;
    return true;
  };
  EXPECT_TRUE(same(c->branches[0], barrierA));
  EXPECT_TRUE(same(c->branches[1], barrierB));
  // from behind the wall, at (6,0), shortest paths reach the rectangle from its far sides:
  // with those distances for B the split is not proved valid and no rectangle is made
  const std::vector<int> far = stepsToTarget(StepGraph(p.g()), at(6, 0));
  EXPECT_FALSE(generalizedRectangleConflict(g, 0, pa, da, 1, pb, far, 4));
}

namespace {

// The same situation on a larger open area: A's target (a) is behind the wall x = 7, so A's
// path is not Manhattan-optimal; with B it spans the rectangle x in [3, 6], y in [3, 7].
Problem largerGeneralizedCrossing() {
  return test::gridProblem({"...B...@..",
                            ".......@..",
                            ".......@..",
                            "A......@..",
                            ".......@..",
                            ".......@..",
                            ".......@a.",
                            "..........",
                            "..........",
                            "......b..."});
}

}  // namespace

// ICBS (no heuristic to see the pair's cost rise) splits the crossing vertex by vertex
// without the generalized rectangle (241 expansions when measured) and once with it.
TEST(SolversIcbsCbsh, GeneralizedRectanglesExpandFewerNodes) {
  const Problem p = largerGeneralizedCrossing();
  const SolveResult ref = solveWith({"cbs", {}}, p, 5);
  ASSERT_EQ(ref.status, SolveStatus::Solved);
  for (const char* solver : {"icbs"}) {
    const SolveResult gen =
        solveWith({solver, {{"rectangle", "generalized"}, {"conflict_avoidance", "off"}}}, p, 5);
    const SolveResult sg =
        solveWith({solver, {{"rectangle", "start-goal"}, {"conflict_avoidance", "off"}}}, p, 5);
    expectOptimalAndValid(p, ref, gen, solver);
    expectOptimalAndValid(p, ref, sg, solver);
    EXPECT_LE(gen.stats.expanded, 10) << solver;
    EXPECT_GT(sg.stats.expanded, 10 * gen.stats.expanded) << solver;
  }
}
