// Property: every solver the library lists (mapf::solvers()) on random small instances with
// large agents -- discs of random radii and speeds and point agents on 2D and 3D roadmaps and
// on grids with 8, 16 and 32 neighbours; rectangles, polygons, discs, boxes and spheres
// (Agent::shape) there and on 4-neighbour grids -- either refuses them (status error, with a
// message) or returns a plan that the validator (mapf::validate) and the tests' own sampled
// check (sampled_plan_check.hpp) accept, at least as costly as the agents' lone shortest
// times, and equal to them when those lone shortest paths are already apart (an optimal
// solver). Optimal discrete solvers on shaped 4-neighbour grids match the exhaustive
// joint-state search of large_agent_oracle.hpp. Each instance is made from its own seed,
// printed on failure.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <mapf/api/solve.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/geometry/register.hpp>

#include "large_agent_oracle.hpp"
#include "plan_check.hpp"
#include "random_bodies.hpp"
#include "random_instances.hpp"
#include "sampled_plan_check.hpp"
#include "solver_models.hpp"

using namespace mapf;
using namespace mapf::test;

namespace {

struct Instance {
  Problem problem;
  std::vector<Body> bodies;
  std::string graph;
};

// Whether body b resting at v keeps clear of the blocked cells (sampled check).
bool restsAt(const Problem& p, const Body& b, VertexId v) {
  return blockedCellVerdict(p, TimedPath{{0, v}}, b) == Verdict::Free;
}

// Graphs: "roadmap2", "roadmap3" (12 random points in [0, 6]^d, a spanning tree and 20 more
// edges, so that agents find ways around each other), "grid4" .. "grid32" (7 x 7, 4 blocked cells).
// Three agents with bodies from `makeBody`, each with a random source and target where its body
// rests clear of the blocked cells and of the bodies of the agents before it at theirs; speeds
// random on all but 4-neighbour grids (where the discrete solvers plan large agents at speed 1).
Instance randomInstance(unsigned seed, const std::string& graph, Objective objective,
                        const std::function<Body(std::mt19937&, int)>& makeBody) {
  std::mt19937 rng(seed);
  Rules rules;
  rules.objective = objective;
  Instance out;
  out.graph = graph;
  if (graph.rfind("roadmap", 0) == 0)
    out.problem = randomRoadmapProblem(rng, 12, 20, 0, rules, graph.back() - '0', 6);
  else
    out.problem = randomGridProblem(rng, 7, 7, 4, 0, rules, std::stoi(graph.substr(4)));
  Problem& p = out.problem;
  const int n = p.g().numVertices();
  for (int i = 0; i < 3; ++i) {
    const Body b = makeBody(rng, p.g().dimension());
    Agent a;
    a.shape = b.spec;
    a.radius = b.spec.empty() ? b.radius : boundingRadius(b);
    if (graph != "grid4") a.speed = cases_detail::integer(rng, 0, 1) ? 1 : hundredths(rng, 0.5, 2);
    for (VertexId Agent::*end : {&Agent::start, &Agent::goal})
      for (int attempt = 0; attempt < 50; ++attempt) {
        const VertexId v = cases_detail::integer(rng, 0, n - 1);
        bool clear = restsAt(p, b, v);
        for (int j = 0; j < i && clear; ++j)
          clear = v != p.agents[j].*end && separation(b, v3(p.g().position(v)), out.bodies[j],
                                                      v3(p.g().position(p.agents[j].*end))) > 0.01;
        a.*end = v;
        if (clear) break;
      }
    p.agents.push_back(a);
    out.bodies.push_back(b);
  }
  return out;
}

// Discs of radius 0.1-0.4 (a radius, no shape), a point a quarter of the time.
Body randomDisc(std::mt19937& rng, int dimension) {
  if (cases_detail::integer(rng, 0, 3) == 0) return roundBody(0, dimension, false);
  return roundBody(hundredths(rng, 0.1, 0.4), dimension, false);
}

// Shapes at most 0.9 across, so that three agents on these small maps stay easy to plan.
Body smallShape(std::mt19937& rng, int dimension) { return randomShape(rng, dimension, 0.9); }

// Each agent's lone shortest path to its target, timed at its speed (empty: unreachable).
std::vector<TimedPath> loneShortestPaths(const Problem& p) {
  std::vector<TimedPath> out;
  for (const Agent& a : p.agents) {
    const int n = p.g().numVertices();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<VertexId> parent(n, kNoVertex);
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
          parent[e.to] = u;
          open.push({dist[e.to], e.to});
        }
    }
    TimedPath path;
    if (dist[a.goal] < std::numeric_limits<double>::infinity())
      for (VertexId v = a.goal; v != kNoVertex; v = v == a.start ? kNoVertex : parent[v])
        path.insert(path.begin(), Waypoint{dist[v], v});
    out.push_back(path);
  }
  return out;
}

