#include <mapf/solvers/cbs.hpp>

#include <algorithm>
#include <queue>
#include <stdexcept>

#include <mapf/solvers/large_agents.hpp>
#include <mapf/solvers/preflight.hpp>

namespace mapf {

namespace {

std::vector<VertexId> goalsOf(const Problem& p) {
  std::vector<VertexId> goals;
  for (const Agent& a : p.agents) goals.push_back(a.goal);
  return goals;
}

// Open list order: lowest f, then fewest conflicts, then lowest sum of costs, then newest.
struct OpenItem {
  long long f;
  int conflicts;
  long long soc;
  int id;
  bool operator<(const OpenItem& o) const {  // "worse than", for std::priority_queue
    if (f != o.f) return f > o.f;
    if (conflicts != o.conflicts) return conflicts > o.conflicts;
    if (soc != o.soc) return soc > o.soc;
    return id < o.id;
  }
};

// Whether `p` (under the at-target rule) breaks constraint c; Unfinished counts as broken
// (its agent is replanned).
bool pathViolates(const DiscretePath& p, const Constraint& c, bool stay) {
  const int n = static_cast<int>(p.size());
  auto pos = [&](int t) { return t < n ? p[t] : (stay ? p.back() : kNoVertex); };
  switch (c.kind) {
    case Constraint::Kind::Vertex: return pos(c.t) == c.to;
    case Constraint::Kind::Edge: return c.t > 0 && pos(c.t - 1) == c.from && pos(c.t) == c.to;
    case Constraint::Kind::Enter: return c.t > 0 && pos(c.t) == c.to && pos(c.t - 1) != c.to;
    case Constraint::Kind::VertexFrom:
      for (int t = c.t; t < std::max(n, c.t + 1); ++t)
        if (pos(t) == c.to) return true;
      return false;
    case Constraint::Kind::At: return pos(c.t) != c.to;
    case Constraint::Kind::Range:
      for (int t = c.t0; t <= c.t; ++t)
        if (pos(t) == c.to) return true;
      return false;
    case Constraint::Kind::Unfinished: return true;
  }
  return true;
}

// Disjoint splitting of a two-agent vertex conflict: the first agent avoids the vertex, or
// takes it and every other agent avoids it.
ConflictPtr disjointSplit(const Conflict& c, int numAgents) {
  const Constraint& k = c.branches[0].front();
  auto d = std::make_shared<Conflict>(c);
  std::vector<Constraint> take{Constraint::at(k.agent, k.to, k.t)};
  for (int j = 0; j < numAgents; ++j)
    if (j != k.agent) take.push_back(Constraint::vertex(j, k.to, k.t));
  d->branches = {{k}, std::move(take)};
  return d;
}

SolveResult failure(SolveStatus status, std::string message) {
  SolveResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

CbsSearch::CbsSearch(const Problem& problem, CbsOptions options,
                     std::shared_ptr<const FootprintTable> footprints)
    : problem_(problem),
      options_(options),
      graph_(problem.g()),
      finder_(problem.rules, problem.g().numVertices()),
      lowLevel_(graph_),
      constraints_(problem.g().numVertices()),
      footprints_(std::move(footprints)),
      mddConstraints_(problem.g().numVertices()) {
  if (footprints_) {
    for (int f = 0; f < footprints_->numFootprints(); ++f)
      footprintSearch_.push_back(std::make_unique<SpaceTimeAStar>(footprints_->usableGraph(f)));
  }
  options_.targetReasoning = finder_.enableTargetReasoning(options.targetReasoning);
  options_.disjointSplitting = options.disjointSplitting &&
                               problem.rules.forbidden.forbids(ConflictKind::Vertex) &&
                               problem.rules.atTarget == AtTarget::Stay;
  options_.rectangleReasoning = options.rectangleReasoning && problem.onGrid() &&
                                problem.grid->neighborhood() == 4 &&
                                problem.rules.forbidden.forbids(ConflictKind::Vertex);
  options_.corridorReasoning = options.corridorReasoning &&
                               problem.rules.forbidden.forbids(ConflictKind::Vertex) &&
                               problem.rules.forbidden.forbids(ConflictKind::Swapping);
}

void CbsSearch::collectConstraints(const CbsNode& node, int agent, ConstraintTable& table) const {
  table.clear();
  for (const Constraint& c : node.constraints)
    if (c.agent == agent) table.add(c);
  for (int p = node.parent; p != -1; p = nodes_[p].parent)
    for (const Constraint& c : nodes_[p].constraints)
      if (c.agent == agent) table.add(c);
}

CbsSearch::Replan CbsSearch::replan(CbsNode& node, int agent, const Deadline& deadline) {
  collectConstraints(node, agent, constraints_);
  PathQuery q;
  q.self = agent;
  q.start = problem_.agents[agent].start;
  q.goal = problem_.agents[agent].goal;
  q.stepsToGoal = footprints_ ? &footprintSteps_[agent] : &distances_.toTarget(agent);
  q.constraints = &constraints_;
  q.avoid = !options_.conflictAvoidance ? nullptr
            : footprints_ ? &footprintAvoid_[footprints_->footprintOf(agent)]
                          : &avoid_;
  q.avoidFollowing = !footprints_ && problem_.rules.forbidden.forbids(ConflictKind::Following);
  q.avoidSwaps = !footprints_ && problem_.rules.forbidden.forbids(ConflictKind::Swapping);
  q.atTarget = problem_.rules.atTarget;
  q.cost = StepCost::Time;
  SpaceTimeAStar& lowLevel =
      footprints_ ? *footprintSearch_[footprints_->footprintOf(agent)] : lowLevel_;
  PathResult r = lowLevel.findPath(q, deadline);
  ++stats_.lowLevelSearches;
  stats_.lowLevelExpanded += r.expanded;
  if (r.status == PathResult::Status::Timeout) return Replan::Timeout;
  if (r.status == PathResult::Status::NoPath) return Replan::NoPath;
  const int minCost = r.cost;
  if (problem_.rules.objective == Objective::Makespan && options_.conflictAvoidance) {
    // Any path within the node's makespan bound keeps the node's cost: take the one meeting
    // fewest other paths.
    int bound = minCost;
    for (int j = 0; j < problem_.numAgents(); ++j)
      if (j != agent && node.paths[j] >= 0) bound = std::max(bound, store_[node.paths[j]].minCost);
    if (bound > minCost) {
      q.maxArrival = bound;
      // When every path within the bound meets others, the conflict-first order would sweep
      // the whole bounded space: give up early and keep the cheapest path.
      q.expansionBudget = 8 * r.expanded + 1000;
      PathResult b = lowLevel.findPath(q, deadline);
      ++stats_.lowLevelSearches;
      stats_.lowLevelExpanded += b.expanded;
      if (b.status == PathResult::Status::Timeout) return Replan::Timeout;
      if (b.status == PathResult::Status::Found) r = std::move(b);
    }
  }
  StoredPath sp;
  sp.minCost = minCost;
  sp.cost = pathCost(r.path, q.goal);
  sp.fuel = pathFuel(r.path);
  sp.path = std::move(r.path);
  store_.push_back(std::move(sp));
  node.paths[agent] = static_cast<int>(store_.size()) - 1;
  return Replan::Found;
}

void CbsSearch::syncAvoidance(const CbsNode& node) {
  if (!options_.conflictAvoidance) return;
  const bool stay = problem_.rules.atTarget == AtTarget::Stay;
  if (avoidPaths_.empty()) {
    avoid_.reset(graph_.numVertices());
    avoidPaths_.assign(problem_.numAgents(), -1);
    if (footprints_) {
      footprintAvoid_.resize(footprints_->numFootprints());
      for (ConflictAvoidanceTable& t : footprintAvoid_) t.reset(graph_.numVertices());
    }
  }
  // Consecutive nodes share most paths: move the table by their difference only.
  for (int j = 0; j < problem_.numAgents(); ++j) {
    if (avoidPaths_[j] == node.paths[j]) continue;
    if (footprints_) {
      if (avoidPaths_[j] >= 0) footprintVisits(j, store_[avoidPaths_[j]].path, false);
      if (node.paths[j] >= 0) footprintVisits(j, pathOf(node, j), true);
    } else {
      if (avoidPaths_[j] >= 0) avoid_.removePath(j, store_[avoidPaths_[j]].path);
      if (node.paths[j] >= 0) avoid_.addPath(j, pathOf(node, j), stay);
    }
    avoidPaths_[j] = node.paths[j];
  }
}

void CbsSearch::footprintVisits(int agent, const DiscretePath& path, bool add) {
  const int fj = footprints_->footprintOf(agent), last = static_cast<int>(path.size()) - 1;
  std::vector<GridAction> hits;
  for (int k = 0; k < footprints_->numFootprints(); ++k)
    for (int t = 0; t <= last; ++t) {
      hits.clear();
      footprints_->collidingActions(k, fj, {path[t], path[t]}, hits);
      for (const GridAction& h : hits) {
        if (h.from != h.to) continue;
        if (add)
          footprintAvoid_[k].addVisit(agent, h.to, t, t == last);
        else
          footprintAvoid_[k].removeVisit(agent, h.to, t);
      }
    }
}

ConflictPtr CbsSearch::findPairConflict(const CbsNode& node, int a, int b,
                                        const Deadline& /*deadline*/) {
  if (footprints_) {
    ConflictPtr c = largeAgentConflict(*footprints_, a, pathOf(node, a), b, pathOf(node, b),
                                       options_.multiConstraint, options_.largeTargetReasoning);
    if (!c) return c;
    int forced = 0;
    for (const std::vector<Constraint>& branch : c->branches) {
      const int agent = branch.front().agent;
      const StepGraph& g = footprints_->usableGraph(footprints_->footprintOf(agent));
      forced += largeBranchForced(g, footprintMdd(node, agent), branch);
    }
    auto classified = std::make_shared<Conflict>(*c);
    classified->cardinality = forced == 2   ? Cardinality::Cardinal
                              : forced == 1 ? Cardinality::SemiCardinal
                                            : Cardinality::NonCardinal;
    return classified;
  }
  return finder_.pairConflict(a, pathOf(node, a), b, pathOf(node, b));
}

// Returns false when the deadline expired (the node's conflicts are then incomplete).
bool CbsSearch::updateConflicts(CbsNode& node, const std::vector<int>& replanned,
                                const Deadline& deadline) {
  auto isReplanned = [&](int a) {
    return std::find(replanned.begin(), replanned.end(), a) != replanned.end();
  };
  std::vector<ConflictPtr> kept;
  for (const ConflictPtr& c : node.conflicts) {
    if (c->kind == ConflictKind::Cycle) continue;  // recomputed below
    if (isReplanned(c->agents[0]) || isReplanned(c->agents[1])) continue;
    kept.push_back(c);
  }
  const int n = problem_.numAgents();
  for (int a : replanned) {
    if (deadline.expired()) return false;
    // Point agents conflict only where their paths share a vertex; large ones anywhere near.
    if (!footprints_) finder_.markPath(pathOf(node, a));
    for (int b = 0; b < n; ++b) {
      if (b == a || (isReplanned(b) && b < a)) continue;  // each replanned pair once
      if (!footprints_ && !finder_.visitsMarked(pathOf(node, b))) continue;
      if (ConflictPtr c = findPairConflict(node, a, b, deadline)) kept.push_back(std::move(c));
    }
  }
  if (finder_.cyclesForbidden() && !footprints_) {
    std::vector<const DiscretePath*> paths;
    for (int i = 0; i < n; ++i) paths.push_back(&pathOf(node, i));
    finder_.cycleConflicts(paths, kept);
  }
  node.conflicts = std::move(kept);
  return true;
}

bool CbsSearch::tryBypass(int id, int childId) {
  CbsNode& parent = nodes_[id];
  const CbsNode& child = nodes_[childId];
  if (child.cost != parent.cost || child.soc > parent.soc ||
      child.conflicts.size() >= parent.conflicts.size())
    return false;
  // The child's replanned paths also satisfy the parent's (fewer) constraints; they are copied
  // into new store entries so that anything cached per entry (MDDs) is computed under the
  // parent's constraints. Their least costs stay the parent's.
  for (int i = 0; i < problem_.numAgents(); ++i) {
    if (child.paths[i] == parent.paths[i]) continue;
    StoredPath sp = store_[child.paths[i]];
    sp.minCost = store_[parent.paths[i]].minCost;
    store_.push_back(std::move(sp));
    parent.paths[i] = static_cast<int>(store_.size()) - 1;
  }
  parent.conflicts = child.conflicts;
  computeCost(parent);
  return true;
}

void CbsSearch::computeCost(CbsNode& node) const {
  node.cost = 0;
  node.soc = 0;
  for (int i = 0; i < problem_.numAgents(); ++i) {
    const StoredPath& sp = store_[node.paths[i]];
    node.soc += sp.cost;
    if (problem_.rules.objective == Objective::Makespan)
      node.cost = std::max<long long>(node.cost, sp.minCost);
    else
      node.cost += sp.cost;
  }
}

ConflictPtr CbsSearch::chooseConflict(const CbsNode& node) const {
  // Large agents: cardinal, then semi-cardinal conflicts first (their classes are known);
  // otherwise (and among equals) the earliest.
  auto rank = [&](const Conflict& c) {
    if (!footprints_) return 0;
    return c.cardinality == Cardinality::Cardinal ? 0 : c.cardinality == Cardinality::SemiCardinal ? 1 : 2;
  };
  ConflictPtr best;
  for (const ConflictPtr& c : node.conflicts)
    if (!best || rank(*c) < rank(*best) || (rank(*c) == rank(*best) && c->t < best->t)) best = c;
  return best;
}

const Mdd& CbsSearch::footprintMdd(const CbsNode& node, int agent) {
  const int idx = node.paths[agent];
  auto it = footprintMdds_.find(idx);
  if (it != footprintMdds_.end()) return it->second;
  if (footprintMdds_.size() > 20000) footprintMdds_.clear();  // bounded memory
  collectConstraints(node, agent, mddConstraints_);
  const StoredPath& sp = store_[idx];
  return footprintMdds_[idx] = buildMdd(
             footprints_->usableGraph(footprints_->footprintOf(agent)),
             problem_.agents[agent].start, problem_.agents[agent].goal, sp.minCost,
             footprintSteps_[agent], mddConstraints_, AtTarget::Stay);
}

SolveResult CbsSearch::run(const Deadline& deadline) {
  const int n = problem_.numAgents();
  auto finish = [&](SolveResult r) {
    r.stats = stats_;
    r.stats.runtimeSeconds = deadline.elapsedSeconds();
    return r;
  };
  if (problem_.rules.objective == Objective::SumOfFuel)
    return finish(failure(
        SolveStatus::Error,
        "cbs refuses objective fuel: with free waits its constraint tree may grow without "
        "bound at one cost, so it cannot promise an optimal plan; use soc or makespan, "
        "pp, or joint-astar on tiny instances"));
  // The per-agent distance tables (the low level's heuristics), within the time limit.
  distances_ = DistanceTable(graph_, goalsOf(problem_), deadline);
  if (footprints_) footprintSteps_ = footprintDistances(problem_, *footprints_, deadline);
  if (!distances_.complete() || (footprints_ && static_cast<int>(footprintSteps_.size()) < n))
    return finish(failure(SolveStatus::Timeout, "time limit reached"));
  if (std::string why = provablyInfeasible(problem_, graph_, distances_, deadline); !why.empty())
    return finish(failure(SolveStatus::Infeasible, why));
  if (footprints_)
    if (std::string why = largeAgentsInfeasible(problem_, *footprints_, footprintSteps_);
        !why.empty())
      return finish(failure(SolveStatus::Infeasible, why));

  // Root: every agent's shortest path, each avoiding the ones planned before it.
  nodes_.emplace_back();
  CbsNode& root = nodes_.back();
  root.paths.assign(n, -1);
  std::vector<int> all;
  for (int i = 0; i < n; ++i) {
    syncAvoidance(root);
    const Replan r = replan(root, i, deadline);
    if (r == Replan::Timeout) return finish(failure(SolveStatus::Timeout, "time limit reached"));
    if (r == Replan::NoPath)
      return finish(failure(SolveStatus::Infeasible,
                            "agent " + std::to_string(i) + " has no path to its target"));
    all.push_back(i);
  }
  if (!updateConflicts(root, all, deadline))
    return finish(failure(SolveStatus::Timeout, "time limit reached"));
  computeCost(root);
  root.h = heuristic(root, deadline);
  stats_.generated = 1;

  std::priority_queue<OpenItem> open;
  open.push({root.cost + root.h, static_cast<int>(root.conflicts.size()), root.soc, 0});
  while (!open.empty()) {
    if (deadline.expired()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
    const int id = open.top().id;
    open.pop();
    if (nodes_[id].conflicts.empty()) {
      DiscretePlan plan;
      for (int i = 0; i < n; ++i) plan.paths.push_back(pathOf(nodes_[id], i));
      SolveResult r;
      r.status = SolveStatus::Solved;
      r.costs = discreteCosts(plan, goalsOf(problem_));
      r.plan = toTimedPlan(plan);
      return finish(std::move(r));
    }
    if (!nodes_[id].refined) {
      CbsNode& node = nodes_[id];
      node.refined = true;
      const long long refined = refinedHeuristic(node, deadline);
      if (deadline.expired()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
      if (refined > node.h) {
        node.h = refined;
        open.push({node.cost + node.h, static_cast<int>(node.conflicts.size()), node.soc, id});
        continue;
      }
    }
    ++stats_.expanded;
    ConflictPtr conflict = chooseConflict(nodes_[id]);
    if (options_.disjointSplitting && conflict->kind == ConflictKind::Vertex &&
        !conflict->target && !conflict->rectangle && !conflict->corridor &&
        conflict->agents.size() == 2 &&
        conflict->branches[0].size() == 1)
      conflict = disjointSplit(*conflict, n);
    syncAvoidance(nodes_[id]);  // one table for every child: replanned agents skip their own
    const size_t firstChild = nodes_.size();
    std::vector<int> children;
    bool bypassed = false;
    for (const std::vector<Constraint>& branch : conflict->branches) {
      nodes_.emplace_back();
      CbsNode& child = nodes_.back();
      const CbsNode& parent = nodes_[id];
      child.parent = id;
      child.depth = parent.depth + 1;
      child.constraints = branch;
      child.paths = parent.paths;
      child.conflicts = parent.conflicts;
      // Only agents whose current path breaks one of the branch's constraints are replanned.
      std::vector<int> replanned;
      for (const Constraint& c : branch)
        if (std::find(replanned.begin(), replanned.end(), c.agent) == replanned.end() &&
            pathViolates(pathOf(child, c.agent), c, problem_.rules.atTarget == AtTarget::Stay))
          replanned.push_back(c.agent);
      // An agent constrained without being replanned keeps its path under more constraints:
      // it gets its own store entry, so that what is cached per entry (MDDs, pair weights)
      // always belongs to one set of constraints.
      for (const Constraint& c : branch) {
        if (std::find(replanned.begin(), replanned.end(), c.agent) != replanned.end()) continue;
        if (child.paths[c.agent] != parent.paths[c.agent]) continue;  // already copied
        store_.push_back(store_[child.paths[c.agent]]);
        child.paths[c.agent] = static_cast<int>(store_.size()) - 1;
      }
      bool ok = true;
      for (int a : replanned) {
        const Replan r = replan(child, a, deadline);
        if (r == Replan::Timeout)
          return finish(failure(SolveStatus::Timeout, "time limit reached"));
        if (r == Replan::NoPath) ok = false;
        if (!ok) break;
      }
      if (!ok) {
        nodes_.pop_back();
        continue;
      }
      if (!updateConflicts(child, replanned, deadline))
        return finish(failure(SolveStatus::Timeout, "time limit reached"));
      computeCost(child);
      const int childId = static_cast<int>(nodes_.size()) - 1;
      if (options_.bypass && tryBypass(id, childId)) {
        bypassed = true;
        break;
      }
      ++stats_.generated;
      children.push_back(childId);
    }
    if (bypassed) {
      // The children made so far are dropped (they are the newest nodes); the node is
      // evaluated again with its new paths.
      nodes_.erase(nodes_.begin() + firstChild, nodes_.end());
      CbsNode& self = nodes_[id];
      // same constraints, so the old bound still holds (its cost is unchanged)
      self.h = std::max(self.h, heuristic(self, deadline));
      self.refined = false;
      if (deadline.expired()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
      open.push({self.cost + self.h, static_cast<int>(self.conflicts.size()), self.soc, id});
      continue;
    }
    const long long parentBound = nodes_[id].cost + nodes_[id].h;
    for (int childId : children) {
      CbsNode& child = nodes_[childId];
      child.h = std::max(heuristic(child, deadline), parentBound - child.cost);
      if (deadline.expired()) return finish(failure(SolveStatus::Timeout, "time limit reached"));
      open.push({child.cost + child.h, static_cast<int>(child.conflicts.size()), child.soc,
                 childId});
    }
    // An expanded node's conflicts and path indices are not needed any more (its children
    // have copies; only its constraints are, by its descendants).
    std::vector<ConflictPtr>().swap(nodes_[id].conflicts);
    std::vector<int>().swap(nodes_[id].paths);
  }
  return finish(failure(SolveStatus::Infeasible, "the constraint tree is exhausted: no plan exists"));
}

SolveResult CbsSolverBase::keepSearch(std::unique_ptr<CbsSearch> search, const Deadline& deadline) {
  return keep(std::move(search)).run(deadline);
}

CbsSolver::CbsSolver() {
  declareParam("conflict_avoidance", "on", ParamDomain::onOff(),
               "low level prefers, among shortest paths, the one meeting fewest other paths");
  declareParam("multi_constraint", "on", ParamDomain::onOff(),
               "large agents: each child forbids a set of mutually colliding actions (Li et "
               "al. 2019) instead of one");
  declareParam("large_target", "on", ParamDomain::onOff(),
               "large agents: target reasoning on overlaps with an agent resting at its target");
}

std::string CbsSolver::description() const {
  return "Conflict-Based Search: optimal for sum of costs and makespan, every conflict rule, "
         "stay or disappear at target (refuses objective fuel); large agents (shapes, radii) "
         "on 4-neighbour grids under stay-at-target at speed 1: the exact shapes' collisions in "
         "each unit step are the conflicts, split by multi-constraint branching (Li et al. 2019) "
         "with target reasoning, cardinal conflicts first";
}

SolveResult CbsSolver::solve(const Problem& problem, const Deadline& deadline) {
  if (std::string bad = discreteAgentsRefusal(problem); !bad.empty())
    return failure(SolveStatus::Error, bad);
  CbsOptions options;
  options.conflictAvoidance = boolParam("conflict_avoidance");
  options.multiConstraint = boolParam("multi_constraint");
  options.largeTargetReasoning = boolParam("large_target");
  std::shared_ptr<const FootprintTable> footprints;
  if (anyLargeAgent(problem)) {
    if (std::string why = largeAgentsUnsupported(problem, "cbs"); !why.empty())
      return failure(SolveStatus::Error, why);
    try {
      footprints = makeFootprintTable(problem, deadline);
    } catch (const std::invalid_argument& e) {
      return failure(SolveStatus::Error, std::string("cbs: ") + e.what());
    }
    if (!footprints->complete()) return failure(SolveStatus::Timeout, "time limit reached");
  }
  return keepSearch(std::make_unique<CbsSearch>(problem, options, std::move(footprints)),
                    deadline);
}

void registerCbs() {
  registerSolver("cbs", [] { return std::make_unique<CbsSolver>(); });
}

}  // namespace mapf
