#include <mapf/solvers/cbsh_pair_cbs.hpp>

#include <algorithm>
#include <queue>

namespace mapf {

constexpr long long kNoJointPlan = 1LL << 20;

PairCbs::PairCbs(const Problem& problem, const StepGraph& graph, const DistanceTable& distances,
                 bool targetReasoning)
    : problem_(problem),
      distances_(distances),
      finder_(problem.rules, problem.g().numVertices()),
      search_(graph),
      table_(problem.g().numVertices()) {
  finder_.enableTargetReasoning(targetReasoning);
}

bool PairCbs::replan(Node& n, int k, const PairAgent& who, const Deadline& deadline,
                     bool& timedOut) {
  table_.clear();
  for (const Constraint& c : who.constraints) table_.add(c);
  for (const Constraint& c : n.extra[k]) table_.add(c);
  PathQuery q;
  q.self = who.agent;
  q.start = problem_.agents[who.agent].start;
  q.goal = problem_.agents[who.agent].goal;
  q.stepsToGoal = &distances_.toTarget(who.agent);
  q.constraints = &table_;
  q.atTarget = problem_.rules.atTarget;
  q.cost = StepCost::Time;
  PathResult r = search_.findPath(q, deadline);
  if (r.status == PathResult::Status::Timeout) timedOut = true;
  if (r.status != PathResult::Status::Found) return false;
  n.cost[k] = pathCost(r.path, q.goal);
  n.path[k] = std::move(r.path);
  return true;
}

long long PairCbs::lowerBound(const PairAgent& a, const PairAgent& b, int budget,
                              const Deadline& deadline) {
  std::vector<Node> nodes(1);
  nodes[0].path[0] = a.path;
  nodes[0].path[1] = b.path;
  nodes[0].cost[0] = a.cost;
  nodes[0].cost[1] = b.cost;
  auto worse = [&](int x, int y) { return nodes[x].f() > nodes[y].f(); };
  std::priority_queue<int, std::vector<int>, decltype(worse)> open(worse);
  open.push(0);
  const PairAgent* who[2] = {&a, &b};
  for (int expanded = 0; !open.empty(); ++expanded) {
    const int id = open.top();
    if (expanded >= budget) return nodes[id].f();
    if (deadline.expired()) return -1;
    open.pop();
    const ConflictPtr c = finder_.pairConflict(0, nodes[id].path[0], 1, nodes[id].path[1]);
    if (!c) return nodes[id].f();
    for (const std::vector<Constraint>& branch : c->branches) {
      Node child = nodes[id];
      int side = -1;
      for (Constraint k : branch) {
        side = k.agent;
        k.agent = who[side]->agent;
        child.extra[side].push_back(k);
      }
      bool timedOut = false;
      if (!replan(child, side, *who[side], deadline, timedOut)) {
        if (timedOut) return -1;
        continue;
      }
      nodes.push_back(std::move(child));
      open.push(static_cast<int>(nodes.size()) - 1);
    }
  }
  return kNoJointPlan;
}

}  // namespace mapf