// The lone paths' value under the objective (a lower bound), and whether the lone plan is
// already valid for sure by the sampled check.
struct LoneBound {
  double value = 0;
  bool apart = true;
};

LoneBound loneBound(const Instance& inst) {
  const Problem& p = inst.problem;
  const std::vector<TimedPath> lone = loneShortestPaths(p);
  LoneBound out;
  Plan plan;
  for (const TimedPath& path : lone) {
    if (path.empty()) return {std::numeric_limits<double>::infinity(), false};
    const double t = path.back().t;
    out.value = p.rules.objective == Objective::Makespan ? std::max(out.value, t) : out.value + t;
    plan.paths.push_back(path);
  }
  for (int i = 0; i < p.numAgents() && out.apart; ++i) {
    const AgentPathCheck c = checkAgentPath(p, i, plan.paths[i], inst.bodies[i]);
    out.apart = c.errors == 0 && c.obstacle == Verdict::Free;
    for (int j = i + 1; j < p.numAgents() && out.apart; ++j)
      out.apart = pairVerdict(inst.bodies[i], trackOf(p.g(), plan.paths[i], true), inst.bodies[j],
                              trackOf(p.g(), plan.paths[j], true), 1e-3) == Verdict::Free;
  }
  return out;
}

// The failures of a solver's plan: the validator's, and the tests' own path checks and
// sampled collision check (a sure collision; touching, which optimal plans do, is fine).
std::string planFailures(const Instance& inst, const Plan& plan) {
  std::ostringstream fail;
  const Problem& p = inst.problem;
  const ValidationReport v = validate(p, plan, ValidateOptions{true});
  if (!v.valid) fail << "validator: " << (v.errors.empty() ? "collision" : v.errors[0]) << "; ";
  if (plan.paths.size() != p.agents.size()) return fail.str() + "wrong number of paths";
  for (int i = 0; i < p.numAgents(); ++i)
    if (checkAgentPath(p, i, plan.paths[i], inst.bodies[i]).faulty())
      fail << "agent " << i << ": path or blocked cell (sampled); ";
  for (int i = 0; i < p.numAgents(); ++i)
    for (int j = i + 1; j < p.numAgents(); ++j)
      if (pairVerdict(inst.bodies[i], trackOf(p.g(), plan.paths[i], true), inst.bodies[j],
                      trackOf(p.g(), plan.paths[j], true), 1e-3) == Verdict::Collide)
        fail << "agents " << i << "," << j << " collide (sampled); ";
  return fail.str();
}

struct SolverTally {
  int solved = 0, atLoneBound = 0, refused = 0, infeasible = 0, timeouts = 0;
};

void checkSolver(const SolverInfo& info, const Instance& inst, const LoneBound& bound,
                 SolverTally& t) {
  const Problem& p = inst.problem;
  const SolveResult r = runListed(info.name, p, 10);
  if (r.status == SolveStatus::Timeout) {
    ++t.timeouts;
    return;
  }
  if (r.status == SolveStatus::Error) {
    EXPECT_FALSE(r.message.empty());
    ++t.refused;
    return;
  }
  if (r.status == SolveStatus::Infeasible) {
    EXPECT_FALSE(bound.apart) << "infeasible, but the lone shortest paths are apart";
    ++t.infeasible;
    return;
  }
  ASSERT_EQ(r.status, SolveStatus::Solved) << statusName(r.status);
  ++t.solved;
  if (!continuousTimeSolver(info.name) && !anyLargeAgent(p)) {
    // all points at speed 1 (it happens): the discrete model, one step per edge
    const PlanCheck check = checkPlan(p, r.plan);
    EXPECT_TRUE(check.valid()) << check.problems;
    return;
  }
  EXPECT_EQ(planFailures(inst, r.plan), "");
  const Objective obj = p.rules.objective;
  const PlanCosts costs = sampledCosts(p, r.plan);
  EXPECT_NEAR(costs.value(obj), r.costs.value(obj), 1e-6) << "the solver's own costs";
  EXPECT_GE(costs.value(obj), bound.value - 1e-6);
  if (bound.apart && info.optimal) {
    EXPECT_NEAR(costs.value(obj), bound.value, 1e-6) << "the lone shortest paths are apart";
  }
  t.atLoneBound += std::abs(costs.value(obj) - bound.value) < 1e-6;
}

