#pragma once
// Exact distances to one goal over an agent's usable subgraph, computed only as far as they
// are asked for: Reverse Resumable A* (Silver 2005). A* runs backwards from the goal towards
// the agent's start; the distance of a vertex is known once the search has closed it, and a
// question about a vertex not yet closed resumes the search until it is. With a consistent
// heuristic (c times the straight-line distance to the start, c the smallest ratio of an
// edge's weight to its length, so never more than the true remainder) every closed vertex's
// distance is exact. A SIPP search asks about the vertices near the agent's shortest paths,
// so most of the map is never expanded, where a full backward Dijkstra search per agent
// would dominate the running time of prioritized planning with many agents.
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/model/graph.hpp>

namespace mapf {

class GoalDistances {
 public:
  /// For agents on `graph` (a usable subgraph of `g`, which gives the positions); both must
  /// outlive this object.
  GoalDistances(const Graph& g, const AgentGraph& graph);

  /// Starts afresh: distances to `goal`, searched towards `start`.
  void reset(VertexId goal, VertexId start);
  /// The shortest distance from v to the goal (+inf when the goal cannot be reached).
  double operator()(VertexId v) {
    return stamp_[v] == cur_ && closed_[v] ? dist_[v] : resume(v);
  }
  /// Vertices expanded since the last reset.
  long long expanded() const { return expanded_; }

 private:
  struct Item {
    double f, g;
    VertexId v;
    bool operator<(const Item& o) const { return f > o.f || (f == o.f && g < o.g); }
  };
  double resume(VertexId v);
  double toStart(VertexId v) const;

  const Graph& g_;
  const AgentGraph& graph_;
  double ratio_ = 0;  // smallest weight / length over the edges: the heuristic's scale
  VertexId goal_ = kNoVertex, start_ = kNoVertex;
  unsigned cur_ = 0;
  std::vector<unsigned> stamp_;
  std::vector<double> dist_;
  std::vector<char> closed_;
  std::vector<Item> open_;
  long long expanded_ = 0;
};

}  // namespace mapf
