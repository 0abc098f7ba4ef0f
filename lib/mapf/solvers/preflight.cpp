#include <mapf/solvers/preflight.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <mapf/solvers/joint_state_search.hpp>

namespace mapf {

std::string describeVertex(const Problem& problem, VertexId v) {
  if (problem.onGrid()) {
    const Cell c = problem.grid->cellOf(v);
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
  }
  return "vertex " + std::to_string(v);
}

namespace {
std::string formatSpeed(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}
}  // namespace

std::string malformedAgents(const Problem& problem) {
  for (int i = 0; i < problem.numAgents(); ++i) {
    const Agent& a = problem.agents[i];
    if (!problem.g().valid(a.start) || !problem.g().valid(a.goal))
      return "agent " + std::to_string(i) + ": source or target is not a vertex of the graph";
  }
  return "";
}

std::string discreteAgentsRefusal(const Problem& problem) {
  if (std::string bad = malformedAgents(problem); !bad.empty()) return bad;
  for (int i = 0; i < problem.numAgents(); ++i)
    if (problem.agents[i].speed != 1)
      return "agent " + std::to_string(i) + " has speed " + formatSpeed(problem.agents[i].speed) +
             ", but discrete solvers move one edge per time step, which needs speed 1 (speeds are for ccbs)";
  return "";
}

namespace {

// The distinct neighbours of v other than v, edges taken both ways; stops past `most`.
void neighboursOf(const StepGraph& g, VertexId v, size_t most, std::vector<VertexId>& out) {
  out.clear();
  auto add = [&](VertexId u) {
    if (u != v && std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
  };
  for (const VertexId* u = g.outBegin(v); u != g.outEnd(v) && out.size() <= most; ++u) add(*u);
  for (const VertexId* u = g.inBegin(v); u != g.inEnd(v) && out.size() <= most; ++u) add(*u);
}

// The corridors among the components of `seeds`: per vertex its corridor (-1: none) and its
// place along it (0 at one end).
struct Corridors {
  std::vector<int> corridor, place;
  std::vector<VertexId> ends;  // per corridor, its vertex at place 0
};

Corridors findCorridors(const StepGraph& g, const std::vector<VertexId>& seeds) {
  constexpr int kUnseen = -2, kNone = -1, kHere = -3;  // kHere: in the component explored
  Corridors c;
  c.corridor.assign(g.numVertices(), kUnseen);
  c.place.assign(g.numVertices(), -1);
  std::vector<VertexId> component, nb;
  for (VertexId seed : seeds) {
    if (c.corridor[seed] != kUnseen) continue;
    // Breadth-first over the seed's component; it stops at a vertex with three neighbours
    // or one of a component already found not to be a corridor.
    component.assign(1, seed);
    c.corridor[seed] = kHere;
    bool corridor = true;
    long long degrees = 0;  // twice the number of edges
    for (size_t k = 0; k < component.size() && corridor; ++k) {
      neighboursOf(g, component[k], 2, nb);
      corridor = nb.size() <= 2;
      degrees += static_cast<long long>(nb.size());
      for (VertexId u : nb) {
        if (c.corridor[u] == kUnseen) {
          c.corridor[u] = kHere;
          component.push_back(u);
        } else if (c.corridor[u] != kHere) {
          corridor = false;
        }
      }
    }
    for (VertexId v : component) c.corridor[v] = kNone;
    // Connected, of degree at most 2: a simple path when it has one edge less than vertices.
    if (!corridor || degrees / 2 != static_cast<long long>(component.size()) - 1) continue;
    VertexId end = kNoVertex;  // the end of lower id
    for (VertexId v : component) {
      neighboursOf(g, v, 2, nb);
      if (nb.size() <= 1 && (end == kNoVertex || v < end)) end = v;
    }
    const int id = static_cast<int>(c.ends.size());
    c.ends.push_back(end);
    VertexId prev = kNoVertex, v = end;
    for (int i = 0; v != kNoVertex; ++i) {  // walk from the end to the other
      c.corridor[v] = id;
      c.place[v] = i;
      neighboursOf(g, v, 2, nb);
      VertexId next = kNoVertex;
      for (VertexId u : nb)
        if (u != prev) next = u;
      prev = v;
      v = next;
    }
  }
  return c;
}

}  // namespace

std::string corridorPassing(const Problem& problem, const StepGraph& graph) {
  const Rules& rules = problem.rules;
  if (!rules.forbidden.forbids(ConflictKind::Vertex) ||
      !rules.forbidden.forbids(ConflictKind::Swapping) || rules.atTarget != AtTarget::Stay)
    return "";
  std::vector<VertexId> sources;
  for (const Agent& a : problem.agents) sources.push_back(a.start);
  const Corridors c = findCorridors(graph, sources);
  // The agents whose source and target are on one corridor, by corridor and source place.
  std::vector<std::array<int, 3>> order;  // corridor, place of source, agent
  for (int i = 0; i < problem.numAgents(); ++i) {
    const Agent& a = problem.agents[i];
    const int k = c.corridor[a.start];
    if (k >= 0 && c.corridor[a.goal] == k) order.push_back({k, c.place[a.start], i});
  }
  std::sort(order.begin(), order.end());
  for (size_t x = 1; x < order.size(); ++x) {
    if (order[x][0] != order[x - 1][0]) continue;
    const int i = order[x - 1][2], j = order[x][2];  // i's source comes first
    if (c.place[problem.agents[i].goal] < c.place[problem.agents[j].goal]) continue;
    const int first = std::min(i, j), second = std::max(i, j);
    const int k = order[x][0];
    VertexId far = c.ends[k];
    for (VertexId v = 0; v < graph.numVertices(); ++v)
      if (c.corridor[v] == k && c.place[v] > c.place[far]) far = v;
    return "agents " + std::to_string(first) + " and " + std::to_string(second) +
           " would have to pass each other in the corridor from " +
           describeVertex(problem, c.ends[k]) + " to " + describeVertex(problem, far) +
           ", which vertex and swapping conflicts forbid";
  }
  return "";
}

std::string tinyJointSpaceInfeasible(const Problem& problem, const Deadline& deadline) {
  const int n = problem.numAgents();
  double states = std::pow(2.0, n);  // finished or not, per agent
  for (int i = 0; i < n; ++i) states *= problem.g().numVertices();
  if (n > 16 || states > kTinyJointSpace) return "";
  if (solveJointState(problem, deadline, kTinyJointSpace).status != SolveStatus::Infeasible)
    return "";
  char count[32];
  std::snprintf(count, sizeof count, "%.0f", states);
  return "no plan exists: the search over all " + std::string(count) + " joint states of the " +
         std::to_string(n) + " agents reaches no state with every agent at its target";
}

std::string provablyInfeasible(const Problem& problem, const StepGraph& graph,
                               const DistanceTable& distances, const Deadline& deadline) {
  const int n = problem.numAgents();
  for (int i = 0; i < n; ++i) {
    const Agent& a = problem.agents[i];
    if (distances.steps(i, a.start) >= kUnreachable)
      return "agent " + std::to_string(i) + ": target " + describeVertex(problem, a.goal) +
             " is unreachable from its source " + describeVertex(problem, a.start);
  }
  if (!problem.rules.forbidden.forbids(ConflictKind::Vertex)) return "";
  const bool stay = problem.rules.atTarget == AtTarget::Stay;
  std::vector<int> bySource(problem.g().numVertices(), -1), byTarget(problem.g().numVertices(), -1);
  for (int i = 0; i < n; ++i) {
    const Agent& a = problem.agents[i];
    if (bySource[a.start] != -1)
      return "agents " + std::to_string(bySource[a.start]) + " and " + std::to_string(i) +
             " share the source " + describeVertex(problem, a.start) +
             " and vertex conflicts are forbidden";
    bySource[a.start] = i;
    if (!stay) continue;
    if (byTarget[a.goal] != -1)
      return "agents " + std::to_string(byTarget[a.goal]) + " and " + std::to_string(i) +
             " share the target " + describeVertex(problem, a.goal) +
             " where both would stay, and vertex conflicts are forbidden";
    byTarget[a.goal] = i;
  }
  if (deadline.expired()) return "";
  if (std::string why = corridorPassing(problem, graph); !why.empty()) return why;
  return tinyJointSpaceInfeasible(problem, deadline);
}

}  // namespace mapf