// Every listed solver on `rounds` instances of each graph and objective; `mustSolve` names
// the solvers that must solve some of them.
void runProperty(unsigned firstSeed, const std::vector<std::string>& graphs, int rounds,
                 const std::function<Body(std::mt19937&, int)>& makeBody,
                 const std::vector<std::string>& mustSolve) {
  geometry::registerShapedAgents();
  const std::vector<SolverInfo> listed = solvers();
  std::map<std::string, SolverTally> tally;
  int apart = 0, instances = 0;
  unsigned seed = firstSeed;
  for (const std::string& graph : graphs)
    for (Objective obj : {Objective::SumOfCosts, Objective::Makespan})
      for (int k = 0; k < rounds; ++k) {
        const Instance inst = randomInstance(++seed, graph, obj, makeBody);
        SCOPED_TRACE("seed " + std::to_string(seed) + " (graph " + graph + ", " +
                     objectiveName(obj) + ")");
        const LoneBound bound = loneBound(inst);
        apart += bound.apart;
        ++instances;
        for (const SolverInfo& info : listed) {
          SCOPED_TRACE("solver " + info.name);
          checkSolver(info, inst, bound, tally[info.name]);
        }
      }
  std::printf("%d instances, %d with the lone shortest paths apart\n", instances, apart);
  EXPECT_GE(apart, instances / 10);
  EXPECT_LE(apart, instances * 9 / 10);
  for (const SolverInfo& info : listed) {
    const SolverTally& t = tally[info.name];
    std::printf(
        "%-12s solved %3d (%3d at the lone bound), infeasible %d, refused %3d, timed out %d\n",
        info.name.c_str(), t.solved, t.atLoneBound, t.infeasible, t.refused, t.timeouts);
    EXPECT_LE(t.timeouts, instances / 20) << info.name;
  }
  for (const std::string& name : mustSolve) EXPECT_GE(tally[name].solved, instances / 2) << name;
}

}  // namespace

TEST(PropertySolversContinuous, DiscsAndPointsOnRoadmapsAndGrids) {
  runProperty(800000, {"roadmap2", "roadmap3", "grid8", "grid16", "grid32"}, 8, randomDisc,
              {"ccbs"});
}

TEST(PropertySolversContinuous, ShapesOnRoadmapsAndGrids) {
  runProperty(810000, {"roadmap2", "roadmap3", "grid4", "grid8"}, 6, smallShape, {"ccbs"});
}

TEST(PropertySolversContinuous, ShapesOnFourNeighbourGridsForTheDiscreteSolvers) {
  runProperty(820000, {"grid4"}, 12, smallShape, {"ccbs", "cbs"});
}

// CBS and PP with shapes on tiny 4-neighbour grids against the exhaustive joint-state search
// whose every collision answer comes from the validator (large_agent_oracle.hpp).
TEST(PropertySolversContinuous, OptimalDiscreteSolversMatchTheJointStateSearchForShapes) {
  geometry::registerShapedAgents();
  const std::vector<SolverInfo> listed = solvers();
  int compared = 0;
  for (unsigned seed = 830000; seed < 830040; ++seed) {
    std::mt19937 rng(seed);
    Problem p = randomGridProblem(rng, 5, 4, 2, 2, Rules{});
    std::vector<Body> bodies;
    for (Agent& a : p.agents) {
      bodies.push_back(randomShape(rng, 2, 1.2));
      a.shape = bodies.back().spec;
      a.radius = a.shape.empty() ? bodies.back().radius : boundingRadius(bodies.back());
    }
    SCOPED_TRACE("seed " + std::to_string(seed));
    LargeAgentOracle oracle(p);
    bool restable = true;
    for (int i = 0; i < p.numAgents(); ++i)
      restable = restable && oracle.usable(i, p.agents[i].start, p.agents[i].start) &&
                 oracle.usable(i, p.agents[i].goal, p.agents[i].goal);
    if (!restable || oracle.collide(0, p.agents[0].start, p.agents[0].start, 1, p.agents[1].start,
                                    p.agents[1].start))
      continue;
    const std::optional<int> best = oracle.optimalSoc();
    if (!best) continue;  // no plan: CBS could only run to its deadline
    ++compared;
    const Instance inst{p, bodies, "grid4"};
    for (const SolverInfo& info : listed) {
      const SolveResult r = runListed(info.name, p, 10);
      if (r.status != SolveStatus::Solved) continue;
      SCOPED_TRACE("solver " + info.name);
      EXPECT_EQ(planFailures(inst, r.plan), "");
      if (continuousTimeSolver(info.name)) {
        // a discrete plan of unit steps is a plan in continuous time too (an optimal
        // solver's plan costs no more; sipp-pp's may)
        if (info.optimal) {
          EXPECT_LE(r.costs.soc, *best + 1e-6);
        }
        continue;
      }
      if (info.optimal) {
        EXPECT_EQ(r.costs.soc, *best);
      } else {
        EXPECT_GE(r.costs.soc, *best);
      }
    }
  }
  EXPECT_GE(compared, 15);
}
