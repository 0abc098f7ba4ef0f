#pragma once
// The graph as discrete MAPF sees it: every edge is one action of one time step, whatever its
// weight. Stored compactly (CSR: one offsets array, one targets array) for the search loops,
// forward and reversed (reverse BFS needs the in-edges of directed roadmaps).
#include <vector>

#include <mapf/model/graph.hpp>

namespace mapf {

class StepGraph {
 public:
  explicit StepGraph(const Graph& g);

  int numVertices() const { return static_cast<int>(offsets_.size()) - 1; }
  /// Out-neighbours of v: [begin, end).
  const VertexId* outBegin(VertexId v) const { return out_.data() + offsets_[v]; }
  const VertexId* outEnd(VertexId v) const { return out_.data() + offsets_[v + 1]; }
  /// In-neighbours of v (vertices u with an edge u -> v).
  const VertexId* inBegin(VertexId v) const { return in_.data() + inOffsets_[v]; }
  const VertexId* inEnd(VertexId v) const { return in_.data() + inOffsets_[v + 1]; }
  bool hasEdge(VertexId u, VertexId v) const;

 private:
  std::vector<int> offsets_, inOffsets_;
  std::vector<VertexId> out_, in_;
};

}  // namespace mapf
