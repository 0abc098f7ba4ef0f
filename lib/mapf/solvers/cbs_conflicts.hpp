#pragma once
// CBS's own conflict detection (independent of lib/validate) and the splitting rule of each
// conflict kind. A Conflict carries its branches: one child of the constraint tree per
// branch, each adding the branch's constraints. Extensions (ICBS classification, rectangle or
// target reasoning) can build conflicts with other branches.
//
// Semantics (see lib/model/rules.hpp), with pos(i, t) agent i's vertex at t: its path's
// last vertex after the path ends under stay-at-target, absent under disappear-at-target.
// A conflict at t uses positions at t (vertex) or at t-1 and t (moves); an absent agent
// takes part in none.
//   vertex    pos(i,t) == pos(j,t)
//   edge      i and j both move u -> v (u != v) arriving at t
//   swapping  i moves u -> v and j moves v -> u arriving at t
//   following i moves u -> v (u != v) arriving at t and pos(j, t-1) == v
//   cycle     k >= 3 agents move at t, each into the vertex the next one leaves
#include <cstdint>
#include <memory>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/rules.hpp>
#include <mapf/search/constraint.hpp>

namespace mapf {

/// ICBS's classes (Boyarski et al. 2015): splitting a cardinal conflict raises the cost of
/// both children, a semi-cardinal one of one child; Unknown when not classified.
enum class Cardinality : uint8_t { Unknown, NonCardinal, SemiCardinal, Cardinal };

struct Conflict {
  ConflictKind kind = ConflictKind::Vertex;
  Cardinality cardinality = Cardinality::Unknown;
  bool target = false;     // a target conflict (cbs_target_reasoning.hpp)
  bool rectangle = false;  // a rectangle conflict (cbs_rectangle_reasoning.hpp)
  bool corridor = false;   // a corridor conflict (cbs_corridor_reasoning.hpp)
  int t = 0;
  std::vector<int> agents;
  std::vector<std::vector<Constraint>> branches;  // one child per branch
};
using ConflictPtr = std::shared_ptr<const Conflict>;

class ConflictFinder {
 public:
  ConflictFinder(const Rules& rules, int numVertices);

  /// The earliest forbidden conflict of a pairwise kind (vertex, edge, swapping, following)
  /// between agents a and b, or null.
  ConflictPtr pairConflict(int a, const DiscretePath& pa, int b, const DiscretePath& pb) const;
  /// Every such conflict between a and b (at most one per time step), earliest first.
  void allPairConflicts(int a, const DiscretePath& pa, int b, const DiscretePath& pb,
                        std::vector<ConflictPtr>& out) const;

  /// A cheap filter for pairConflict: mark one path's vertices, then ask whether another
  /// path visits any of them (pairwise conflicts need a shared vertex).
  void markPath(const DiscretePath& p);
  bool visitsMarked(const DiscretePath& p) const {
    for (VertexId v : p)
      if (mark_[v] == markStamp_) return true;
    return false;
  }

  /// Rotating cycles of three or more agents (only when cycle conflicts are forbidden): at
  /// most one per time step, appended to `out`. Two-agent cycles are swaps, found pairwise.
  void cycleConflicts(const std::vector<const DiscretePath*>& paths,
                      std::vector<ConflictPtr>& out);

  /// Target reasoning: vertex conflicts at a finished agent's target become target
  /// conflicts. Sound only under stay-at-target with vertex conflicts forbidden; returns
  /// whether it is on (it stays off under other rules).
  bool enableTargetReasoning(bool on) {
    target_ = on && vertex_ && rules_.atTarget == AtTarget::Stay;
    return target_;
  }

  bool cyclesForbidden() const { return rules_.forbidden.forbids(ConflictKind::Cycle); }

 private:
  VertexId pos(const DiscretePath& p, int t) const;  // kNoVertex when absent
  ConflictPtr scanPair(int a, const DiscretePath& pa, int b, const DiscretePath& pb,
                       std::vector<ConflictPtr>* all) const;
  ConflictPtr followingConflict(int leader, int follower, VertexId v, int t) const;

  Rules rules_;
  bool vertex_, edge_, swapping_, following_;
  bool target_ = false;
  // cycle search buffers, per vertex
  std::vector<int> firstMover_;  // first agent moving out of v at the current step, -1 none
  std::vector<int> nextMover_;   // next agent moving out of the same vertex (per agent)
  std::vector<char> color_;      // DFS colour per vertex: 0 new, 1 on stack, 2 done
  std::vector<unsigned> mark_;   // per vertex: markStamp_ when on the marked path
  unsigned markStamp_ = 0;
};

}  // namespace mapf
