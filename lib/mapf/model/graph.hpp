#pragma once
// The graph G = (V, E) of the paper: vertices with coordinates (2D or 3D) and directed,
// weighted edges. Grids and roadmaps are both Graphs; an undirected edge is stored once
// each way. Vertex ids are dense, 0..numVertices()-1.
#include <optional>
#include <string>
#include <vector>

namespace mapf {

/// A vertex of a Graph: 0..numVertices()-1.
using VertexId = int;
/// No vertex (not found, not set).
constexpr VertexId kNoVertex = -1;

/// A position in the plane (z = 0) or in space.
struct Point {
  double x = 0;  ///< first coordinate
  double y = 0;  ///< second coordinate
  double z = 0;  ///< third coordinate (0 in 2D)
};

/// A directed edge as stored in its tail's adjacency list.
struct Edge {
  VertexId to;    ///< the head vertex
  double weight;  ///< the move's cost: the Euclidean length unless the file says otherwise
};

/// The paper's graph G = (V, E): vertices with coordinates, directed weighted edges.
class Graph {
 public:
  /// An empty graph in 2 or 3 dimensions.
  explicit Graph(int dimension = 2) : dimension_(dimension) {}

  /// Adds a vertex at p and returns its id (the next one).
  VertexId addVertex(const Point& p);
  /// Adds the directed edge from -> to; a second call for the same pair is ignored.
  void addEdge(VertexId from, VertexId to, double weight);
  /// Adds from -> to with weight = Euclidean distance of the two vertices.
  void addEdge(VertexId from, VertexId to);

  /// The number of vertices.
  int numVertices() const { return static_cast<int>(positions_.size()); }
  /// The number of directed edges (an undirected edge counts twice).
  int numEdges() const { return numEdges_; }
  /// 2 or 3.
  int dimension() const { return dimension_; }
  void setDimension(int d) { dimension_ = d; }  ///< sets the dimension (2 or 3)

  /// The coordinates of vertex v.
  const Point& position(VertexId v) const { return positions_[v]; }
  /// The edges out of v.
  const std::vector<Edge>& neighbors(VertexId v) const { return out_[v]; }
  /// Whether the directed edge from -> to exists.
  bool hasEdge(VertexId from, VertexId to) const { return edgeWeight(from, to).has_value(); }
  /// The weight of the edge from -> to, nullopt when there is none.
  std::optional<double> edgeWeight(VertexId from, VertexId to) const;
  /// Whether v is a vertex of this graph.
  bool valid(VertexId v) const { return v >= 0 && v < numVertices(); }

  /// The Euclidean distance between the coordinates of a and b.
  double distance(VertexId a, VertexId b) const;

 private:
  int dimension_;
  int numEdges_ = 0;
  std::vector<Point> positions_;
  std::vector<std::vector<Edge>> out_;
};

/// Why `weight` cannot be the weight of the edge from -> to of `graph` (from != to), or ""
/// when it can. A weight is the edge's length (in continuous time a move takes length /
/// speed; discrete time counts one step per move whatever the weight): at least the
/// Euclidean distance between the two vertices, up to the rounding of coordinates written
/// with 6 significant digits (as OMPL writes them), 2e-5 x (the distance + the largest
/// coordinate's magnitude); and > 0 unless the two vertices are at one point, so that no
/// move between two points is free.
std::string edgeWeightRefusal(const Graph& graph, VertexId from, VertexId to, double weight);

}  // namespace mapf
