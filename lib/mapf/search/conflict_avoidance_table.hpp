#pragma once
// Where the agents' current paths are, so that a space-time search can prefer, among paths
// of equal cost, the one that meets the fewest others (a tie-breaker only: it never changes
// the cost of the path found). Per vertex, the visits (time, agent): few paths cross one
// vertex, so a short scan is cheap, and memory stays proportional to the paths even on large
// maps. Look-ups skip one agent, so that one table serves every agent replanned from a node;
// paths can be removed, so that a caller can move the table from node to node by the
// difference of their paths.
#include <vector>

#include <mapf/model/plan.hpp>

namespace mapf {

class ConflictAvoidanceTable {
 public:
  /// Removes all paths; the table then covers graphs of numVertices vertices.
  void reset(int numVertices);
  /// Adds agent's path; with staysAtEnd the agent occupies its last vertex for ever after.
  void addPath(int agent, const DiscretePath& path, bool staysAtEnd);
  /// Removes a path added before (same agent, same path).
  void removePath(int agent, const DiscretePath& path);
  /// One visit: the agent is at v at t (and for ever after, with forever). Large agents add
  /// every vertex at which another footprint would overlap theirs.
  void addVisit(int agent, VertexId v, int t, bool forever);
  /// Removes a visit added before (same agent, vertex and time).
  void removeVisit(int agent, VertexId v, int t);
  /// How many added paths of agents other than `self` are at v at time t.
  int count(VertexId v, int t, int self = -1) const {
    int c = 0;
    for (const Visit& e : visits_[v]) {
      if (e.agent == self) continue;
      if (e.t == t || (e.t < 0 && t >= -e.t - 1)) ++c;
    }
    return c;
  }
  /// How many added paths of agents other than `self` move w -> u arriving at t (the
  /// reverse of the move u -> w: a swap).
  int swaps(VertexId u, VertexId w, int t, int self = -1) const {
    int c = 0;
    for (const Visit& e : visits_[w]) {
      if (e.agent == self || e.t != t - 1) continue;  // at w at t-1, not staying there
      for (const Visit& f : visits_[u])
        if (f.agent == e.agent && (f.t == t || f.t == -t - 1)) ++c;
    }
    return c;
  }

 private:
  struct Visit {
    int t;  // the agent is at the vertex at t; -(t+1): there at t and for ever after
    int agent;
  };
  std::vector<std::vector<Visit>> visits_;
  std::vector<VertexId> touched_;
};

}  // namespace mapf
