#include <mapf/validate/discrete_validator.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include <mapf/validate/rotation_cycles.hpp>

namespace mapf {

namespace {

// "(x, y)" on grids, "vertex 17" on roadmaps and for ids that are not vertices.
std::string place(const Problem& problem, VertexId v) {
  if (problem.onGrid() && problem.g().valid(v)) {
    const Cell c = problem.grid->cellOf(v);
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
  }
  return "vertex " + std::to_string(v);
}

// ---- path checks -----------------------------------------------------------------------

// Checks one agent's path; returns false when the path cannot take part in conflict checks
// (empty, or a step that is not a vertex).
bool checkPath(const Problem& problem, int agent, const DiscretePath& path,
               std::vector<std::string>& errors) {
  const std::string who = "agent " + std::to_string(agent) + ": ";
  if (path.empty()) {
    errors.push_back(who + "path is empty");
    return false;
  }
  const Graph& g = problem.g();
  bool allVertices = true;
  for (size_t t = 0; t < path.size(); ++t)
    if (!g.valid(path[t])) {
      errors.push_back(who + "step " + std::to_string(t) + " is " + place(problem, path[t]) +
                       ", which is not a vertex of the graph");
      allVertices = false;
    }
  const Agent& a = problem.agents[agent];
  if (path.front() != a.start)
    errors.push_back(who + "path starts at " + place(problem, path.front()) +
                     ", not at its source " + place(problem, a.start));
  if (path.back() != a.goal)
    errors.push_back(who + "path ends at " + place(problem, path.back()) +
                     ", not at its target " + place(problem, a.goal));
  for (size_t t = 1; t < path.size(); ++t) {
    const VertexId u = path[t - 1], v = path[t];
    if (u == v || !g.valid(u) || !g.valid(v) || g.hasEdge(u, v)) continue;
    errors.push_back(who + "step " + std::to_string(t - 1) + " -> " + std::to_string(t) +
                     " moves from " + place(problem, u) + " to " + place(problem, v) +
                     ", which is not an edge");
  }
  return allVertices;
}

// ---- where agents are ------------------------------------------------------------------

class Timeline {
 public:
  Timeline(const DiscretePlan& plan, std::vector<bool> checked, AtTarget atTarget)
      : plan_(plan), checked_(std::move(checked)), atTarget_(atTarget) {
    for (size_t i = 0; i < checked_.size(); ++i)
      if (checked_[i]) horizon_ = std::max(horizon_, int(plan_.paths[i].size()) - 1);
  }
  int numAgents() const { return int(checked_.size()); }
  int horizon() const { return horizon_; }  // last time step; -1 when no path is checked

  /// Agent i's vertex at step t, or kNoVertex when it is not on the graph then.
  VertexId at(int i, int t) const {
    if (!checked_[i]) return kNoVertex;
    const DiscretePath& p = plan_.paths[i];
    if (t < int(p.size())) return p[t];
    return atTarget_ == AtTarget::Stay ? p.back() : kNoVertex;
  }

