#pragma once
// The reservations of prioritized planning in continuous time: the timed paths of the agents
// planned so far, cut into segments (moves, waits, and the rest at the target from the
// arrival on, which lasts forever), each filed under the graph elements (vertices and
// undirected edges) that an agent standing or moving there could touch it from.
//
// Filing: a segment of agent j is filed under vertex v when v is within reach(j) + maxReach of
// the segment's path, and under edge {u, w} when the segment u-w comes that close, maxReach
// being the largest reach of any agent (PairGeometry::reach: a disc about the reference point
// that holds the footprint). Two footprints farther apart than their reaches cannot overlap,
// so every segment that can collide with a later agent at v (or on u-w) is in v's (or u-w's)
// list; the exact intervals come from PairGeometry (reserved_intervals.hpp). For a large
// shape the disc is a coarse filter, never a wrong one. Candidate elements are found through
// a uniform grid of buckets over the vertices' (x, y) (z, on 3D roadmaps, only in the exact
// distance test).
//
// Lists grow in segment order (ids ascending), so a cache that has seen the first k entries
// of a list only needs the rest when more agents have been planned.
#include <vector>

#include <mapf/continuous/disc_motion.hpp>
#include <mapf/model/graph.hpp>
#include <mapf/model/plan.hpp>

namespace mapf {

/// One piece of a planned agent's trajectory: a move, a wait, or its final rest (t1 = +inf).
struct ReservedSegment {
  int agent = -1;
  DiscMotion motion;  // positions and times; the radius is not used
};

class ReservationTable {
 public:
  /// `reach[a]` for every agent a of the problem on graph `g`, which must outlive the table.
  ReservationTable(const Graph& g, std::vector<double> reach);

  /// Files agent `agent`'s path (its last waypoint is where it rests forever).
  void reserve(int agent, const TimedPath& path);
  /// Forgets every reservation.
  void clear();

  int numSegments() const { return static_cast<int>(segments_.size()); }
  const ReservedSegment& segment(int id) const { return segments_[id]; }
  /// The segments filed under vertex v, in the order they were reserved.
  const std::vector<int>& nearVertex(VertexId v) const { return nearVertex_[v]; }
  /// The segments filed under undirected edge `edge` (see edgeOf), in reservation order.
  const std::vector<int>& nearEdge(int edge) const { return nearEdge_[edge]; }
  /// The undirected edge of from -> to, or -1 when the graph has no edge between them.
  int edgeOf(VertexId from, VertexId to) const;

 private:
  struct Box {
    double xlo, ylo, xhi, yhi;
  };
  void file(int id, const ReservedSegment& s);
  template <class F>
  void forCells(const Box& b, F&& f) const;

  const Graph& g_;
  std::vector<double> reach_;
  double maxReach_ = 0;
  // Undirected edges: end vertices; per vertex, (neighbour, edge) sorted by neighbour.
  std::vector<std::pair<VertexId, VertexId>> edgeEnds_;
  std::vector<std::vector<std::pair<VertexId, int>>> edgesAt_;
  // Buckets: the vertices and edges whose box meets each cell.
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cellVertices_, cellEdges_;
  // Reservations.
  std::vector<ReservedSegment> segments_;
  std::vector<std::vector<int>> nearVertex_, nearEdge_;
  // Per filing: stamps that keep an element from being tested twice.
  std::vector<unsigned> vertexSeen_, edgeSeen_;
  unsigned stamp_ = 0;
};

}  // namespace mapf
