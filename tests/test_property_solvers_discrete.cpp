// Property: every solver the library lists (mapf::solvers()) on random tiny instances of every
// kind -- grids with 4, 8, 16 and 32 neighbours and roadmaps with one-way edges, every closed
// forbidden-conflict set, stay- and disappear-at-target, sum of costs, makespan and fuel --
// either refuses the kind (status error, with a message) or returns a plan that the
// independent validator and the tests' own checks accept (plan_check.hpp for discrete plans,
// sampled_plan_check.hpp for continuous ones), never better than the tests' own brute-force
// joint-state optimum (joint_state_oracle.hpp), and equal to it when the solver is optimal.
// Each instance is made from its own seed, printed on failure.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <mapf/api/solve.hpp>
#include <mapf/api/validate.hpp>

#include "joint_state_oracle.hpp"
#include "plan_check.hpp"
#include "random_instances.hpp"
#include "sampled_plan_check.hpp"
#include "solver_models.hpp"

using namespace mapf;
using namespace mapf::test;

namespace {

// What each listed solver's documentation says it accepts (the others must refuse).
bool accepts(const std::string& solver, const Rules& r) {
  const bool soc = r.objective == Objective::SumOfCosts, stay = r.atTarget == AtTarget::Stay;
  if (solver == "cbs" || solver == "icbs" || solver == "cbsh")
    return r.objective != Objective::SumOfFuel;
  if (solver == "icts")
    return soc && stay && !r.forbidden.forbids(ConflictKind::Following) &&
           !r.forbidden.forbids(ConflictKind::Cycle);
  if (solver == "ccbs" || solver == "sipp-pp" || solver == "sipp-lns")
    return stay && r.objective != Objective::SumOfFuel && r.forbidden == ConflictSet::standard();
  return true;  // pp, joint-astar, and any solver added later: every rule
}

struct Instance {
  Problem problem;
  std::string graph;
};

// Tiny instances, so that the joint state spaces stay small: three agents on at most 8
// vertices, two on more.
Instance randomInstance(unsigned seed, const std::string& graph, const Rules& rules) {
  std::mt19937 rng(seed);
  const int agents = 2 + int(rng() % 2);
  Instance out;
  out.graph = graph;
  if (graph == "roadmap") {
    out.problem = randomRoadmapProblem(rng, agents == 3 ? 6 : 8, 3, agents, rules, 2, 4, 0.2);
  } else {
    const int k = std::stoi(graph);
    const int w = k >= 16 ? 4 : 3, h = k == 32 ? 4 : 3;
    out.problem = randomGridProblem(rng, w, h, agents == 3 ? w * h - 8 : 1, agents, rules, k);
  }
  return out;
}

// Each agent's least time to its target alone (edge weight / speed), by Dijkstra.
std::vector<double> loneTimes(const Problem& p) {
  std::vector<double> out;
  for (const Agent& a : p.agents) {
    std::vector<double> dist(p.g().numVertices(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, VertexId>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist[a.start] = 0;
    open.push({0, a.start});
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (d > dist[u]) continue;
      for (const Edge& e : p.g().neighbors(u))
        if (d + e.weight / a.speed < dist[e.to]) {
          dist[e.to] = d + e.weight / a.speed;
          open.push({dist[e.to], e.to});
        }
    }
    out.push_back(dist[a.goal]);
  }
  return out;
}

// The failures of a continuous-time plan: the validator's, and the tests' own path checks and
// sampled collision check (a sure collision; touching, which optimal plans do, is fine).
std::string continuousPlanFailures(const Problem& p, const Plan& plan) {
  std::ostringstream fail;
  const ValidationReport v = validate(p, plan, ValidateOptions{true});
  if (!v.valid) fail << "validator: " << (v.errors.empty() ? "collision" : v.errors[0]) << "; ";
  std::vector<Body> bodies;
  for (const Agent& a : p.agents) bodies.push_back(roundBody(a.radius, p.g().dimension(), false));
  for (int i = 0; i < p.numAgents(); ++i)
    if (checkAgentPath(p, i, plan.paths[i], bodies[i]).faulty())
      fail << "agent " << i << ": path; ";
  for (int i = 0; i < p.numAgents(); ++i)
    for (int j = i + 1; j < p.numAgents(); ++j)
      if (pairVerdict(bodies[i], trackOf(p.g(), plan.paths[i], true), bodies[j],
                      trackOf(p.g(), plan.paths[j], true), 1e-3) == Verdict::Collide)
        fail << "agents " << i << "," << j << " collide (sampled); ";
  return fail.str();
}

struct SolverTally {
  int solved = 0, optimalMatches = 0, refused = 0, otherErrors = 0, timeouts = 0;
};

// One solver on one instance whose brute-force optimum is `best`.
void checkSolver(const SolverInfo& info, const Instance& inst, const BruteForceResult& best,
                 SolverTally& t) {
  const Problem& p = inst.problem;
  const Rules& rules = p.rules;
  const Objective obj = rules.objective;
  const bool feasible = best.status == BruteForceResult::Solved;
  // Solvers cannot always prove infeasibility (CBS): a short limit then.
  const SolveResult r = runListed(info.name, p, feasible ? 5 : 0.05);
  if (r.status == SolveStatus::Timeout) {
    t.timeouts += feasible;
    return;
  }
  if (r.status == SolveStatus::Error) {
    EXPECT_FALSE(r.message.empty());
    if (!accepts(info.name, rules)) {
      ++t.refused;
    } else {
      // an incomplete solver may give up on an instance; an optimal one may not
      EXPECT_FALSE(info.optimal) << r.message;
      ++t.otherErrors;
    }
    return;
  }
  EXPECT_TRUE(accepts(info.name, rules)) << "solved a kind it should refuse";
  if (r.status == SolveStatus::Infeasible) {
    EXPECT_FALSE(feasible && !continuousTimeSolver(info.name))
        << "infeasible, but the brute force finds cost " << best.cost;
    return;
  }
  ASSERT_EQ(r.status, SolveStatus::Solved) << statusName(r.status);
  ++t.solved;
  if (continuousTimeSolver(info.name)) {
    EXPECT_EQ(continuousPlanFailures(p, r.plan), "");
    double lower = 0;
    for (double d : loneTimes(p))
      lower = obj == Objective::Makespan ? std::max(lower, d) : lower + d;
    EXPECT_GE(r.costs.value(obj), lower - 1e-9);
    // On unit 4-neighbour grids every discrete plan without vertex, edge or swapping
    // conflicts keeps the points' headway: the continuous optimum is at most the discrete one
    // (which an optimal solver finds; sipp-pp need not).
    if (inst.graph == "4" && feasible && info.optimal) {
      EXPECT_LE(r.costs.value(obj), best.cost + 1e-9);
      t.optimalMatches += std::abs(r.costs.value(obj) - best.cost) < 1e-9;
    }
    return;
  }
  const PlanCheck check = checkPlan(p, r.plan);
  EXPECT_TRUE(check.valid()) << check.problems;
  EXPECT_EQ(check.costs.value(obj), r.costs.value(obj)) << "the solver's own costs";
  ASSERT_TRUE(feasible) << "a valid plan where the brute force finds none";
  if (info.optimal) {
    EXPECT_EQ(check.costs.value(obj), best.cost);
  } else {
    EXPECT_GE(check.costs.value(obj), best.cost);
  }
  t.optimalMatches += check.costs.value(obj) == best.cost;
}

}  // namespace

TEST(PropertySolversDiscrete, EverySolverOnEveryKindOfTinyInstance) {
  const std::vector<SolverInfo> listed = solvers();
  ASSERT_GE(listed.size(), 7u);
  std::map<std::string, SolverTally> tally;
  int compared = 0, tooLarge = 0, infeasible = 0;
  unsigned seed = 700000;
  for (const std::string graph : {"4", "8", "16", "32", "roadmap"})
    for (const ConflictSet& forbid : allClosedConflictSets())
      for (AtTarget at : {AtTarget::Stay, AtTarget::Disappear})
        for (Objective obj : {Objective::SumOfCosts, Objective::Makespan, Objective::SumOfFuel}) {
          // the paper's usual rules (the only ones ccbs takes) four times
          const bool usual = forbid == ConflictSet::standard() && at == AtTarget::Stay;
          for (int k = 0; k < (usual ? 4 : 1); ++k) {
            Rules rules;
            rules.forbidden = forbid;
            rules.atTarget = at;
            rules.objective = obj;
            const Instance inst = randomInstance(++seed, graph, rules);
            SCOPED_TRACE("seed " + std::to_string(seed) + " (graph " + graph + ", forbid " +
                         forbid.toString() + ", " + atTargetName(at) + ", " + objectiveName(obj) +
                         ", " + std::to_string(inst.problem.numAgents()) + " agents)");
            const BruteForceResult best = bruteForceOptimum(inst.problem, 200000);
            if (best.status == BruteForceResult::TooLarge) {
              ++tooLarge;
              continue;
            }
            ++compared;
            infeasible += best.status == BruteForceResult::Infeasible;
            for (const SolverInfo& info : listed) {
              SCOPED_TRACE("solver " + info.name);
              checkSolver(info, inst, best, tally[info.name]);
            }
          }
        }
  std::printf("%d instances compared (%d infeasible), %d too large for the brute force\n", compared,
              infeasible, tooLarge);
  EXPECT_GE(compared, 350);
  EXPECT_GE(infeasible, 5);
  for (const SolverInfo& info : listed) {
    const SolverTally& t = tally[info.name];
    std::printf(
        "%-12s solved %3d (%3d at the brute-force optimum), refused %3d, gave up %3d, "
        "timed out %d\n",
        info.name.c_str(), t.solved, t.optimalMatches, t.refused, t.otherErrors, t.timeouts);
    EXPECT_GE(t.solved, 20) << info.name;
    if (info.optimal && !continuousTimeSolver(info.name)) {
      EXPECT_EQ(t.optimalMatches, t.solved) << info.name;
    }
    EXPECT_LE(t.timeouts, compared / 50) << info.name;
  }
}
