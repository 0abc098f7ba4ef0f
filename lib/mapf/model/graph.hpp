#pragma once
// The graph G = (V, E) of the paper: vertices with coordinates (2D or 3D) and directed,
// weighted edges. Grids and roadmaps are both Graphs; an undirected edge is stored once
// each way. Vertex ids are dense, 0..numVertices()-1.
#include <optional>
#include <vector>

namespace mapf {

using VertexId = int;
constexpr VertexId kNoVertex = -1;

struct Point {
  double x = 0, y = 0, z = 0;
};

struct Edge {
  VertexId to;
  double weight;  // Euclidean length unless the file says otherwise
};

class Graph {
 public:
  explicit Graph(int dimension = 2) : dimension_(dimension) {}

  VertexId addVertex(const Point& p);
  /// Adds the directed edge from -> to; a second call for the same pair is ignored.
  void addEdge(VertexId from, VertexId to, double weight);
  /// Adds from -> to with weight = Euclidean distance of the two vertices.
  void addEdge(VertexId from, VertexId to);

  int numVertices() const { return static_cast<int>(positions_.size()); }
  int numEdges() const { return numEdges_; }  // directed edges
  int dimension() const { return dimension_; }
  void setDimension(int d) { dimension_ = d; }

  const Point& position(VertexId v) const { return positions_[v]; }
  const std::vector<Edge>& neighbors(VertexId v) const { return out_[v]; }
  bool hasEdge(VertexId from, VertexId to) const { return edgeWeight(from, to).has_value(); }
  std::optional<double> edgeWeight(VertexId from, VertexId to) const;
  bool valid(VertexId v) const { return v >= 0 && v < numVertices(); }

  double distance(VertexId a, VertexId b) const;  // Euclidean, between coordinates

 private:
  int dimension_;
  int numEdges_ = 0;
  std::vector<Point> positions_;
  std::vector<std::vector<Edge>> out_;
};

}  // namespace mapf
