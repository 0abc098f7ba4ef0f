#include <mapf/solvers/cbsh.hpp>
#include <mapf/solvers/large_agents.hpp>

#include <algorithm>
#include <stdexcept>

#include <mapf/solvers/cbsh_dependency.hpp>
#include <mapf/solvers/cbsh_triple_dependency.hpp>
#include <mapf/solvers/cbsh_vertex_cover.hpp>
#include <mapf/solvers/preflight.hpp>

namespace mapf {

namespace {
// Weights are capped (smaller stays admissible); a low cap (16) cost a third of the root
// heuristic on random-32-32-20 with 44 agents, where one pair needs 30 more steps.
constexpr int kMaxWeight = 1024;
// The triple tests' budget in joint states: a start, then this many per low-level expansion.
constexpr long long kTripleFreeWork = 1000000;
constexpr long long kTripleWorkRatio = 40;
// Nodes with more conflicts than this are not refined with triples (on den312d, 10 solved 295
// instances where refining every node solved 286: see refinedHeuristic).
constexpr size_t kTripleMaxConflicts = 10;
}  // namespace

std::vector<Constraint> CbshSearch::constraintsOf(const CbsNode& node, int agent) const {
  std::vector<Constraint> out;
  for (const Constraint& c : node.constraints)
    if (c.agent == agent) out.push_back(c);
  for (int p = node.parent; p != -1; p = nodes_[p].parent)
    for (const Constraint& c : nodes_[p].constraints)
      if (c.agent == agent) out.push_back(c);
  return out;
}

int CbshSearch::pairWeight(const CbsNode& node, const Conflict& c, const Deadline& deadline) {
  const int a = c.agents[0], b = c.agents[1];
  if (kind_ == CbshHeuristic::CG) return c.cardinality == Cardinality::Cardinal ? 1 : 0;
  const unsigned long long key =
      (static_cast<unsigned long long>(node.paths[a]) << 32) | static_cast<unsigned>(node.paths[b]);
  if (auto it = weights_.find(key); it != weights_.end()) return it->second;
  bool dependent = c.cardinality == Cardinality::Cardinal;
  if (!dependent)
    dependent = mddsDependent(graph_, *mddOf(node, a), *mddOf(node, b), problem_.rules);
  int w = 0;
  if (dependent && kind_ == CbshHeuristic::DG) w = 1;
  if (dependent && kind_ == CbshHeuristic::WDG) {
    PairAgent pa{a, constraintsOf(node, a), pathOf(node, a), store_[node.paths[a]].cost};
    PairAgent pb{b, constraintsOf(node, b), pathOf(node, b), store_[node.paths[b]].cost};
    const long long lb = pairCbs_.lowerBound(pa, pb, pairBudget_, deadline);
    if (lb < 0) return -1;  // deadline: not cached
    w = static_cast<int>(std::clamp<long long>(lb - pa.cost - pb.cost, 1, kMaxWeight));
  }
  weights_[key] = w;
  return w;
}

bool CbshSearch::pairEdges(const CbsNode& node, const Deadline& deadline,
                           std::vector<WeightedEdge>& out) {
  for (const ConflictPtr& c : node.conflicts) {
    if (c->agents.size() != 2) continue;  // cycles: not pairwise
    const int w = pairWeight(node, *c, deadline);
    if (w < 0) return false;
    if (w > 0) out.push_back({c->agents[0], c->agents[1], w});
  }
  return true;
}

long long CbshSearch::heuristic(const CbsNode& node, const Deadline& deadline) {
  if (problem_.rules.objective != Objective::SumOfCosts) return 0;
  std::vector<WeightedEdge> edges;
  if (!pairEdges(node, deadline, edges)) return 0;  // deadline: 0 is admissible, the search stops
  return minWeightedVertexCover(problem_.numAgents(), edges);
}

long long CbshSearch::refinedHeuristic(const CbsNode& node, const Deadline& deadline) {
  if (problem_.rules.objective != Objective::SumOfCosts || !triples_ || kind_ == CbshHeuristic::CG)
    return -1;
  // A guard: the joint states of the triple tests stay within a multiple of the low level's
  // expansions (plus a start). On den312d they take 15-25 per expansion and pay off; far
  // beyond that they would starve the search.
  if (tripleWork_ > kTripleFreeWork + kTripleWorkRatio * stats_.lowLevelExpanded) return -1;
  // Only nodes with few conflicts: near the leaves, where the plateaus a third agent causes
  // are; a node with many conflicts pays for many pairs and its bound rarely decides.
  if (node.conflicts.size() > kTripleMaxConflicts) return -1;
  std::vector<WeightedEdge> edges;
  std::vector<TripleEdge> triples;
  if (!pairEdges(node, deadline, edges) || !dependentTriples(node, edges, deadline, triples))
    return -1;  // deadline: the search stops next
  if (triples.empty()) return -1;  // the pairwise cover, as h already is
  return minWeightedVertexCover(problem_.numAgents(), edges, 200000, triples);
}

bool CbshSearch::tripleDependent(const CbsNode& node, int a, int b, int x, const PairJoint& ab) {
  // x matters only where it meets the pair's conflict-free choices
  if (!ab.known() || ab.dependent() ||
      !ab.meets(pathOf(node, x), problem_.rules.atTarget == AtTarget::Stay))
    return false;
  // First witnesses of independence: x on its current path (found depth first, usually at
  // once), then a or b on theirs; without one, the joint search over the pair's
  // conflict-free layers and x's MDD.
  const Rules& rules = problem_.rules;
  const AtTarget at = rules.atTarget;
  const long long before = ab.work();
  bool dependent = !ab.avoidable(pathOf(node, x), at == AtTarget::Stay);
  if (dependent) {
    std::shared_ptr<const Mdd> mx = mddOf(node, x);
    dependent = mddsTripleDependent(singlePathMdd(pathOf(node, a), at), *mddOf(node, b), *mx,
                                    rules, 4000, &tripleWork_) &&
                mddsTripleDependent(*mddOf(node, a), singlePathMdd(pathOf(node, b), at), *mx,
                                    rules, 4000, &tripleWork_) &&
                ab.dependentWith(*mx);
  }
  tripleWork_ += ab.work() - before;
  return dependent;
}

const PairJoint& CbshSearch::jointOf(const CbsNode& node, int a, int b) {
  const unsigned long long key =
      (static_cast<unsigned long long>(node.paths[a]) << 32) | static_cast<unsigned>(node.paths[b]);
  if (auto it = joints_.find(key); it != joints_.end()) return it->second;
  if (joints_.size() > 1024) joints_.clear();  // bounded memory
  PairJoint& ab = joints_[key] = PairJoint(mddOf(node, a), mddOf(node, b), problem_.rules);
  tripleWork_ += ab.work();
  return ab;
}

bool CbshSearch::dependentTriples(const CbsNode& node, const std::vector<WeightedEdge>& edges,
                                  const Deadline& deadline, std::vector<TripleEdge>& out) {
  const int n = problem_.numAgents();
  std::vector<std::vector<int>> joined(n);  // per agent: the agents it has a positive edge to
  for (const WeightedEdge& e : edges) {
    joined[e.a].push_back(e.b);
    joined[e.b].push_back(e.a);
  }
  auto isJoined = [&](int u, int v) {
    return std::find(joined[u].begin(), joined[u].end(), v) != joined[u].end();
  };
  for (const ConflictPtr& c : node.conflicts) {
    if (c->agents.size() != 2) continue;
    const int a = c->agents[0], b = c->agents[1];
    if (isJoined(a, b)) continue;  // a positive pair edge already asks more
    const PairJoint* ab = nullptr;  // built at the first triple not in the cache
    for (int x = 0; x < n; ++x) {
      if (x == a || x == b || isJoined(a, x) || isJoined(b, x)) continue;
      TripleKey key{{node.paths[a], node.paths[b], node.paths[x]}};
      std::sort(key.p, key.p + 3);
      auto it = tripleCache_.find(key);
      bool dependent;
      if (it != tripleCache_.end()) {
        dependent = it->second;
      } else {
        if (deadline.expired()) return false;
        if (!ab) ab = &jointOf(node, a, b);
        dependent = tripleDependent(node, a, b, x, *ab);
        if (tripleCache_.size() > 2000000) tripleCache_.clear();  // bounded memory
        tripleCache_.emplace(key, dependent);
      }
      if (dependent) out.push_back({a, b, x});
    }
  }
  return true;
}

CbshSolver::CbshSolver() {
  declareParam("heuristic", "wdg", ParamDomain::oneOf({"cg", "dg", "wdg"}), "high-level heuristic: cg, dg or wdg");
  declareParam("triples", "on", ParamDomain::onOff(),
               "dg/wdg: also three-agent hyperedges (no conflict-free choice of cheapest paths "
               "for three agents whose pairs are independent)");
  declareParam("wdg_budget", "16", ParamDomain::integer(0, 1e6),
               "WDG: expansions of each 2-agent CBS before its lower bound is taken");
  declareIcbsParams();
}

std::string CbshSolver::description() const {
  return "CBSH: ICBS with the CG, DG or WDG heuristic (--param heuristic=cg|dg|wdg, default wdg); "
         "target, corridor and rectangle reasoning and bypass on by default (generalized "
         "rectangles with --param rectangle=generalized); optimal under "
         "every conflict rule, stay or disappear at target; the heuristic applies to sum of "
         "costs only (under makespan it is off: the search is ICBS); refuses fuel and large "
         "agents (shapes or radii: use cbs)";
}

SolveResult CbshSolver::solve(const Problem& problem, const Deadline& deadline) {
  SolveResult bad;
  bad.status = SolveStatus::Error;
  std::string why = discreteAgentsRefusal(problem);
  if (why.empty()) why = refuseLargeAgents(problem, "cbsh");
  if (!why.empty()) {
    bad.message = why;
    return bad;
  }
  // (heuristic is cg, dg or wdg and wdg_budget in [0, 1e6]: checked when they were set)
  const std::string h = param("heuristic");
  const CbshHeuristic kind = h == "cg" ? CbshHeuristic::CG
                             : h == "dg" ? CbshHeuristic::DG
                                         : CbshHeuristic::WDG;
  const CbsOptions options = icbsOptions();
  const double budget = doubleParam("wdg_budget");
  return keepSearch(
      std::make_unique<CbshSearch>(problem, options, kind, static_cast<int>(budget),
                                   boolParam("triples")),
      deadline);
}

void registerCbsh() {
  registerSolver("cbsh", [] { return std::make_unique<CbshSolver>(); });
}

}  // namespace mapf
