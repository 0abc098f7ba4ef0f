#pragma once
// The part of the graph an agent of a given radius may use, in compact (CSR) form.
// On grids, a disc of radius r may only rest on vertices whose disc does not overlap a
// blocked cell's closed square (distance < r; touching is allowed) and only traverse edges
// whose swept disc (the capsule around the segment) does not overlap one; cells outside the
// map count as blocked (the border is a wall). On roadmaps every vertex and edge is usable.
#include <functional>
#include <memory>
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

class AgentGraph {
 public:
  /// The usable subgraph of `problem` for agents of radius `radius`. When `deadline` expires
  /// while it is built, the graph is incomplete: the caller must check complete().
  AgentGraph(const Problem& problem, double radius, const Deadline& deadline = Deadline::never());
  /// Grids: the subgraph whose vertices v have clear(cell(v), cell(v)) and whose edges u-v
  /// have clear(cell(u), cell(v)) (a footprint resting, and swept along the edge); roadmaps:
  /// every vertex and edge. `radius` is only reported by radius(). `deadline` as above.
  AgentGraph(const Problem& problem, const std::function<bool(Cell, Cell)>& clear,
             double radius, const Deadline& deadline = Deadline::never());

  int numVertices() const { return static_cast<int>(vertexOk_.size()); }
  /// Whether it was built whole (false when the deadline expired first).
  bool complete() const { return complete_; }
  bool usable(VertexId v) const { return vertexOk_[v] != 0; }
  double radius() const { return radius_; }

  // Outgoing usable edges of v: indices [begin(v), end(v)) into to()/weight().
  int begin(VertexId v) const { return offset_[v]; }
  int end(VertexId v) const { return offset_[v + 1]; }
  VertexId to(int e) const { return to_[e]; }
  double weight(int e) const { return weight_[e]; }

  // Incoming usable edges of v: indices [rbegin(v), rend(v)) into from()/rweight().
  int rbegin(VertexId v) const { return rOffset_[v]; }
  int rend(VertexId v) const { return rOffset_[v + 1]; }
  VertexId from(int r) const { return rFrom_[r]; }
  double rweight(int r) const { return rWeight_[r]; }

  /// Shortest distances (in edge weight) from every vertex to `goal` over usable edges
  /// (backward Dijkstra); +inf where the goal is unreachable.
  std::vector<double> distancesTo(VertexId goal) const;

 private:
  double radius_;
  bool complete_ = false;
  std::vector<char> vertexOk_;
  std::vector<int> offset_, to_;
  std::vector<double> weight_;
  std::vector<int> rOffset_, rFrom_;  // reverse edges for the backward search
  std::vector<double> rWeight_;
};

/// Distance from point (px, py) to the closed square of cell (cx, cy).
double pointCellDistance(double px, double py, int cx, int cy);
/// Distance from segment (x0, y0)-(x1, y1) to the closed square of cell (cx, cy).
double segmentCellDistance(double x0, double y0, double x1, double y1, int cx, int cy);
/// True when a disc of radius r at cell centre c overlaps no blocked (or outside) cell.
bool discClear(const GridMap& map, Cell c, double r);
/// True when the disc of radius r swept from the centre of a to the centre of b overlaps no
/// blocked (or outside) cell.
bool sweptDiscClear(const GridMap& map, Cell a, Cell b, double r);

}  // namespace mapf
