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
//
// Large neighbourhood search (sipp-lns) takes agents out and puts them back: withdraw marks an
// agent's segments dead (they stay filed; readers skip them) and reinstate makes them live
// again; forElements names the vertices and edges a segment is filed under, so that a cache
// can forget what it computed there.
#include <algorithm>
#include <cmath>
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
  /// Marks agent's segments (those reserved since its last withdraw or reinstate) dead and
  /// returns their ids.
  std::vector<int> withdraw(int agent);
  /// Makes the segments `ids` (withdrawn from `agent`, whose current ones must be withdrawn)
  /// live again: they are the agent's again.
  void reinstate(int agent, const std::vector<int>& ids);
  /// Whether segment `id` is live (not withdrawn).
  bool live(int id) const { return live_[id] != 0; }
  /// Segments reserved and live.
  int numLive() const { return numLive_; }
  /// Calls vertexFn(v) for every vertex and edgeFn(edge) for every undirected edge segment
  /// `id` is filed under.
  template <class V, class E>
  void forElements(int id, V&& vertexFn, E&& edgeFn);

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
  Vector3 position(VertexId v) const {
    const Point& p = g_.position(v);
    return {p.x, p.y, p.z};
  }
  // Distance between segments p0-p1 and q0-q1 (either may be a point).
  static double segmentDistance(Vector3 p0, Vector3 p1, Vector3 q0, Vector3 q1);
  // Slack on the filing distance: rounding, and point agents, whose reach is 0 (they
  // interact where they share a point, within kPointShareTolerance).
  static constexpr double kFilingSlack = 1e-6;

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
  std::vector<char> live_;                      // per segment
  std::vector<std::vector<int>> agentSegments_;  // per agent: its current segments
  int numLive_ = 0;
  // Per filing: stamps that keep an element from being tested twice.
  std::vector<unsigned> vertexSeen_, edgeSeen_;
  unsigned stamp_ = 0;
};

template <class F>
void ReservationTable::forCells(const Box& b, F&& f) const {
  auto index = [&](double v, double origin, int count) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), 0, count - 1);
  };
  const int cx0 = index(b.xlo, x0_, nx_), cx1 = index(b.xhi, x0_, nx_);
  const int cy0 = index(b.ylo, y0_, ny_), cy1 = index(b.yhi, y0_, ny_);
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x) f(static_cast<size_t>(y) * nx_ + x);
}

template <class V, class E>
void ReservationTable::forElements(int id, V&& vertexFn, E&& edgeFn) {
  const ReservedSegment& s = segments_[id];
  const double range = reach_[s.agent] + maxReach_ + kFilingSlack;
  const Vector3 p = s.motion.from, q = s.motion.to;
  const Box box{std::min(p.x, q.x) - range, std::min(p.y, q.y) - range,
                std::max(p.x, q.x) + range, std::max(p.y, q.y) + range};
  if (++stamp_ == 0) {
    std::fill(vertexSeen_.begin(), vertexSeen_.end(), 0);
    std::fill(edgeSeen_.begin(), edgeSeen_.end(), 0);
    stamp_ = 1;
  }
  forCells(box, [&](size_t c) {
    for (VertexId v : cellVertices_[c]) {
      if (vertexSeen_[v] == stamp_) continue;
      vertexSeen_[v] = stamp_;
      const Vector3 x = position(v);
      if (segmentDistance(p, q, x, x) < range) vertexFn(v);
    }
    for (int e : cellEdges_[c]) {
      if (edgeSeen_[e] == stamp_) continue;
      edgeSeen_[e] = stamp_;
      if (segmentDistance(p, q, position(edgeEnds_[e].first), position(edgeEnds_[e].second)) < range)
        edgeFn(e);
    }
  });
}

}  // namespace mapf
