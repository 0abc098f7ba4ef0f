#pragma once
// Conflict-Based Search (Sharon et al. 2015) for discrete MAPF under every rule of
// lib/model/rules.hpp: best-first search on the constraint tree, a space-time A* low level.
//
// The core is meant to be extended (ICBS, CBSH, symmetry reasoning): a subclass may choose
// the conflict to split (chooseConflict), add an admissible high-level heuristic (heuristic),
// pick the conflict kept per pair of agents (findPairConflict), or build conflicts with other
// branches (target, rectangle, disjoint splitting). A child replans only the agents whose
// current path breaks one of its branch's constraints. Each node keeps, per agent, an index into a shared
// path store, the constraints added at the node (the others are on the path to the root),
// and the known conflicts of its paths (at most one per pair of agents, plus cycles).
//
// Open list: lowest cost + heuristic, then fewest conflicts. A child's heuristic is at least
// its parent's bound minus its cost (pathmax: the child's plans are among the parent's); a
// subclass may refine a node's heuristic when it is first popped (refinedHeuristic). The
// low level breaks ties among
// cheapest paths by the fewest meetings with the node's other paths (vertex visits, plus
// swaps or following moves when those are forbidden), kept in a conflict-avoidance table
// that moves from node to node by the difference of their paths.
//
// Objectives: sum of costs and makespan are minimised exactly. For makespan a node's cost is
// the largest of the agents' least costs under their constraints; a replanned agent then
// takes, among its paths within that bound, the one meeting fewest other paths. Sum of fuel
// is refused: with free waits the constraint tree can hold infinitely many nodes of one
// cost, so CBS could not be guaranteed to stop with the optimum.
//
// Large agents (agents with a shape or a radius, solvers/large_agents.hpp): given a
// FootprintTable, conflicts are the shapes' collisions in each unit step (largeAgentConflict),
// each agent's low level runs on its footprint's usable subgraph, and the point-agent
// filters (shared vertices, cycles) are off. Only plain CBS does this: icbs and cbsh refuse.
#include <deque>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/search/conflict_avoidance_table.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/search/footprint_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/search/space_time_astar.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

struct CbsOptions {
  bool conflictAvoidance = true;  // low-level tie-break on fewest conflicts with other paths
  /// Bypass (Boyarski et al. 2015): a child of the same cost with fewer conflicts gives its
  /// paths to the expanded node, which goes back to the open list instead of being split.
  bool bypass = false;
  /// Target reasoning (cbs_target_reasoning.hpp); switched off by the finder where unsound.
  bool targetReasoning = false;
  /// Rectangle reasoning (cbs_rectangle_reasoning.hpp): on 4-neighbour grids with vertex
  /// conflicts forbidden only (switched off elsewhere).
  bool rectangleReasoning = false;
  /// With rectangleReasoning: also generalized rectangles (cbs_generalized_rectangle.hpp)
  /// when the start-goal rectangle does not apply.
  bool generalizedRectangles = false;
  /// Disjoint splitting (Li et al. 2019) of vertex conflicts: one child forbids the vertex to
  /// one agent, the other requires it (an At constraint) and forbids it to every other agent.
  /// On only with vertex conflicts forbidden and stay-at-target.
  bool disjointSplitting = false;
  /// Large agents: multi-constraint branching (solvers/large_agents.hpp).
  bool multiConstraint = true;
  /// Large agents: target reasoning on resting overlaps with a finished agent.
  bool largeTargetReasoning = true;
  /// Corridor reasoning (cbs_corridor_reasoning.hpp): with vertex and swapping conflicts
  /// forbidden only (switched off elsewhere).
  bool corridorReasoning = false;
};

struct CbsNode {
  int parent = -1;
  int depth = 0;
  std::vector<Constraint> constraints;  // added at this node
  std::vector<int> paths;               // per agent: index into the path store
  std::vector<ConflictPtr> conflicts;   // of this node's paths
  long long cost = 0;                   // lower bound: objective over the agents' least costs
  long long h = 0;                      // admissible heuristic on top of cost
  long long soc = 0;                    // tie-breaker when the objective is makespan
  bool refined = false;                 // refinedHeuristic asked (when first popped)
};

/// One CBS run on one problem (whose agents' sources and targets must be vertices: CbsSolver
/// checks that before building it).
class CbsSearch {
 public:
  /// `footprints`: the large agents' conflict footprints (null for point agents).
  CbsSearch(const Problem& problem, CbsOptions options,
            std::shared_ptr<const FootprintTable> footprints = nullptr);
  virtual ~CbsSearch() = default;
  SolveResult run(const Deadline& deadline);

