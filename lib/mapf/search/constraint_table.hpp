#pragma once
// What one agent's space-time search may not do: vertex, edge and enter constraints over time
// ranges, stored per arrival vertex so a look-up scans only the few entries of that vertex.
// CBS fills it with one agent's constraints; prioritized planning fills it with the
// reservations of earlier agents' paths (ranges up to kForever for agents staying at target)
// and, when cycle conflicts are forbidden, with their moves (MoveReservations).
#include <climits>
#include <vector>

#include <mapf/search/constraint.hpp>

namespace mapf {

constexpr int kForever = INT_MAX;

/// Moves of already planned agents, per time step, so that a new move can be checked for
/// closing a rotating cycle with them (the cycle conflict of length >= 3).
class MoveReservations {
 public:
  void clear() { byTime_.clear(); }
  /// A reserved agent moves from -> to during (t-1, t].
  void add(VertexId from, VertexId to, int t);
  /// Whether the move u -> v arriving at t closes a cycle with reserved moves at t, i.e. a
  /// chain of reserved moves at t leads from v back to u.
  bool closesCycle(VertexId u, VertexId v, int t) const;

 private:
  struct Move {
    VertexId from, to;
  };
  std::vector<std::vector<Move>> byTime_;
};

class ConstraintTable {
 public:
  explicit ConstraintTable(int numVertices = 0) : byVertex_(numVertices) {}

  /// Removes every constraint (cost proportional to the constraints present).
  void clear();

  void add(const Constraint& c);
  /// The agent may not be at v at any time in [t0, t1) (t1 = kForever: never again from t0).
  void addVertex(VertexId v, int t0, int t1);
  void addEdge(VertexId u, VertexId v, int t);
  /// The agent may not do the action u -> v (u == v: wait at v) arriving at any time in
  /// [t0, t1) (large agents: prioritized planning's reservations; corridor ranges).
  void addEdge(VertexId u, VertexId v, int t0, int t1);
  /// The agent may not arrive at v from another vertex at any time in [t0, t1).
  void addEnter(VertexId v, int t0, int t1);
  void setMoveReservations(const MoveReservations* moves) { moves_ = moves; }

  bool vertexBlocked(VertexId v, int t) const;
  /// Whether the action u -> v arriving at t is forbidden (u == v: a wait at v).
  bool actionBlocked(VertexId u, VertexId v, int t) const;
  /// The latest time at which the agent may not be at v (-1: none, kForever: some range
  /// never ends). Under stay-at-target the agent can finish at its target only after it.
  int lastVertexBlock(VertexId v) const;
  /// The latest time after which the agent may stay at v for ever without breaking a wait
  /// constraint (an Edge entry v -> v), i.e. one less than the latest forbidden wait's
  /// arrival (-1: none, kForever: for ever). The goal test takes it with lastVertexBlock.
  int lastWaitBlock(VertexId v) const;
  /// The agent may be at its target for good only after this time (-1: any time), from
  /// Unfinished constraints.
  int unfinishedUntil() const { return unfinishedUntil_; }
  /// The vertex the agent must be at at time t (At constraints), or kNoVertex.
  VertexId requiredAt(int t) const {
    return t >= 0 && t < static_cast<int>(requiredAt_.size()) ? requiredAt_[t] : kNoVertex;
  }
  /// The latest time of an At constraint (-1: none).
  int lastRequired() const { return static_cast<int>(requiredAt_.size()) - 1; }
  /// Every constraint is over or permanent after this time, so a search may treat all times
  /// after it as one (-1 when the table is empty).
  int horizon() const { return horizon_; }

 private:
  struct Entry {
    Constraint::Kind kind;
    VertexId from;  // Edge only
    int t0, t1;     // [t0, t1)
  };
  void push(VertexId v, const Entry& e);

  std::vector<std::vector<Entry>> byVertex_;
  std::vector<VertexId> touched_;  // vertices with entries, to clear them fast
  int horizon_ = -1;
  int unfinishedUntil_ = -1;
  std::vector<VertexId> requiredAt_;  // per time: the vertex of an At constraint, or kNoVertex
  const MoveReservations* moves_ = nullptr;
};

}  // namespace mapf
