#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "plan_check.hpp"
#include "random_instances.hpp"
#include <mapf/search/distance_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/cbsh_dependency.hpp>
#include <mapf/solvers/cbsh_triple_dependency.hpp>
#include <mapf/solvers/cbsh_vertex_cover.hpp>
#include <mapf/solvers/solver.hpp>
#include "tiny_grids.hpp"

using namespace mapf;

namespace {

// The agents' MDDs of their shortest paths on the empty map.
std::vector<Mdd> rootMdds(const Problem& p) {
  StepGraph g(p.g());
  ConstraintTable none(p.g().numVertices());
  std::vector<Mdd> out;
  for (const Agent& a : p.agents) {
    const std::vector<int> h = stepsToTarget(g, a.goal);
    out.push_back(buildMdd(g, a.start, a.goal, h[a.start], h, none, p.rules.atTarget));
  }
  return out;
}

// C (agent 2) rests at the centre, its own target. A's shortest paths (3 steps to a) cross
// the centre or run along the bottom row through b, where B ends after one step. Each pair
// has a conflict-free choice (A along the bottom avoids C, A through the centre avoids B),
// the three have none.
Problem centreProblem(Rules rules = {}) {
  Problem p = test::gridProblem({"...",
                                 "..A",
                                 "abB"},
                                rules);
  test::setAgent(p, 2, 1, 1, 1, 1);
  return p;
}

SolveResult solveWith(const std::string& solver, const Problem& p,
                      const std::vector<std::pair<std::string, std::string>>& params = {}) {
  registerBuiltinSolvers();
  std::unique_ptr<Solver> s = makeSolver(solver);
  for (const auto& [k, v] : params) s->setParam(k, v);
  return s->solve(p, Deadline::in(2.0));
}

}  // namespace

TEST(SolversCbshTriples, ThreeAgentsDependentWherePairsAreNot) {
  Problem p = centreProblem();
  ASSERT_EQ(p.numAgents(), 3);
  StepGraph g(p.g());
  const std::vector<Mdd> m = rootMdds(p);
  EXPECT_FALSE(mddsDependent(g, m[0], m[1], p.rules));
  EXPECT_FALSE(mddsDependent(g, m[0], m[2], p.rules));
  EXPECT_FALSE(mddsDependent(g, m[1], m[2], p.rules));
  // in every order of the three
  EXPECT_TRUE(mddsTripleDependent(m[0], m[1], m[2], p.rules));
  EXPECT_TRUE(mddsTripleDependent(m[2], m[0], m[1], p.rules));
  EXPECT_TRUE(mddsTripleDependent(m[1], m[2], m[0], p.rules));
  // a joint level limit of 0 gives up: "independent" (never a false dependency)
  EXPECT_FALSE(mddsTripleDependent(m[0], m[1], m[2], p.rules, 0));
}

TEST(SolversCbshTriples, IndependentWhenAConflictFreeChoiceExists) {
  // C leaves the centre for the top row at once: A goes through the centre behind it.
  Problem p = test::gridProblem({"..c", ".CA", "abB"});
  const std::vector<Mdd> m = rootMdds(p);
  EXPECT_FALSE(mddsTripleDependent(m[0], m[1], m[2], p.rules));
  // No conflict forbidden: nothing is ever in the way.
  Rules free;
  free.forbidden = ConflictSet{};
  Problem q = centreProblem(free);
  const std::vector<Mdd> n = rootMdds(q);
  EXPECT_FALSE(mddsTripleDependent(n[0], n[1], n[2], q.rules));
}

