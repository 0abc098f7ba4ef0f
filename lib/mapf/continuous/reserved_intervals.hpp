#pragma once
// Prioritized planning's SippConstraints: what the reservations of the earlier agents
// (reservation_table.hpp) leave to an agent of one footprint and speed.
//
// - Vertex v: the unsafe intervals are the open intervals of time during which the agent
//   resting at v would overlap some reserved segment (PairGeometry::presenceOverlap; an agent
//   resting at its target forever makes an interval without end); the safe intervals are
//   what is left of [0, inf).
// - Edge e = v -> w: the unsafe intervals are the open intervals of start times at which the
//   move along e would overlap some reserved segment (PairGeometry::unsafeStarts, exact).
// Intervals that overlap or touch are merged (touching ones leave only an instant, at which
// nothing could be done). Both are computed when the search first asks and kept: a later
// agent of the same footprint and speed reuses them, adding only the segments reserved since
// (the table's lists grow at their ends).
#include <utility>
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/reservation_table.hpp>
#include <mapf/continuous/sipp.hpp>

namespace mapf {

class ReservedIntervals final : public SippConstraints {
 public:
  /// For agents with `graph` (their usable subgraph of `g`, the table's graph) and `speed`.
  /// All must outlive this object.
  ReservedIntervals(const ReservationTable& table, const Graph& g, const AgentGraph& graph,
                    const PairGeometry& geometry, double speed);

  /// The agent planned next (any agent of this footprint and speed; PairGeometry names it).
  void setAgent(int agent) { agent_ = agent; }

  const SafeInterval* safeIntervals(VertexId v, int& count) override;
  double earliestDeparture(VertexId from, int e, double t) override;

  /// Forgets what the caches hold about the vertices and edges where the segments `ids` are
  /// filed (the segments were withdrawn from the table or reinstated: dead segments are left
  /// out).
  void invalidate(ReservationTable& table, const std::vector<int>& ids);

  /// Bytes held by the caches, about (for a memory budget across footprints and speeds).
  size_t bytes() const;

 private:
  struct VertexEntry {
    int version = -1;  // the table's numSegments() when last brought up to date
    int seen = 0;      // entries of the table's list already taken into account
    std::vector<TimeInterval> unsafe;
    std::vector<SafeInterval> safe;
  };
  struct EdgeEntry {
    int version = -1;
    int seen = 0;
    std::vector<TimeInterval> unsafe;
  };
  void update(VertexId v, VertexEntry& entry);
  void update(VertexId from, int e, EdgeEntry& entry);

  const ReservationTable& table_;
  const Graph& g_;
  const AgentGraph& graph_;
  const PairGeometry& geometry_;
  double speed_;
  int agent_ = -1;
  std::vector<VertexEntry> vertices_;
  std::vector<EdgeEntry> edges_;
  std::vector<int> tableEdge_;  // per edge of graph_: the table's undirected edge
  std::vector<std::pair<int, int>> graphEdges_;  // per undirected edge of the table: graph_'s (-1: none)
  size_t intervals_ = 0;  // unsafe intervals held
};

/// Sorts `ivs` and merges the intervals that overlap or touch.
void mergeIntervals(std::vector<TimeInterval>& ivs);

}  // namespace mapf