 protected:
  struct StoredPath {
    DiscretePath path;
    int cost;     // the paper's per-agent cost: steps until at the target for good
    int minCost;  // least such cost under the agent's constraints (a lower bound)
    int fuel;     // moves
  };
  enum class Replan { Found, NoPath, Timeout };

  /// The conflict to split at `node` (not empty): the earliest one.
  virtual ConflictPtr chooseConflict(const CbsNode& node) const;
  /// An admissible estimate of the cost still to add below `node` (0 in CBS); may give up
  /// early (with any admissible value) when the deadline expires.
  virtual long long heuristic(const CbsNode& /*node*/, const Deadline& /*deadline*/) { return 0; }
  /// A costlier admissible estimate, asked once when the node is first popped (-1: none).
  /// When it exceeds h the node goes back to the open list with it; the nodes never popped
  /// never pay for it.
  virtual long long refinedHeuristic(const CbsNode& /*node*/, const Deadline& /*deadline*/) {
    return -1;
  }
  /// The conflict kept for the pair (a, b) of `node`'s paths (null: none): the earliest.
  virtual ConflictPtr findPairConflict(const CbsNode& node, int a, int b,
                                       const Deadline& deadline);

  /// The constraints on `agent` at `node`: those added there and at every ancestor.
  void collectConstraints(const CbsNode& node, int agent, ConstraintTable& table) const;
  /// Replans `agent` at `node` under its constraints; the avoidance table must hold the
  /// paths to avoid (syncAvoidance).
  Replan replan(CbsNode& node, int agent, const Deadline& deadline);
  /// Makes the avoidance table hold exactly `node`'s paths.
  void syncAvoidance(const CbsNode& node);
  /// Recomputes the conflicts involving `replanned` agents (and all cycles).
  bool updateConflicts(CbsNode& node, const std::vector<int>& replanned, const Deadline& deadline);
  /// Bypass: adopts a child's paths into its parent `id`; returns whether it did.
  bool tryBypass(int id, int childId);
  void computeCost(CbsNode& node) const;
  const DiscretePath& pathOf(const CbsNode& node, int agent) const {
    return store_[node.paths[agent]].path;
  }

  const Problem& problem_;
  CbsOptions options_;
  StepGraph graph_;
  DistanceTable distances_;
  ConflictFinder finder_;
  SpaceTimeAStar lowLevel_;
  ConstraintTable constraints_;
  ConflictAvoidanceTable avoid_;
  std::vector<int> avoidPaths_;  // per agent: the stored path now in avoid_, -1 none
  std::deque<CbsNode> nodes_;
  std::deque<StoredPath> store_;
  SolveStats stats_;
  // Large agents: the footprints, one low level per footprint (on its usable subgraph), and
  // per agent the steps to its target in that subgraph.
  std::shared_ptr<const FootprintTable> footprints_;
  std::vector<std::unique_ptr<SpaceTimeAStar>> footprintSearch_;
  std::vector<std::vector<int>> footprintSteps_;
  // Per footprint k, the avoidance table of the other agents' paths as footprint k meets
  // them: every vertex at which a shape of footprint k would overlap the agent resting.
  std::vector<ConflictAvoidanceTable> footprintAvoid_;
  void footprintVisits(int agent, const DiscretePath& path, bool add);
  // Large agents' conflicts are classified (cardinal first) with the MDDs of the stored
  // paths, kept per store entry (dropped all at once when too many).
  std::unordered_map<int, Mdd> footprintMdds_;
  ConstraintTable mddConstraints_;
  const Mdd& footprintMdd(const CbsNode& node, int agent);
};

/// Base of the CBS-family solvers. Freeing a large constraint tree takes a noticeable time
/// (about 0.1-0.2 s for 10^5 nodes, one allocation per path, node and conflict), which would
/// push a timed-out solve call past its deadline: the last search is kept (Solver::keep)
/// until the solver solves again or is destroyed, outside the solve call.
class CbsSolverBase : public Solver {
 protected:
  SolveResult keepSearch(std::unique_ptr<CbsSearch> search, const Deadline& deadline);
  /// The switches icbs and cbsh share (rectangle, corridor, disjoint, target, bypass,
  /// conflict_avoidance); defined in icbs.cpp.
  void declareIcbsParams();
  /// Their values (throws std::invalid_argument on a bad value); defined in icbs.cpp.
  CbsOptions icbsOptions() const;
};

/// The registered solver "cbs".
class CbsSolver : public CbsSolverBase {
 public:
  CbsSolver();
  std::string name() const override { return "cbs"; }
  std::string description() const override;
  bool optimal() const override { return true; }
  SolveResult solve(const Problem& problem, const Deadline& deadline) override;
};

void registerCbs();

}  // namespace mapf
