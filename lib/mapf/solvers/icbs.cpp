#include <mapf/solvers/icbs.hpp>
#include <mapf/solvers/large_agents.hpp>

#include <algorithm>

#include <mapf/solvers/cbs_generalized_rectangle.hpp>
#include <mapf/solvers/cbs_rectangle_reasoning.hpp>
#include <mapf/solvers/preflight.hpp>

namespace mapf {

namespace {

int rank(Cardinality c) {
  switch (c) {
    case Cardinality::Cardinal: return 0;
    case Cardinality::SemiCardinal: return 1;
    case Cardinality::NonCardinal: return 2;
    case Cardinality::Unknown: break;
  }
  return 3;
}

// Symmetry-breaking splits first: target, corridor, rectangle, then plain conflicts.
int typeRank(const Conflict& c) {
  if (c.target) return 0;
  if (c.corridor) return 1;
  if (c.rectangle) return 2;
  return 3;
}

// Better conflict first: class, then kind of split, then earlier time.
bool better(const Conflict& x, const Conflict& y) {
  if (rank(x.cardinality) != rank(y.cardinality)) return rank(x.cardinality) < rank(y.cardinality);
  if (typeRank(x) != typeRank(y)) return typeRank(x) < typeRank(y);
  return x.t < y.t;
}

}  // namespace

std::shared_ptr<const Mdd> IcbsSearch::mddOf(const CbsNode& node, int agent) {
  const int key = node.paths[agent];
  if (std::shared_ptr<const Mdd> m = mdds_.find(key)) return m;
  collectConstraints(node, agent, mddConstraints_);
  const StoredPath& sp = store_[key];
  return mdds_.insert(key, buildMdd(graph_, problem_.agents[agent].start,
                                    problem_.agents[agent].goal, sp.cost,
                                    distances_.toTarget(agent), mddConstraints_,
                                    problem_.rules.atTarget));
}

const std::vector<VertexId>& IcbsSearch::singletonsOf(const CbsNode& node, int agent) {
  const size_t idx = static_cast<size_t>(node.paths[agent]);
  if (singletons_.size() <= idx) {
    singletons_.resize(store_.size());
    singletonsBuilt_.resize(store_.size(), 0);
  }
  if (!singletonsBuilt_[idx]) {
    singletons_[idx] = mddSingletons(*mddOf(node, agent));
    singletonsBuilt_[idx] = 1;
  }
  return singletons_[idx];
}

bool IcbsSearch::branchForced(const CbsNode& node, const std::vector<Constraint>& branch) {
  for (const Constraint& k : branch) {
    const std::vector<VertexId>& s = singletonsOf(node, k.agent);
    if (s.empty()) continue;  // no MDD (cannot happen for a stored path): not forced
    const int depth = static_cast<int>(s.size()) - 1;
    const bool stay = problem_.rules.atTarget == AtTarget::Stay;
    const VertexId goal = problem_.agents[k.agent].goal;
    auto at = [&](int t) -> VertexId {  // the forced vertex at t, or kNoVertex
      if (t < 0) return kNoVertex;
      if (t > depth) return stay ? goal : kNoVertex;
      return s[t];
    };
    switch (k.kind) {
      case Constraint::Kind::Vertex:
        if (at(k.t) == k.to) return true;
        break;
      case Constraint::Kind::Edge:
        if (k.t <= depth && at(k.t - 1) == k.from && at(k.t) == k.to) return true;
        break;
      case Constraint::Kind::VertexFrom:
        for (int t = k.t; t <= std::max(k.t, depth + 1); ++t)
          if (at(t) == k.to) return true;
        break;
      case Constraint::Kind::Range:
        for (int t = k.t0; t <= std::max(k.t, k.t0); ++t)
          if (at(t) == k.to) return true;
        break;
      case Constraint::Kind::At:  // the only vertex at t is another one
        if (at(k.t) != kNoVertex && at(k.t) != k.to) return true;
        break;
      case Constraint::Kind::Unfinished:
        if (depth <= k.t) return true;  // every cheapest path is finished by t
        break;
      case Constraint::Kind::Enter:
        // every path is at `to` at t and somewhere else (known) at t-1
        if (k.t <= depth && at(k.t) == k.to && at(k.t - 1) != kNoVertex && at(k.t - 1) != k.to)
          return true;
        break;
    }
  }
  return false;
}

Cardinality IcbsSearch::classify(const CbsNode& node, const Conflict& c) {
  int forced = 0;
  for (const std::vector<Constraint>& branch : c.branches) {
    if (c.rectangle || c.corridor) {
      // a barrier or range is forced when every MDD path of its agent meets it
      if (mddAllPathsHit(graph_, *mddOf(node, branch.front().agent), branch)) ++forced;
    } else if (branchForced(node, branch)) {
      ++forced;
    }
  }
  if (forced == static_cast<int>(c.branches.size())) return Cardinality::Cardinal;
  return forced > 0 ? Cardinality::SemiCardinal : Cardinality::NonCardinal;
}

ConflictPtr IcbsSearch::findPairConflict(const CbsNode& node, int a, int b,
                                         const Deadline& deadline) {
  std::vector<ConflictPtr> all;
  finder_.allPairConflicts(a, pathOf(node, a), b, pathOf(node, b), all);
  std::shared_ptr<Conflict> best;
  for (const ConflictPtr& c : all) {
    auto classified = std::make_shared<Conflict>(*c);
    classified->cardinality = classify(node, *classified);
    if (!best || better(*classified, *best)) best = classified;
    if (best->cardinality == Cardinality::Cardinal) break;  // the earliest cardinal one
  }
  if (best && options_.corridorReasoning && !best->target &&
      (best->kind == ConflictKind::Vertex || best->kind == ConflictKind::Swapping)) {
    auto constraintsOf = [&](int agent, ConstraintTable& table) {
      collectConstraints(node, agent, table);
    };
    if (ConflictPtr r = corridor_.find(*best, pathOf(node, a), pathOf(node, b),
                                       problem_.rules.atTarget == AtTarget::Stay, constraintsOf,
                                       lowLevel_, deadline)) {
      // A corridor split resolves every way of waiting in front of the corridor at once: it
      // replaces the conflict, in the better of the two classes (the pair is as dependent
      // as the original conflict says).
      auto classified = std::make_shared<Conflict>(*r);
      classified->cardinality = best->cardinality == Cardinality::Cardinal
                                    ? Cardinality::Cardinal
                                    : classify(node, *classified);
      if (rank(best->cardinality) < rank(classified->cardinality))
        classified->cardinality = best->cardinality;
      return classified;
    }
  }
  if (best && options_.rectangleReasoning && best->kind == ConflictKind::Vertex && !best->target) {
    ConflictPtr r = rectangleConflict(*problem_.grid, a, pathOf(node, a), b, pathOf(node, b),
                                      best->t);
    if (!r && options_.generalizedRectangles)
      r = generalizedRectangleConflict(*problem_.grid, a, pathOf(node, a), fromStartOf(a), b,
                                       pathOf(node, b), fromStartOf(b), best->t);
    if (r) {
      auto classified = std::make_shared<Conflict>(*r);
      classified->cardinality = classify(node, *classified);
      // a rectangle of the same class resolves the whole symmetry at once
      if (rank(classified->cardinality) <= rank(best->cardinality)) best = classified;
    }
  }
  return best;
}

const std::vector<int>& IcbsSearch::fromStartOf(int agent) {
  if (fromStart_.empty()) fromStart_.resize(problem_.numAgents());
  // the grid's step graph is undirected: steps to the start are steps from it
  if (fromStart_[agent].empty()) fromStart_[agent] = stepsToTarget(graph_, problem_.agents[agent].start);
  return fromStart_[agent];
}

ConflictPtr IcbsSearch::chooseConflict(const CbsNode& node) const {
  ConflictPtr best;
  for (const ConflictPtr& c : node.conflicts)
    if (!best || better(*c, *best)) best = c;
  return best;
}

void CbsSolverBase::declareIcbsParams() {
  declareParam("rectangle", "on", ParamDomain::oneOf({"start-goal", "generalized"}, true),
               "rectangle reasoning with barrier constraints for agents crossing a rectangle: "
               "on (= start-goal: the rectangle of their starts and targets), generalized "
               "(also rectangles spanned by the monotone pieces of the paths around the "
               "conflict, checked on the distances from the starts) or off (on only on "
               "4-neighbour grids with vertex conflicts forbidden)");
  declareParam("corridor", "on", ParamDomain::onOff(),
               "corridor reasoning with range constraints on the corridor's exits (on only "
               "with vertex and swapping conflicts forbidden)");
  declareParam("disjoint", "off", ParamDomain::onOff(),
               "disjoint splitting of vertex conflicts (on only with vertex conflicts forbidden "
               "and stay-at-target)");
  declareParam("target", "on", ParamDomain::onOff(),
               "target reasoning: split conflicts at a finished agent's target on its path "
               "length (on only under stay-at-target with vertex conflicts forbidden)");
  declareParam("bypass", "on", ParamDomain::onOff(), "adopt a child's paths when it has the same cost and fewer conflicts");
  declareParam("conflict_avoidance", "on", ParamDomain::onOff(),
               "low level prefers, among shortest paths, the one meeting fewest other paths");
}

CbsOptions CbsSolverBase::icbsOptions() const {
  CbsOptions options;
  options.conflictAvoidance = boolParam("conflict_avoidance");
  options.bypass = boolParam("bypass");
  options.targetReasoning = boolParam("target");
  options.generalizedRectangles = param("rectangle") == "generalized";
  options.rectangleReasoning = options.generalizedRectangles ||
                               param("rectangle") == "start-goal" || boolParam("rectangle");
  options.disjointSplitting = boolParam("disjoint");
  options.corridorReasoning = boolParam("corridor");
  return options;
}

IcbsSolver::IcbsSolver() { declareIcbsParams(); }

std::string IcbsSolver::description() const {
  return "Improved CBS: MDD-classified conflicts (cardinal, semi-cardinal, non-cardinal, in that "
         "order), bypass, target reasoning (only under stay-at-target with vertex conflicts "
         "forbidden), rectangle reasoning (start-goal, or generalized with --param "
         "rectangle=generalized; only on 4-neighbour grids with vertex conflicts "
         "forbidden), corridor reasoning (only with vertex and swapping conflicts forbidden), "
         "optional disjoint splitting; optimal for sum of costs and makespan under every "
         "conflict rule, stay or disappear at target (refuses objective fuel, and large "
         "agents -- shapes or radii: use cbs)";
}

SolveResult IcbsSolver::solve(const Problem& problem, const Deadline& deadline) {
  std::string bad = discreteAgentsRefusal(problem);
  if (bad.empty()) bad = refuseLargeAgents(problem, "icbs");
  if (!bad.empty()) return refusal(bad);
  const CbsOptions options = icbsOptions();
  return keepSearch(std::make_unique<IcbsSearch>(problem, options), deadline);
}

void registerIcbs() {
  registerSolver("icbs", [] { return std::make_unique<IcbsSolver>(); });
}

}  // namespace mapf
