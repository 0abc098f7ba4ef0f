#pragma once
// Soft SIPP: SIPP in continuous time for one agent against the reservations of the others
// (reservation_table.hpp) where a reservation may be violated at a cost, after SIPPS of
// MAPF-LNS2 (Li et al., AAAI 2022). The search minimises first the number of collisions,
// then the arrival time at the target (for good).
//
// Collisions are counted per place and per agent met there:
// - each vertex's timeline is cut into pieces at the ends of the other agents' unsafe
//   intervals there (PairGeometry::presenceOverlap, merged per agent); a piece's count is
//   the number of agents the agent would overlap resting at the vertex during it (0: safe);
// - each move's start times are cut the same way by the agents whose motions the move would
//   overlap (PairGeometry::unsafeStarts, merged per agent);
// - entering a piece of a vertex (by a move or by waiting into it) costs its count, a move
//   its start time's count, and the rest at the target, from the arrival on, the counts of
//   the target's later pieces.
// A path's collision count is the sum; it is 0 exactly when the path avoids every
// reservation (it is then a path that SIPP, sipp.hpp, finds too), and an agent met at two
// places counts twice.
//
// States are (vertex, piece); one piece holds labels (collisions, arrival), none dominated
// by another (fewer or equal collisions and an earlier or equal arrival): a later arrival
// with fewer collisions is kept beside an earlier one with more. Labels are expanded in
// lexicographic order of (collisions, arrival + distance to the target / speed), so the
// first label at the target (with its rest counted) is a minimum: fewest collisions, then
// earliest arrival. A label waits in its piece as long as it likes (no cost), departs at the
// earliest start of each piece of a move's start times that leads into a piece of the next
// vertex, or waits into the vertex's next piece.
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/goal_distances.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/reservation_table.hpp>
#include <mapf/continuous/sipp.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

struct SoftSippResult {
  SippResult::Status status = SippResult::Status::NoPath;
  TimedPath path;
  long long collisions = 0;  // the path's collision count (above)
  long long expanded = 0;    // labels expanded
};

/// A timeline cut into pieces: piece i covers [start[i], start[i + 1]] (the last one up to
/// +inf) and meets count[i] agents.
struct CollisionTimeline {
  std::vector<double> start;
  std::vector<int> count;
  int pieces() const { return static_cast<int>(start.size()); }
  double end(int i) const { return i + 1 < pieces() ? start[i + 1] : kInf; }
};

/// The timeline from `from` on of unsafe open intervals tagged with the agent they belong to
/// (any order; an agent's overlapping intervals count once).
CollisionTimeline collisionTimeline(std::vector<std::pair<int, TimeInterval>> unsafe, double from);

class SoftSipp {
 public:
  /// For agents on `graph` (a usable subgraph of `g`, the table's graph). All must outlive
  /// this object.
  SoftSipp(const ReservationTable& table, const Graph& g, const AgentGraph& graph,
           const PairGeometry& geometry);

  /// Plans `agent` from `start` (at t = 0) to `goal` at `speed` against the table's live
  /// reservations of every other agent; `distToGoal` reset for this goal and start.
  SoftSippResult plan(int agent, VertexId start, VertexId goal, double speed,
                      GoalDistances& distToGoal, const Deadline& deadline);

 private:
  struct Label {
    VertexId v;
    int piece;
    long long c;
    double g;       // arrival (or, after a wait into the piece, its start)
    int parent;     // label index, -1 at the start
    double depart;  // departure from the parent's vertex (moves)
    bool wait;      // made by waiting into the piece from the parent
    bool dead;      // dominated by a later label
  };
  struct HeapItem {
    long long c;
    double f, g;
    int label;
    bool terminal;  // the label at the target with its rest counted in c
  };
  const CollisionTimeline& vertexTimeline(VertexId v);
  const CollisionTimeline& edgeTimeline(VertexId from, int e);
  // Adds a label unless one of the piece's labels dominates it.
  void push(VertexId v, int piece, long long c, double g, int parent, double depart, bool wait);
  TimedPath reconstruct(int label) const;

  const ReservationTable& table_;
  const Graph& g_;
  const AgentGraph& graph_;
  const PairGeometry& geometry_;
  std::vector<int> tableEdge_;  // per edge of graph_: the table's undirected edge
  // Per search.
  int agent_ = -1;
  double speed_ = 1;
  GoalDistances* dist_ = nullptr;
  unsigned stamp_ = 0;
  std::vector<unsigned> vertexStamp_, edgeStamp_;
  std::vector<CollisionTimeline> vertexTimelines_, edgeTimelines_;
  std::vector<unsigned> labelStamp_;           // per vertex: whether labels_ of it are this search's
  std::vector<std::vector<std::vector<int>>> pieceLabels_;  // per vertex, per piece: live labels
  std::vector<Label> labels_;
  std::vector<HeapItem> heap_;
};

}  // namespace mapf
