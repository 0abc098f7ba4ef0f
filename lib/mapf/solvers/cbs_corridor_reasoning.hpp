#pragma once
// Corridor reasoning (Li et al., ICAPS 2020 / AIJ 2021): a vertex or swapping conflict inside a
// corridor -- a chain of vertices of degree 2 -- between two agents that cross it in opposite
// directions. Splitting on one vertex would let CBS try every way of waiting in front of the
// corridor (exponentially many nodes of rising cost); the corridor split decides instead which
// agent goes through first, with range constraints on the corridor's exits.
//
// Let agent 1 enter the corridor segment at x1 and leave it at x2, agent 2 the other way,
// k = the segment's length (edges), and, under each agent's constraints at the node:
//   t1  = agent 1's earliest arrival at x2,  t1' = the same without entering x2 from the
//         segment (its last edge into x2 blocked), t2 and t2' alike for agent 2 and x1.
// Branches: agent 1 may not be at x2 at any time in [0, min(t1' - 1, t2 + k)], or agent 2
// may not be at x1 at any time in [0, min(t2' - 1, t1 + k)].
//
// Why every conflict-free plan satisfies one branch: if agent 1 is at x2 at some time in the
// first range, its first arrival there is before t1', so it comes from the segment, which it
// crossed from x1 without leaving it (the segment's inner vertices have no other neighbours and
// neither agent starts inside it). Likewise agent 2. Two opposite crossings of a chain that
// overlap in time meet (vertex conflict) or swap, so one crossing ends before the other starts,
// which then ends at least k + 1 steps later: agent 1 reaches x2 after t2 + k, or agent 2
// reaches x1 after t1 + k -- outside the ranges. The earliest times only grow below the node,
// so the split stays sound in its subtree. Requires vertex and swapping conflicts forbidden.
//
// The same split holds for a single edge (k = 1, no inner vertices) that the agents cross
// head-on (a pseudo-corridor): a swap, or a vertex conflict where one agent comes from the
// vertex the other goes on to; two opposite crossings of one edge at most one step apart
// swap or meet at an end. It is used when the conflict is not inside a corridor.
//
// Not covered: the corridor-target case (a target inside the corridor, which needs length
// constraints).
#include <functional>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/search/space_time_astar.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

class CorridorReasoning {
 public:
  explicit CorridorReasoning(const StepGraph& graph);

  /// Fills `table` with `agent`'s constraints at the node being examined.
  using ConstraintsOf = std::function<void(int agent, ConstraintTable& table)>;

  /// The corridor conflict replacing `conflict` (a vertex or swapping conflict of agents
  /// conflict.agents[0], [1] with paths pa, pb), or null when it is not inside a corridor,
  /// the agents do not cross it in opposite directions, or the range constraints would not
  /// both be broken by the current paths. `search` is used for the earliest-arrival queries.
  ConflictPtr find(const Conflict& conflict, const DiscretePath& pa, const DiscretePath& pb,
                   bool stayAtTarget, const ConstraintsOf& constraintsOf,
                   SpaceTimeAStar& search, const Deadline& deadline);

  /// Whether v is inside a corridor: exactly two neighbours, reached both ways.
  bool inner(VertexId v) const { return inner_[v] != 0; }
  /// The maximal corridor through inner vertex v, from one end to the other (the ends are
  /// not inner); empty when the chain closes on itself or both ends are one vertex.
  std::vector<VertexId> corridorThrough(VertexId v) const;

 private:
  /// Where the agents cross: agent i enters at entry[i] and leaves at entry[1 - i], coming
  /// from beforeExit[i]; `length` edges.
  struct Segment {
    VertexId entry[2];
    VertexId beforeExit[2];
    int length = 0;
  };
  /// A segment of a corridor of inner vertices (length >= 2).
  bool corridorSegment(const Conflict& conflict, const DiscretePath* path[2], bool stay,
                       Segment& seg) const;
  /// A single edge crossed head-on (a pseudo-corridor): a swap, or a vertex conflict where one
  /// agent comes from the vertex the other goes on to.
  bool edgeSegment(const Conflict& conflict, const DiscretePath* path[2], bool stay,
                   Segment& seg) const;
  /// The range split of the agents crossing `seg`, or null when it would not change both
  /// current paths.
  ConflictPtr split(const Conflict& conflict, const DiscretePath* path[2], const Segment& seg,
                    bool stay, const ConstraintsOf& constraintsOf, SpaceTimeAStar& search,
                    const Deadline& deadline);
  /// Earliest arrival at `target` from `start` under `table`, by `bound` when bound >= 0;
  /// -1 when there is none (or the deadline expired).
  int earliestArrival(const ConstraintTable& table, VertexId start, VertexId target, int bound,
                      SpaceTimeAStar& search, const Deadline& deadline);
  const std::vector<int>& stepsTo(VertexId target);

  const StepGraph& graph_;
  std::vector<char> inner_;
  std::vector<std::vector<int>> stepsTo_;  // per vertex, filled on first use
  ConstraintTable table_;
};

}  // namespace mapf