 private:
  const DiscretePlan& plan_;
  std::vector<bool> checked_;
  AtTarget atTarget_;
  int horizon_ = -1;
};

// ---- conflicts of one time step --------------------------------------------------------

struct Move {
  int agent;
  VertexId from, to;
};

std::uint64_t edgeKey(VertexId u, VertexId v) {
  return (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v);
}

// Who is where at step t, who was where at t-1, and who moved how in between.
struct Step {
  int t;
  std::unordered_map<VertexId, std::vector<int>> now, before;  // vertex -> agents, ascending
  std::vector<Move> moves;
  std::unordered_map<std::uint64_t, std::vector<int>> byEdge;  // (u, v) -> agents, ascending
};

Step gatherStep(const Timeline& tl, int t) {
  Step s;
  s.t = t;
  for (int i = 0; i < tl.numAgents(); ++i) {
    const VertexId v = tl.at(i, t);
    if (v != kNoVertex) s.now[v].push_back(i);
    if (t == 0) continue;
    const VertexId u = tl.at(i, t - 1);
    if (u != kNoVertex) s.before[u].push_back(i);
    if (u != kNoVertex && v != kNoVertex && u != v) {
      s.moves.push_back(Move{i, u, v});
      s.byEdge[edgeKey(u, v)].push_back(i);
    }
  }
  return s;
}

void addPairs(ConflictKind kind, const std::vector<int>& agents, int t,
              std::vector<ConflictReport>& out) {
  for (size_t a = 0; a < agents.size(); ++a)
    for (size_t b = a + 1; b < agents.size(); ++b)
      out.push_back(ConflictReport{kind, {agents[a], agents[b]}, t});
}

void vertexConflicts(const Step& s, std::vector<ConflictReport>& out) {
  for (const auto& [v, agents] : s.now) addPairs(ConflictKind::Vertex, agents, s.t, out);
}

void edgeConflicts(const Step& s, std::vector<ConflictReport>& out) {
  for (const auto& [key, agents] : s.byEdge) addPairs(ConflictKind::Edge, agents, s.t, out);
}

void followingConflicts(const Step& s, std::vector<ConflictReport>& out) {
  for (const Move& m : s.moves) {
    auto it = s.before.find(m.to);
    if (it == s.before.end()) continue;
    for (int leader : it->second) out.push_back(ConflictReport{ConflictKind::Following,
                                                               {m.agent, leader}, s.t});
  }
}

void swappingConflicts(const Step& s, std::vector<ConflictReport>& out) {
  for (const Move& m : s.moves) {
    auto it = s.byEdge.find(edgeKey(m.to, m.from));
    if (it == s.byEdge.end()) continue;
    for (int other : it->second)
      if (m.agent < other)
        out.push_back(ConflictReport{ConflictKind::Swapping, {m.agent, other}, s.t});
  }
}

// Each rotation of vertices, times each choice of one agent per move of it.
void cycleConflicts(const Step& s, std::vector<ConflictReport>& out,
                    std::vector<std::string>& errors) {
  std::vector<std::pair<VertexId, VertexId>> vertexMoves;
  for (const Move& m : s.moves) vertexMoves.emplace_back(m.from, m.to);
  const RotationSearch rotations = findRotations(std::move(vertexMoves));
  long long reportBudget = 100000;  // guards against products of agents sharing vertices
  bool complete = rotations.complete;
  for (const std::vector<VertexId>& cycle : rotations.cycles) {
    std::vector<const std::vector<int>*> movers;
    for (size_t k = 0; k < cycle.size(); ++k)
      movers.push_back(&s.byEdge.at(edgeKey(cycle[k], cycle[(k + 1) % cycle.size()])));
    std::vector<size_t> choice(cycle.size(), 0);  // an odometer over the movers' lists
    while (true) {
      if (--reportBudget < 0) {
        complete = false;
        break;
      }
      ConflictReport c{ConflictKind::Cycle, {}, s.t};
      for (size_t k = 0; k < cycle.size(); ++k) c.agents.push_back((*movers[k])[choice[k]]);
      std::sort(c.agents.begin(), c.agents.end());
      out.push_back(std::move(c));
      size_t k = 0;
      while (k < choice.size() && ++choice[k] == movers[k]->size()) choice[k++] = 0;
      if (k == choice.size()) break;
    }
    if (!complete) break;
  }
  if (!complete)
    errors.push_back("step " + std::to_string(s.t) +
                     ": too many agents share vertices in rotations; not every cycle "
                     "conflict of this step is listed");
}

void findConflicts(const Timeline& tl, const ConflictSet& forbidden, ValidationReport& r) {
  for (int t = 0; t <= tl.horizon(); ++t) {
    const Step s = gatherStep(tl, t);
    if (forbidden.forbids(ConflictKind::Vertex)) vertexConflicts(s, r.conflicts);
    if (forbidden.forbids(ConflictKind::Edge)) edgeConflicts(s, r.conflicts);
    if (forbidden.forbids(ConflictKind::Following)) followingConflicts(s, r.conflicts);
    if (forbidden.forbids(ConflictKind::Cycle)) cycleConflicts(s, r.conflicts, r.errors);
    if (forbidden.forbids(ConflictKind::Swapping)) swappingConflicts(s, r.conflicts);
  }
  std::sort(r.conflicts.begin(), r.conflicts.end(),
            [](const ConflictReport& a, const ConflictReport& b) {
              return std::tie(a.t, a.kind, a.agents) < std::tie(b.t, b.kind, b.agents);
            });
}

// ---- costs -------------------------------------------------------------------------------

// The step from which the agent is at its target for good; the last step when it never is.
int costOfPath(const DiscretePath& path, VertexId target) {
  if (path.empty()) return 0;
  int t = int(path.size()) - 1;
  if (path[t] != target) return t;
  while (t > 0 && path[t - 1] == target) --t;
  return t;
}

int fuelOfPath(const DiscretePath& path) {
  int moves = 0;
  for (size_t t = 1; t < path.size(); ++t) moves += path[t] != path[t - 1] ? 1 : 0;
  return moves;
}

}  // namespace

ValidationReport validateDiscretePlan(const Problem& problem, const DiscretePlan& plan) {
  ValidationReport r;
  const int numPaths = int(plan.paths.size());
  if (numPaths != problem.numAgents())
    r.errors.push_back("plan has " + std::to_string(numPaths) + " paths but the problem has " +
                       std::to_string(problem.numAgents()) + " agents");
  const int n = std::min(numPaths, problem.numAgents());

  std::vector<bool> checked(n);
  for (int i = 0; i < n; ++i) checked[i] = checkPath(problem, i, plan.paths[i], r.errors);

  findConflicts(Timeline(plan, checked, problem.rules.atTarget), problem.rules.forbidden, r);

  for (int i = 0; i < n; ++i) {
    const int cost = costOfPath(plan.paths[i], problem.agents[i].goal);
    r.soc += cost;
    r.makespan = std::max(r.makespan, double(cost));
    r.fuel += fuelOfPath(plan.paths[i]);
  }
  r.valid = r.errors.empty() && r.conflicts.empty();
  return r;
}

}  // namespace mapf
