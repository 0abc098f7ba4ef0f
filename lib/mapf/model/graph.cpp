#include <mapf/model/graph.hpp>

#include <cmath>

namespace mapf {

VertexId Graph::addVertex(const Point& p) {
  positions_.push_back(p);
  out_.emplace_back();
  return numVertices() - 1;
}

void Graph::addEdge(VertexId from, VertexId to, double weight) {
  if (hasEdge(from, to)) return;
  out_[from].push_back(Edge{to, weight});
  ++numEdges_;
}

void Graph::addEdge(VertexId from, VertexId to) { addEdge(from, to, distance(from, to)); }

std::optional<double> Graph::edgeWeight(VertexId from, VertexId to) const {
  for (const Edge& e : out_[from])
    if (e.to == to) return e.weight;
  return std::nullopt;
}

double Graph::distance(VertexId a, VertexId b) const {
  const Point& p = positions_[a];
  const Point& q = positions_[b];
  return std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}

}  // namespace mapf
