#include <mapf/solvers/icts.hpp>
#include <mapf/solvers/large_agents.hpp>

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <unordered_set>

#include <mapf/search/constraint_table.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/solvers/cbsh_dependency.hpp>
#include <mapf/solvers/preflight.hpp>

namespace mapf {

namespace {

SolveResult failure(SolveStatus s, std::string message) {
  SolveResult r;
  r.status = s;
  r.message = std::move(message);
  return r;
}

std::string unsupportedRules(const Rules& rules) {
  if (rules.objective != Objective::SumOfCosts) return "icts supports the soc objective only";
  if (rules.atTarget != AtTarget::Stay) return "icts supports stay-at-target only";
  if (rules.forbidden.forbids(ConflictKind::Following) ||
      rules.forbidden.forbids(ConflictKind::Cycle))
    return "icts does not support forbidden following or cycle conflicts; use cbs";
  return "";
}

// The k-agent search over the MDDs of one cost vector: depth-first over joint positions,
// each (time, positions) expanded once.
class JointMddSearch {
 public:
  JointMddSearch(const StepGraph& g, const std::vector<const Mdd*>& mdds, const Rules& rules,
                 const Deadline& deadline)
      : g_(g), mdds_(mdds), deadline_(deadline),
        vertex_(rules.forbidden.forbids(ConflictKind::Vertex)),
        edge_(rules.forbidden.forbids(ConflictKind::Edge)),
        swapping_(rules.forbidden.forbids(ConflictKind::Swapping)) {
    for (const Mdd* m : mdds) last_ = std::max(last_, m->depth());
  }
  /// 1: found (plan filled), 0: none, -1: deadline.
  int run(DiscretePlan& plan) {
    std::vector<VertexId> start;
    for (const Mdd* m : mdds_) start.push_back(m->levels[0][0]);
    stack_.assign(1, start);
    const int r = dfs(0);
    if (r == 1) {
      plan.paths.assign(mdds_.size(), {});
      for (size_t i = 0; i < mdds_.size(); ++i) {
        for (int t = 0; t <= mdds_[i]->depth(); ++t) plan.paths[i].push_back(stack_[t][i]);
      }
    }
    return r;
  }
  long long expanded = 0;

 private:
  std::vector<VertexId> successors(int i, VertexId v, int t) const {
    const Mdd& m = *mdds_[i];
    if (t > m.depth()) return {m.goal};
    std::vector<VertexId> out;
    if (m.contains(t, v)) out.push_back(v);
    for (const VertexId* w = g_.outBegin(v); w != g_.outEnd(v); ++w)
      if (m.contains(t, *w)) out.push_back(*w);
    return out;
  }
  bool clashes(const std::vector<VertexId>& from, const std::vector<VertexId>& to, size_t k) const {
    for (size_t j = 0; j < k; ++j) {
      if (vertex_ && to[j] == to[k]) return true;
      const bool jMoves = from[j] != to[j], kMoves = from[k] != to[k];
      if (swapping_ && jMoves && kMoves && to[j] == from[k] && to[k] == from[j]) return true;
      if (edge_ && jMoves && kMoves && from[j] == from[k] && to[j] == to[k]) return true;
    }
    return false;
  }
  // Assign agent k's next vertex at time t+1, then recurse.
  int assign(int t, size_t k, std::vector<VertexId>& next) {
    if (k == mdds_.size()) {
      if (!seen_[t + 1].insert(next).second) return 0;
      stack_.push_back(next);
      const int r = dfs(t + 1);
      if (r != 0) return r;
      stack_.pop_back();
      return 0;
    }
    for (VertexId w : successors(static_cast<int>(k), stack_[t][k], t + 1)) {
      next[k] = w;
      if (clashes(stack_[t], next, k)) continue;
      const int r = assign(t, k + 1, next);
      if (r != 0) return r;
    }
    return 0;
  }
  int dfs(int t) {
    if ((++expanded & 255) == 0 && deadline_.expired()) return -1;
    if (t == last_) return 1;
    if (static_cast<int>(seen_.size()) <= t + 1) seen_.resize(t + 2);
    std::vector<VertexId> next(mdds_.size(), kNoVertex);
    return assign(t, 0, next);
  }

