#include <mapf/solvers/preflight.hpp>

#include <cstdio>
#include <vector>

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

std::string provablyInfeasible(const Problem& problem, const DistanceTable& distances) {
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
  return "";
}

}  // namespace mapf
