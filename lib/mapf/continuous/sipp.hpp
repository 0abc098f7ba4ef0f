#pragma once
// SIPP (Phillips & Likhachev 2011) for one disc agent in continuous time, as the CCBS low
// level. The search state is (vertex, safe interval of that vertex, number of landmarks
// already passed); g is the earliest arrival time in the safe interval, which dominates
// every later arrival in it because the agent may wait there.
//
// Constraints (CCBS, Andreychuk et al. 2019/2022):
// - MoveConstraint: the agent may not START the move from -> to at a time in [t1, t2).
// - VertexConstraint: the agent may not be at v at any time in the OPEN interval (t1, t2)
//   (so leaving v exactly at t1 or arriving exactly at t2 is allowed; safe intervals are
//   closed).
// - Landmarks (positive constraints, disjoint splitting): the agent must start the move
//   from -> to at some time in [t1, t2). Landmarks must have pairwise disjoint windows; they
//   are passed in time order (a layer per landmark).
// Agents stay at their target after arrival forever: the goal test requires the target's
// safe interval to be unbounded. With a target constraint (finalArrivalFrom = T), arrivals
// into that interval before T are ordinary states (the agent may wait and leave again) and
// arrivals at T or later go to a separate goal state, so earliest-arrival dominance still
// holds; a move into it may also depart late so as to arrive exactly at T.
// h: in the last layer, the exact backward-Dijkstra distance to the goal / speed; in a layer
// with landmarks still ahead, the earliest completion through them (exact distances to the
// next landmark's move, its window, then the rest of the chain), and a state that can no
// longer start the next landmark's move within its window is pruned. Without that, a search
// whose landmarks cannot all be met (common under disjoint splitting) sweeps every state of
// every layer before it answers "no path".
#include <unordered_map>
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/disc_motion.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

struct MoveConstraint {
  VertexId from = kNoVertex, to = kNoVertex;
  double t1 = 0, t2 = 0;  // start times [t1, t2)
};
struct VertexConstraint {
  VertexId v = kNoVertex;
  double t1 = 0, t2 = 0;  // presence times (t1, t2)
};
struct AgentConstraints {
  std::vector<MoveConstraint> moves;
  std::vector<VertexConstraint> vertices;
  std::vector<MoveConstraint> landmarks;
  /// Target constraint: the agent's final arrival at its goal (from which it stays there
  /// forever) must be at this time or later; it may still pass or visit the goal before.
  double finalArrivalFrom = -kInf;
};

struct SippResult {
  enum class Status { Found, NoPath, Timeout } status = Status::NoPath;
  TimedPath path;  // waypoints; a wait is two consecutive waypoints at one vertex
  double cost = 0;  // arrival time at the goal (for good)
  long long expanded = 0;
};

class Sipp {
 public:
  /// `graph` is the agent's usable subgraph; it must outlive this object.
  explicit Sipp(const AgentGraph& graph) : graph_(graph) {}

  /// Plans from `start` (at t = 0) to `goal` at `speed`; `distToGoal` from
  /// graph.distancesTo(goal).
  SippResult plan(VertexId start, VertexId goal, double speed,
                  const std::vector<double>& distToGoal, const AgentConstraints& constraints,
                  const Deadline& deadline);

 private:
  struct SafeInterval {
    double lo, hi;  // closed [lo, hi]; hi may be +inf
  };
  struct HeapItem {
    double f, g;
    double toGo;  // distance left to the goal (tie-break)
    int state;
  };

  void buildIntervals(const std::vector<VertexConstraint>& cons);
  void buildMoveIndex(const std::vector<MoveConstraint>& cons);
  void reset();
  const SafeInterval* intervals(VertexId v, int& count) const;
  int stateId(VertexId v, int k) const { return ivFirst_[v] < 0 ? v : numV_ + ivFirst_[v] + k; }
  double earliestDeparture(VertexId from, VertexId to, double t) const;
  /// Exact distances to v over the usable graph, cached (landmark moves recur).
  const std::vector<double>& distancesTo(VertexId v);

  std::unordered_map<VertexId, std::vector<double>> distCache_;

  const AgentGraph& graph_;
  int numV_ = 0;
  // Safe intervals of constrained vertices (others have one: [0, inf]).
  std::vector<int> ivFirst_, ivCount_;
  std::vector<SafeInterval> ivs_;
  std::vector<VertexId> ivVertex_;  // vertex of each entry of ivs_
  std::vector<VertexId> touchedV_;
  // Move constraints sorted by (from, to, t1); moveFirst_[from] indexes the first one.
  std::vector<MoveConstraint> moves_;
  std::vector<int> moveFirst_;
  // Per-search state arrays (index: state + layer * statesPerLayer), stamped for reuse.
  std::vector<unsigned> stamp_;
  std::vector<double> g_, depart_;
  std::vector<int> parent_;
  std::vector<char> closed_;
  unsigned curStamp_ = 0;
  std::vector<HeapItem> heap_;
};

}  // namespace mapf