TEST(SolversCbshTriples, SinglePathMddIsAWitness) {
  Problem p = centreProblem();
  const std::vector<Mdd> m = rootMdds(p);
  // A on the bottom row (through b at time 2) with B resting at b: dependent whatever C does.
  const Grid& grid = *p.grid;
  const DiscretePath bottom = {grid.vertexAt(2, 1), grid.vertexAt(2, 2), grid.vertexAt(1, 2),
                               grid.vertexAt(0, 2)};
  const Mdd a = singlePathMdd(bottom, AtTarget::Stay);
  ASSERT_EQ(a.depth(), 3);
  EXPECT_EQ(a.singleton(2), grid.vertexAt(1, 2));
  EXPECT_EQ(a.singleton(9), grid.vertexAt(0, 2));  // stays at its target
  EXPECT_TRUE(mddsTripleDependent(a, m[1], m[2], p.rules));
  // Without C, A's bottom path against B: still a conflict; A through the centre: none.
  const DiscretePath centre = {grid.vertexAt(2, 1), grid.vertexAt(1, 1), grid.vertexAt(0, 1),
                               grid.vertexAt(0, 2)};
  Problem two = test::gridProblem({"...", "..A", "abB"});
  const std::vector<Mdd> t = rootMdds(two);
  EXPECT_FALSE(mddsTripleDependent(singlePathMdd(centre, AtTarget::Stay), t[1],
                                   singlePathMdd({grid.vertexAt(0, 0)}, AtTarget::Stay),
                                   two.rules));
}

TEST(SolversCbshTriples, PairJointFiltersAndWitnesses) {
  Problem p = centreProblem();
  std::vector<Mdd> m = rootMdds(p);
  const Grid& grid = *p.grid;
  auto mdd = [&](int i) { return std::make_shared<const Mdd>(m[i]); };
  // A and B: their conflict-free choices have A through the centre only (B rests at b)
  const PairJoint ab(mdd(0), mdd(1), p.rules);
  ASSERT_TRUE(ab.known());
  EXPECT_FALSE(ab.dependent());
  const DiscretePath restC = {grid.vertexAt(1, 1)};  // C at the centre for good
  EXPECT_TRUE(ab.meets(restC, true));
  EXPECT_FALSE(ab.avoidable(restC, true));  // no witness: the three are dependent
  // an agent resting in the top-right corner is in nobody's way
  const DiscretePath corner = {grid.vertexAt(2, 0)};
  EXPECT_FALSE(ab.meets(corner, true));
  EXPECT_TRUE(ab.avoidable(corner, true));
  // C leaving the centre at once for the top row: A passes behind it
  const DiscretePath leaves = {grid.vertexAt(1, 1), grid.vertexAt(1, 0), grid.vertexAt(2, 0)};
  EXPECT_TRUE(ab.avoidable(leaves, true));
  // A and C: A must take the bottom row, which is free of C: independent, and B's resting
  // at b blocks every such choice
  const PairJoint ac(mdd(0), mdd(2), p.rules);
  ASSERT_TRUE(ac.known());
  EXPECT_FALSE(ac.dependent());
  const DiscretePath restB = {grid.vertexAt(2, 2), grid.vertexAt(1, 2)};
  EXPECT_TRUE(ac.meets(restB, true));
  EXPECT_FALSE(ac.avoidable(restB, true));
  // a joint level limit of 0: nothing known, nothing claimed
  const PairJoint tiny(mdd(0), mdd(1), p.rules, 0);
  EXPECT_FALSE(tiny.known());
  EXPECT_FALSE(tiny.meets(restC, true));
  EXPECT_FALSE(tiny.avoidable(corner, true));
}

TEST(SolversCbshTriples, VertexCoverWithTriples) {
  EXPECT_EQ(minWeightedVertexCover(3, {}, 1000, {{0, 1, 2}}), 1);
  // a pair edge of weight 2 inside the triple already covers it
  EXPECT_EQ(minWeightedVertexCover(3, {{0, 1, 2}}, 1000, {{0, 1, 2}}), 2);
  // two triples sharing agent 2: one unit on it covers both
  EXPECT_EQ(minWeightedVertexCover(5, {}, 1000, {{0, 1, 2}, {2, 3, 4}}), 1);
  // disjoint triples add up
  EXPECT_EQ(minWeightedVertexCover(6, {}, 1000, {{0, 1, 2}, {3, 4, 5}}), 2);
  // an edge 3-4 and the triple 0, 1, 2: separate needs
  EXPECT_EQ(minWeightedVertexCover(5, {{3, 4, 1}}, 1000, {{0, 1, 2}}), 2);
  // edge 0-3 of weight 1 and triple (0, 1, 2): x_0 = 1 covers both
  EXPECT_EQ(minWeightedVertexCover(4, {{0, 3, 1}}, 1000, {{0, 1, 2}}), 1);
}

