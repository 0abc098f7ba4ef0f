#include <mapf/model/graph.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

namespace {
std::string number(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", d);
  return buf;
}
}  // namespace

std::string edgeWeightRefusal(const Graph& graph, VertexId from, VertexId to, double weight) {
  const Point &a = graph.position(from), &b = graph.position(to);
  const double d = graph.distance(from, to);
  if (!(weight >= 0)) return "weight " + number(weight) + " is not a length (>= 0)";
  if (d > 0 && weight == 0)
    return "weight 0 would make the move between two points free (a weight is the edge's length)";
  const double scale = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z), std::fabs(b.x),
                                 std::fabs(b.y), std::fabs(b.z)});
  if (weight < d - 2e-5 * (scale + d))
    return "weight " + number(weight) + " is below the distance " + number(d) +
           " between its vertices (a weight is the edge's length, at least the straight line)";
  return "";
}

}  // namespace mapf
