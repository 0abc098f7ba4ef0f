#include <mapf/solvers/prioritized.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include <mapf/search/distance_table.hpp>
#include <mapf/search/space_time_astar.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/solvers/large_agents.hpp>
#include <mapf/solvers/preflight.hpp>

namespace mapf {

void reservePath(const DiscretePath& path, const Rules& rules, ConstraintTable& table,
                 MoveReservations* moves) {
  const ConflictSet& f = rules.forbidden;
  const bool stay = rules.atTarget == AtTarget::Stay;
  const int last = static_cast<int>(path.size()) - 1;
  for (int t = 0; t <= last; ++t) {
    const VertexId v = path[t];
    const bool forever = stay && t == last;
    // vertex: nobody else at v at t (for ever, once the agent stays at its target)
    if (f.forbids(ConflictKind::Vertex)) table.addVertex(v, t, forever ? kForever : t + 1);
    // following, the earlier agent leading: nobody enters v right after it was there
    if (f.forbids(ConflictKind::Following)) table.addEnter(v, t + 1, forever ? kForever : t + 2);
    if (t == 0 || path[t - 1] == v) continue;
    const VertexId u = path[t - 1];
    if (f.forbids(ConflictKind::Edge)) table.addEdge(u, v, t);
    if (f.forbids(ConflictKind::Swapping)) table.addEdge(v, u, t);
    // following, the earlier agent following: nobody at v just before it enters v
    if (f.forbids(ConflictKind::Following)) table.addVertex(v, t - 1, t);
    if (moves && f.forbids(ConflictKind::Cycle)) moves->add(u, v, t);
  }
}

namespace {

// One agent's low-level search, counted in the statistics.
PathResult planOne(SpaceTimeAStar& search, const PathQuery& q, const Deadline& deadline,
                   SolveStats& stats) {
  PathResult r = search.findPath(q, deadline);
  ++stats.lowLevelSearches;
  stats.lowLevelExpanded += r.expanded;
  stats.expanded += r.expanded;
  return r;
}

// Large agents: one reservation table and one low level per footprint, since what an agent
// may not do depends on its own footprint and on each earlier agent's.
SolveResult planLargeAgents(const Problem& problem, const std::vector<int>& order,
                            const Deadline& deadline, SolveResult result) {
  auto finish = [&](SolveStatus s, std::string message) {
    result.status = s;
    result.message = std::move(message);
    result.stats.runtimeSeconds = deadline.elapsedSeconds();
    return result;
  };
  if (std::string why = largeAgentsUnsupported(problem, "pp"); !why.empty())
    return finish(SolveStatus::Error, why);
  std::unique_ptr<FootprintTable> footprints;
  try {
    footprints = makeFootprintTable(problem, deadline);
  } catch (const std::invalid_argument& e) {
    return finish(SolveStatus::Error, std::string("pp: ") + e.what());
  }
  if (!footprints->complete()) return finish(SolveStatus::Timeout, "time limit reached");
  const std::vector<std::vector<int>> steps = footprintDistances(problem, *footprints, deadline);
  if (static_cast<int>(steps.size()) < problem.numAgents())
    return finish(SolveStatus::Timeout, "time limit reached");
  if (std::string why = largeAgentsInfeasible(problem, *footprints, steps); !why.empty())
    return finish(SolveStatus::Infeasible, why);
  const int numFootprints = footprints->numFootprints();
  std::vector<ConstraintTable> reserved(numFootprints, ConstraintTable(problem.g().numVertices()));
  std::vector<std::unique_ptr<SpaceTimeAStar>> search;
  for (int f = 0; f < numFootprints; ++f)
    search.push_back(std::make_unique<SpaceTimeAStar>(footprints->usableGraph(f)));
  std::vector<VertexId> goals;
  for (const Agent& a : problem.agents) goals.push_back(a.goal);
  DiscretePlan plan;
  plan.paths.resize(problem.numAgents());
  for (int agent : order) {
    const int f = footprints->footprintOf(agent);
    PathQuery q;
    q.start = problem.agents[agent].start;
    q.goal = goals[agent];
    q.stepsToGoal = &steps[agent];
    q.constraints = &reserved[f];
    q.atTarget = AtTarget::Stay;
    q.cost = problem.rules.objective == Objective::SumOfFuel ? StepCost::Fuel : StepCost::Time;
    PathResult r = planOne(*search[f], q, deadline, result.stats);
    if (r.status == PathResult::Status::Timeout)
      return finish(SolveStatus::Timeout, "time limit reached");
    if (r.status == PathResult::Status::NoPath)
      return finish(SolveStatus::Error,
                    "prioritized planning found no plan for agent " + std::to_string(agent));
    for (int k = 0; k < numFootprints; ++k) {
      if (deadline.expired()) return finish(SolveStatus::Timeout, "time limit reached");
      reserveLargeAgentPath(*footprints, k, f, r.path, reserved[k]);
    }
    plan.paths[agent] = std::move(r.path);
  }
  result.costs = discreteCosts(plan, goals);
  result.plan = toTimedPlan(plan);
  return finish(SolveStatus::Solved, "");
}

}  // namespace

SolveResult planPrioritized(const Problem& problem, const std::vector<int>& order,
                            const Deadline& deadline) {
  SolveResult result;
  auto finish = [&](SolveStatus s, std::string message) {
    result.status = s;
    result.message = std::move(message);
    result.stats.runtimeSeconds = deadline.elapsedSeconds();
    return result;
  };
  if (std::string bad = discreteAgentsRefusal(problem); !bad.empty())
    return finish(SolveStatus::Error, bad);
  if (anyLargeAgent(problem)) return planLargeAgents(problem, order, deadline, result);
  const int n = problem.numAgents();
  StepGraph graph(problem.g());
  std::vector<VertexId> goals;
  for (const Agent& a : problem.agents) goals.push_back(a.goal);
  DistanceTable distances(graph, goals, deadline);
  if (!distances.complete()) return finish(SolveStatus::Timeout, "time limit reached");
  if (std::string why = provablyInfeasible(problem, graph, distances, deadline); !why.empty())
    return finish(SolveStatus::Infeasible, why);

  // With following forbidden no agent enters a vertex just left, so no cycle can close.
  const bool cycleMoves = problem.rules.forbidden.forbids(ConflictKind::Cycle) &&
                          !problem.rules.forbidden.forbids(ConflictKind::Following);
  ConstraintTable reserved(graph.numVertices());
  MoveReservations moves;
  SpaceTimeAStar search(graph);
  DiscretePlan plan;
  plan.paths.resize(n);
  for (int agent : order) {
    reserved.setMoveReservations(cycleMoves ? &moves : nullptr);
    PathQuery q;
    q.start = problem.agents[agent].start;
    q.goal = goals[agent];
    q.stepsToGoal = &distances.toTarget(agent);
    q.constraints = &reserved;
    q.atTarget = problem.rules.atTarget;
    q.cost = problem.rules.objective == Objective::SumOfFuel ? StepCost::Fuel : StepCost::Time;
    PathResult r = planOne(search, q, deadline, result.stats);
    if (r.status == PathResult::Status::Timeout)
      return finish(SolveStatus::Timeout, "time limit reached");
    if (r.status == PathResult::Status::NoPath)
      return finish(SolveStatus::Error,
                    "prioritized planning found no plan for agent " + std::to_string(agent));
    reservePath(r.path, problem.rules, reserved, cycleMoves ? &moves : nullptr);
    plan.paths[agent] = std::move(r.path);
  }
  result.costs = discreteCosts(plan, goals);
  result.plan = toTimedPlan(plan);
  return finish(SolveStatus::Solved, "");
}

PrioritizedSolver::PrioritizedSolver() {
  declareParam("order", "index", ParamDomain::oneOf({"index", "random"}),
               "priority order: index (agent 0 first) or random");
  declareParam("seed", "0", ParamDomain::integer(0, 9007199254740992.0),  // 2^53: exact
               "seed of the random order");
}

std::string PrioritizedSolver::description() const {
  return "prioritized planning: agents in order, each by space-time A* around the earlier "
         "ones; fast, suboptimal, incomplete; large agents (shapes, radii) on 4-neighbour "
         "grids under stay-at-target, avoiding the earlier agents' swept shapes";
}

SolveResult PrioritizedSolver::solve(const Problem& problem, const Deadline& deadline) {
  std::vector<int> order(problem.numAgents());
  std::iota(order.begin(), order.end(), 0);
  if (param("order") == "random") {  // (else index; seed is an integer in [0, 2^53])
    std::mt19937_64 rng(static_cast<unsigned long long>(doubleParam("seed")));
    std::shuffle(order.begin(), order.end(), rng);
  }
  return planPrioritized(problem, order, deadline);
}

void registerPrioritized() {
  registerSolver("pp", [] { return std::make_unique<PrioritizedSolver>(); });
}

}  // namespace mapf
