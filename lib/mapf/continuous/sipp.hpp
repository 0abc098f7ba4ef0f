#pragma once
// SIPP (Phillips & Likhachev 2011) for one disc agent in continuous time, as the low level
// of CCBS and of prioritized planning (sipp-pp). The search state is (vertex, safe interval of that vertex, number of landmarks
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
// What the agent may not do comes from a SippConstraints: the safe intervals of each vertex
// and the earliest allowed start of each move, asked for as the search reaches them. CCBS's
// constraints (AgentConstraints below, constraint_intervals.hpp) and prioritized planning's
// reservations of earlier agents (reserved_intervals.hpp) are the two implementations.
// Focal variant (bounded-suboptimal CCBS, as ECBS's low level, Barer et al. 2014): given w
// >= 1 and the other agents' current paths (conflict_avoidance.hpp), it expands, among the
// open states with f <= w * f_min, the one whose path so far collides with the fewest other
// agents, then lower f. Counting every collision of a state's whole path would need the
// path per state; each state instead adds to its parent's count the agents that its own step
// collides with (the wait at the parent until departure, then the move, and for a final
// arrival the rest at the goal forever), so a path's count is the sum over its steps (an
// agent met in two steps counts twice). Earliest arrival dominates within a safe interval
// only as long as later arrivals gain nothing; to let SIPP wait for another agent to pass,
// the safe intervals of each vertex but the goal are cut into pieces where the other agents'
// presence there begins and ends, and a state may wait on into the next piece (a later
// state of the same vertex). The pieces keep every plan, so f stays admissible. The guarantee does not depend on the counts: the
// arrival found is at most w times the largest f_min seen, which is a lower bound on the
// optimal arrival (f is admissible and states reopen when improved).
#include <memory>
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

/// A safe interval of a vertex: the agent may be there at every time in [lo, hi] (closed;
/// hi may be +inf).
struct SafeInterval {
  double lo, hi;
};

/// What one SIPP search may not do, asked for lazily. Within one search the answers for a
/// vertex or an edge must not change.
class SippConstraints {
 public:
  virtual ~SippConstraints() = default;
  /// The safe intervals of v, ascending and disjoint, all within [0, inf]; count 0 when the
  /// agent may never be at v. The array stays valid until the next call for v.
  virtual const SafeInterval* safeIntervals(VertexId v, int& count) = 0;
  /// The earliest time >= t at which the agent may start the move along edge e of its
  /// AgentGraph (from `from` to graph.to(e)); +inf when it never may.
  virtual double earliestDeparture(VertexId from, int e, double t) = 0;
};

class ConstraintIntervals;  // constraint_intervals.hpp
class ConflictAvoidance;    // conflict_avoidance.hpp
class GoalDistances;        // goal_distances.hpp

struct SippResult {
  enum class Status { Found, NoPath, Timeout } status = Status::NoPath;
  TimedPath path;  // waypoints; a wait is two consecutive waypoints at one vertex
  double cost = 0;  // arrival time at the goal (for good)
  /// A lower bound on the optimal arrival under the same constraints: `cost` itself for the
  /// optimal search; the focal search's largest f_min seen, with cost <= w * lowerBound.
  double lowerBound = 0;
  long long expanded = 0;
};

/// The focal variant's settings (see above). With w == 1 the search is the optimal one; given
/// the other agents' paths it then breaks ties in f by the fewest collisions with them.
struct SippFocal {
  double w = 1;
  const ConflictAvoidance* others = nullptr;  // the other agents' current paths
  int agent = -1;                             // the agent planned (its index there)
};

class Sipp {
 public:
  /// `graph` is the agent's usable subgraph; it must outlive this object.
  explicit Sipp(const AgentGraph& graph);
  ~Sipp();

  /// Plans from `start` (at t = 0) to `goal` at `speed` under CCBS constraints; `distToGoal`
  /// from graph.distancesTo(goal).
  /// `focal`: the focal variant (nullptr or w == 1: the optimal search, with w == 1 and
  /// `others` breaking ties by conflicts).
  SippResult plan(VertexId start, VertexId goal, double speed,
                  const std::vector<double>& distToGoal, const AgentConstraints& constraints,
                  const Deadline& deadline, const SippFocal* focal = nullptr);
  /// The same under any SippConstraints (no landmarks, no target constraint), with the
  /// distances to the goal computed as the search asks for them (`distToGoal` reset for
  /// this goal and start).
  SippResult plan(VertexId start, VertexId goal, double speed, GoalDistances& distToGoal,
                  SippConstraints& constraints, const Deadline& deadline);

 private:
  struct HeapItem {
    double f, g;
    double toGo;  // distance left to the goal (tie-break)
    int state;
    int conflicts = 0;  // focal variant: the state's conflict count when pushed
  };
  // A landmark of the search: its move (from -> to along edge e), window and duration.
  struct Landmark {
    MoveConstraint move;
    int edge;
    double duration;
    const std::vector<double>* distTo;  // exact distances to move.from
  };

  // The search itself; Constraints is ConstraintIntervals (CCBS: calls resolved at compile
  // time) or any SippConstraints; Dist(v) is the distance from v to the goal.
  template <class Constraints, class Dist>
  SippResult search(VertexId start, VertexId goal, double speed, Dist&& distToGoal,
                    Constraints& constraints,
                    const std::vector<MoveConstraint>& landmarks, double finalArrivalFrom,
                    bool flatBound, const Deadline& deadline, const SippFocal* focal);
  /// Exact distances to v over the usable graph, cached (landmark moves recur).
  const std::vector<double>& distancesTo(VertexId v);
  /// The first state of v's block in this search (layers x safe intervals), made on first use.
  template <class Constraints>
  int blockOf(VertexId v, Constraints& constraints);
  int newStates(VertexId v, int intervals, int layers);

  std::unordered_map<VertexId, std::vector<double>> distCache_;

  const AgentGraph& graph_;
  // CCBS's constraints as a SippConstraints, rebuilt for each plan() call that takes them.
  std::unique_ptr<ConstraintIntervals> constraintIntervals_;
  // Per search: each vertex reached gets a block of layers x intervals states (stamped).
  int layers_ = 1;
  unsigned curStamp_ = 0;
  struct Block {
    unsigned stamp = 0;  // the search that made it
    int first = 0;       // its first state
    int count = 0;       // safe intervals of the vertex
    const SafeInterval* ivs = nullptr;
  };
  std::vector<Block> blocks_;
  // Per state of this search: vertex, interval k in layer L; its best arrival g so far, by
  // departing from `parent` at `depart`.
  struct State {
    VertexId v;
    int parent, k, L;
    double g, depart;
    bool closed;
    int conflicts;  // focal variant: other agents met on the way here (see above)
  };
  std::vector<State> states_;
  std::vector<HeapItem> heap_;
  // Focal variant: each vertex's safe intervals cut into pieces at the times the other
  // agents' paths pass it, so that SIPP may arrive later to let them pass (earliest arrival
  // no longer dominates once conflicts count); waiting on moves into the next piece.
  void splitAtOthers(VertexId v, Block& b);
  const SippFocal* softSplit_ = nullptr;
  VertexId softGoal_ = kNoVertex;
  std::vector<std::vector<SafeInterval>> pieces_;
  std::vector<TimeInterval> occupied_;
};

}  // namespace mapf