TEST(SolversCbshTriples, SolverKeepsTheOptimumAndValidPlans) {
  Problem p = centreProblem();
  const SolveResult on = solveWith("cbsh", p, {{"triples", "on"}});
  const SolveResult off = solveWith("cbsh", p, {{"triples", "off"}});
  const SolveResult ref = solveWith("joint-astar", p);
  ASSERT_EQ(on.status, SolveStatus::Solved) << on.message;
  ASSERT_EQ(off.status, SolveStatus::Solved) << off.message;
  ASSERT_EQ(ref.status, SolveStatus::Solved) << ref.message;
  // shortest: A 3, B 1, C 0; C steps aside and back (+2) or A goes round the top (+2)
  EXPECT_EQ(ref.costs.soc, 6);
  EXPECT_EQ(on.costs.soc, ref.costs.soc);
  EXPECT_EQ(off.costs.soc, ref.costs.soc);
  EXPECT_TRUE(test::checkPlan(p, on.plan).valid());
  EXPECT_TRUE(test::checkPlan(p, off.plan).valid());
  EXPECT_LE(on.stats.expanded, off.stats.expanded);
}

// PairJoint::dependentWith (the search over the pair's kept layers) agrees with the plain
// three-agent joint search on random small instances, in every role of the three agents.
TEST(SolversCbshTriples, PrunedJointSearchAgreesWithThePlainOne) {
  std::mt19937 rng(61);
  int dependentSeen = 0, compared = 0;
  for (int k = 0; k < 300; ++k) {
    Problem p = test::randomGridProblem(rng, 3 + k % 3, 3 + k % 2, k % 3, 3, Rules{});
    const std::vector<Mdd> m = rootMdds(p);
    bool ok = true;
    for (const Mdd& x : m) ok = ok && !x.levels.empty();
    if (!ok) continue;
    const int roles[3][3] = {{0, 1, 2}, {1, 2, 0}, {0, 2, 1}};
    for (const auto& r : roles) {
      const PairJoint ab(std::make_shared<const Mdd>(m[r[0]]), std::make_shared<const Mdd>(m[r[1]]),
                         p.rules);
      ASSERT_TRUE(ab.known());
      const bool plain = mddsTripleDependent(m[r[0]], m[r[1]], m[r[2]], p.rules);
      if (ab.dependent()) {  // the pair alone already: so are the three
        EXPECT_TRUE(plain);
        continue;
      }
      EXPECT_EQ(ab.dependentWith(m[r[2]]), plain) << "instance " << k;
      dependentSeen += plain;
      ++compared;
    }
  }
  EXPECT_GE(compared, 100);
  EXPECT_GE(dependentSeen, 1);
}

// On random small grids the hyperedges fire: the same optimal cost (and valid plans) with
// fewer expansions on some instances, never a different cost.
TEST(SolversCbshTriples, FewerExpansionsSameCostOnRandomGrids) {
  std::mt19937 rng(5);
  int compared = 0, fewer = 0;
  for (int k = 0; k < 60; ++k) {
    Problem p = test::randomGridProblem(rng, 5 + k % 3, 5 + k % 2, k % 4, 5 + k % 4, Rules{});
    const SolveResult on = solveWith("cbsh", p, {{"triples", "on"}});
    const SolveResult off = solveWith("cbsh", p, {{"triples", "off"}});
    if (on.status != SolveStatus::Solved || off.status != SolveStatus::Solved) continue;
    EXPECT_EQ(on.costs.soc, off.costs.soc) << "instance " << k;
    EXPECT_TRUE(test::checkPlan(p, on.plan).valid()) << "instance " << k;
    ++compared;
    if (on.stats.expanded < off.stats.expanded) ++fewer;
  }
  EXPECT_GE(compared, 40);
  EXPECT_GE(fewer, 2);
}
