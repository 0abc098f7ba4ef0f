#pragma once
// The low level of CBS and of prioritized planning: A* over (vertex, time) for one agent of a
// discrete MAPF problem (each action -- a move along an edge or a wait -- takes one time step),
// around a ConstraintTable.
//
// Cost: StepCost::Time counts every step until the agent is at its target for good (the
// paper's per-agent cost, for sum of costs and makespan); StepCost::Fuel counts only moves
// (waits are free). Goal test: stay-at-target -- at the target at t and not blocked there at
// any later time; disappear-at-target -- at the target (the agent leaves the graph).
//
// Termination: all times after the table's horizon behave alike, so they are merged into one
// layer; the state space is then finite and the search ends with NoPath when it is exhausted.
// The Deadline is checked every 256 expansions.
// With maxArrival set, times up to maxArrival keep their own layers and the search orders by
// conflicts with the avoidance table first (CBS uses it for makespan: any path within the
// node's makespan bound keeps the node's cost, so the one meeting fewest others is best).
#include <cstdint>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/rules.hpp>
#include <mapf/search/conflict_avoidance_table.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

enum class StepCost { Time, Fuel };

struct PathQuery {
  VertexId start = kNoVertex;
  VertexId goal = kNoVertex;
  const std::vector<int>* stepsToGoal = nullptr;  // reverse-BFS table of the goal
  const ConstraintTable* constraints = nullptr;   // required
  const ConflictAvoidanceTable* avoid = nullptr;  // optional tie-breaker
  int self = -1;                                  // the agent, skipped in `avoid`
  bool avoidFollowing = false;  // also count entering a vertex another path held just before
  bool avoidSwaps = false;      // also count swaps with other paths
  AtTarget atTarget = AtTarget::Stay;
  StepCost cost = StepCost::Time;
  /// When >= 0 (time cost only): among the paths arriving by maxArrival, find one meeting the
  /// fewest avoidance-table entries (conflicts first, then f), instead of a cheapest path.
  int maxArrival = -1;
  /// When >= 0: give up (status GaveUp) after this many expansions.
  long long expansionBudget = -1;
};

struct PathResult {
  enum class Status { Found, NoPath, Timeout, GaveUp };
  Status status = Status::NoPath;
  DiscretePath path;  // positions at t = 0 .. arrival
  int cost = 0;       // steps (Time) or moves (Fuel)
  long long expanded = 0;
};

class SpaceTimeAStar {
 public:
  explicit SpaceTimeAStar(const StepGraph& graph) : graph_(graph) {}
  /// One search; the buffers are kept for the next call.
  PathResult findPath(const PathQuery& query, const Deadline& deadline);

 private:
  struct Node {
    VertexId v;
    int t;
    int g;
    int f;
    int conflicts;  // with the avoidance table along the path so far
    int parent;
  };
  struct OpenEntry {
    uint64_t key;  // smaller is better: f, then conflicts, then tie-break
    int node;
  };
  struct Visit {
    int layer;
    int node;
  };
  /// The best node at (v, layer), created as -1 when absent.
  int& bestAt(VertexId v, int layer) {
    if (dense_) {
      const size_t i = static_cast<size_t>(layer) * graph_.numVertices() + v;
      if (denseStamp_[i] != stamp_) {
        denseStamp_[i] = stamp_;
        denseNode_[i] = -1;
      }
      return denseNode_[i];
    }
    return sparseBestAt(v, layer);
  }
  int& sparseBestAt(VertexId v, int layer);
  void reset();
  /// Chooses the (time layer x vertex) table when it is small enough for `layers` layers.
  void chooseTable(int layers);

  const StepGraph& graph_;
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;  // binary heap
  // The best node per (layer, vertex): a dense table, valid where its stamp is the search's,
  // when layers x vertices is small enough; else, per vertex, the layers visited and their
  // best node (a vertex is met at few time steps, so a short scan is cheap).
  bool dense_ = false;
  std::vector<int> denseNode_;
  std::vector<uint32_t> denseStamp_;
  uint32_t stamp_ = 0;
  std::vector<std::vector<Visit>> visits_;
  std::vector<VertexId> touched_;
};

}  // namespace mapf