  const StepGraph& g_;
  std::vector<const Mdd*> mdds_;
  const Deadline& deadline_;
  bool vertex_, edge_, swapping_;
  int last_ = 0;
  std::vector<std::vector<VertexId>> stack_;    // positions at t = 0 .. current
  std::vector<std::set<std::vector<VertexId>>> seen_;  // per time, joint positions expanded
};

// What one ICTS run builds and the solver keeps after it (Solver::keep).
struct IctsMemory {
  DistanceTable distances;
  std::map<std::pair<int, int>, Mdd> mdds;  // (agent, cost)
  std::deque<std::vector<int>> open;        // the cost vectors to try
  std::set<std::vector<int>> queued;        // every cost vector queued so far
};

SolveResult runIcts(const Problem& problem, const Deadline& deadline, bool pairwisePruning,
                    IctsMemory& memory) {
  SolveStats stats;
  auto finish = [&](SolveResult r) {
    r.stats = stats;
    r.stats.runtimeSeconds = deadline.elapsedSeconds();
    return r;
  };
  if (std::string bad = discreteAgentsRefusal(problem); !bad.empty())
    return finish(failure(SolveStatus::Error, bad));
  if (std::string why = unsupportedRules(problem.rules); !why.empty())
    return finish(failure(SolveStatus::Error, why));
  const int n = problem.numAgents();
  StepGraph graph(problem.g());
  std::vector<VertexId> goals;
  for (const Agent& a : problem.agents) goals.push_back(a.goal);
  DistanceTable& distances = memory.distances;
  distances = DistanceTable(graph, goals, deadline);
  if (!distances.complete()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
  if (std::string why = provablyInfeasible(problem, graph, distances, deadline); !why.empty())
    return finish(failure(SolveStatus::Infeasible, why));
  ConstraintTable none(problem.g().numVertices());
  std::map<std::pair<int, int>, Mdd>& mdds = memory.mdds;
  auto mddOf = [&](int i, int c) -> const Mdd& {
    auto it = mdds.find({i, c});
    if (it == mdds.end())
      it = mdds.emplace(std::make_pair(i, c),
                        buildMdd(graph, problem.agents[i].start, goals[i], c,
                                 distances.toTarget(i), none, AtTarget::Stay))
               .first;
    return it->second;
  };
  std::vector<int> root(n);
  for (int i = 0; i < n; ++i) root[i] = distances.steps(i, problem.agents[i].start);
  // Breadth-first over the tree: every child adds one to one agent's cost, so the queue is
  // ordered by sum of costs; `queued` keeps each vector once.
  std::deque<std::vector<int>>& open = memory.open;
  std::set<std::vector<int>>& queued = memory.queued;
  open.assign(1, root);
  queued = {root};
  while (!open.empty()) {
    if (deadline.expired()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
    const std::vector<int> costs = open.front();
    open.pop_front();
    ++stats.expanded;
    std::vector<const Mdd*> m;
    bool possible = true;
    for (int i = 0; i < n && possible; ++i) {
      if (deadline.expired())  // an MDD on a large map takes a while: checked before each
        return finish(failure(SolveStatus::Timeout, "time limit reached"));
      m.push_back(&mddOf(i, costs[i]));
      possible = !m.back()->levels.empty();
    }
    for (int i = 0; i < n && possible && pairwisePruning; ++i)
      for (int j = i + 1; j < n && possible; ++j) {
        if (mddsDependent(graph, *m[i], *m[j], problem.rules)) possible = false;
        if (deadline.expired()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
      }
    if (possible) {
      JointMddSearch search(graph, m, problem.rules, deadline);
      DiscretePlan plan;
      const int r = search.run(plan);
      stats.lowLevelExpanded += search.expanded;
      ++stats.lowLevelSearches;
      if (r < 0) return finish(failure(SolveStatus::Timeout, "time limit reached"));
      if (r == 1) {
        SolveResult res;
        res.status = SolveStatus::Solved;
        res.costs = discreteCosts(plan, goals);
        res.plan = toTimedPlan(plan);
        return finish(std::move(res));
      }
    }
    for (int i = 0; i < n; ++i) {
      std::vector<int> child = costs;
      ++child[i];
      if (queued.insert(child).second) {
        open.push_back(std::move(child));
        ++stats.generated;
      }
    }
  }
  return finish(failure(SolveStatus::Infeasible, "no cost vector has a plan"));
}

}  // namespace

SolveResult solveIcts(const Problem& problem, const Deadline& deadline, bool pairwisePruning) {
  IctsMemory memory;
  return runIcts(problem, deadline, pairwisePruning, memory);
}

IctsSolver::IctsSolver() {
  declareParam("pairwise", "on", ParamDomain::onOff(), "prune cost vectors whose MDDs of two agents conflict");
}

std::string IctsSolver::description() const {
  return "Increasing Cost Tree Search with pairwise pruning: optimal for sum of costs under "
         "stay-at-target, vertex/edge/swapping rules (refuses following, cycle, disappear, "
         "makespan, fuel, and large agents: shapes or radii)";
}

SolveResult IctsSolver::solve(const Problem& problem, const Deadline& deadline) {
  if (std::string why = refuseLargeAgents(problem, "icts"); !why.empty())
    return refusal(std::move(why));
  const bool pairwise = boolParam("pairwise");
  return runIcts(problem, deadline, pairwise, keep(std::make_unique<IctsMemory>()));
}

void registerIcts() {
  registerSolver("icts", [] { return std::make_unique<IctsSolver>(); });
}

}  // namespace mapf
