#include <mapf/search/step_graph.hpp>

namespace mapf {

StepGraph::StepGraph(const Graph& g) {
  const int n = g.numVertices();
  offsets_.assign(n + 1, 0);
  inOffsets_.assign(n + 1, 0);
  for (VertexId v = 0; v < n; ++v) {
    for (const Edge& e : g.neighbors(v)) {
      if (e.to == v) continue;  // a self-loop is a wait, which every vertex has anyway
      ++offsets_[v + 1];
      ++inOffsets_[e.to + 1];
    }
  }
  for (int v = 0; v < n; ++v) {
    offsets_[v + 1] += offsets_[v];
    inOffsets_[v + 1] += inOffsets_[v];
  }
  out_.resize(offsets_[n]);
  in_.resize(inOffsets_[n]);
  std::vector<int> outFill(offsets_.begin(), offsets_.end() - 1);
  std::vector<int> inFill(inOffsets_.begin(), inOffsets_.end() - 1);
  for (VertexId v = 0; v < n; ++v) {
    for (const Edge& e : g.neighbors(v)) {
      if (e.to == v) continue;
      out_[outFill[v]++] = e.to;
      in_[inFill[e.to]++] = v;
    }
  }
}

bool StepGraph::hasEdge(VertexId u, VertexId v) const {
  for (const VertexId* w = outBegin(u); w != outEnd(u); ++w)
    if (*w == v) return true;
  return false;
}

}  // namespace mapf
