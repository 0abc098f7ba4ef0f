#pragma once
// Conflicts between two agents' timed paths and the CCBS constraints that resolve them.
//
// A path is cut into segments: a move between consecutive waypoints at different vertices,
// a wait between consecutive waypoints at one vertex, and a final wait at the last vertex
// that lasts forever (stay-at-target). The first conflict of two paths is the first pair of
// segments, in time order, whose discs collide (disc_motion.hpp's predicate). Two point
// agents follow the headway rule (point_headway.hpp): segments up to the headway h apart in
// time can collide, and the rules below hold for them with the mover's overlap of a vertex
// (c, d) = (t - h, t + h), t the time it passes the vertex (any presence of the other point
// there collides), and the move/move interval ends in closed form.
//
// Branching rule (why it is sound). A conflict is split into a constraint C_i on agent i and
// C_j on agent j such that EVERY way of violating both collides: if agent i does what C_i
// forbids and agent j does what C_j forbids, their discs overlap. Then every collision-free
// solution satisfies C_i or C_j and lies in one of the two children, so no solution is pruned
// and best-first CCBS returns an optimal sum of costs (Combrink et al. 2025's soundness
// condition: the "product" of the two constraints lies inside the collision set).
// - move vs move: C_i = "i may not start its move in [s_i, s_i + d_i)", C_j likewise, with
//   d_i (d_j) the maximal delay of i (j) with the other fixed that still collides. The set
//   of colliding start-time offsets s_i - s_j is one interval (projection of a convex set),
//   so any pair of starts in the two windows has an offset inside it and collides. This is
//   upstream CCBS's move/move rule, with the interval ends computed exactly (bisection to
//   double resolution) instead of by stepping with a fixed precision.
// - move (i) vs wait (j at v during [a, b], b may be +inf): upstream CCBS forbids i's move
//   until j has left (d_i = b - c) and j's presence at v during i's whole overlap window;
//   an i that starts later and a j that is at v only early in that window are both pruned
//   although they need not collide: that is the suboptimality. Here, with (c, d) the times
//   at which i's moving disc overlaps j's disc at v (with `linger`, when i's move ends at v,
//   d is R / speed past its arrival, R the contact distance: whatever i does next it cannot
//   get farther from v in that time, so the overlap holds for every continuation), and a
//   split time tau in
//   (max(c, a), min(d, b)): C_i = "i may not start its move in [s_i, s_i + tau - c)",
//   C_j = "j may not be at v during (tau, d)". If i starts at s_i + x with x < tau - c, it
//   overlaps v during (c + x, d + x), which contains (tau, d): any presence of j there
//   collides. tau is the midpoint (or biased, see splitConflict), so both children move
//   their agent by a positive amount.
//   Repeated halving can converge (Zeno) to a waiter leaving just after c: when the overlap
//   (max(c, a), min(d, b)) is shorter than kSliverTime with a <= c, the split instead takes
//   C_i = "not in [s_i, s_i + max(b - c, kSliverTime))" and C_j = "not at v during (c, d)".
//   This is the one place the rule is not exact: it can only prune solutions in which the
//   waiter leaves within kSliverTime after the mover's disc arrives and the mover starts
//   less than that late, i.e. plans that graze a collision to within kSliverTime.
// - move (i) vs the FINAL wait of j at its goal v (from a on, forever): halving would
//   need a chain of splits each gaining about one overlap length. Target split instead,
//   with T in (max(c, a), d): C_j = "j's final arrival at v is at T or later", C_i = "i
//   may not start its move in [s_i, inf)". Sound: a solution violating C_j has j at v
//   throughout (T, inf); i starting its move at s_i + x (x >= 0) overlaps v during
//   (c + x, d + x), which meets (T, inf) because d + x > T: they collide. So every solution
//   satisfies C_i or C_j. (Parameter targetSplits; without it the rule above is used.)
// - wait vs wait happens only at t = 0 (overlapping starts), which the solver rejects as
//   infeasible before searching.
#include <optional>

#include <mapf/continuous/disc_motion.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/sipp.hpp>
#include <mapf/model/graph.hpp>
#include <mapf/model/plan.hpp>

namespace mapf {

/// Overlaps shorter than this (time units) between a move and a wait are resolved in one
/// step (see above); this is the solver's stated precision for move/wait conflicts.
constexpr double kSliverTime = 1e-9;

struct TimedSegment {
  VertexId from = kNoVertex, to = kNoVertex;
  double t0 = 0, t1 = 0;  // t1 = +inf for the final wait
  bool isMove() const { return from != to; }
};

struct MotionConflict {
  int i = -1, j = -1;
  double time = 0;  // the collision starts just after this time (two points: see PairGeometry)
  TimedSegment si, sj;
};

/// The disc motion of a segment of an agent of radius r on graph g.
DiscMotion segmentMotion(const TimedSegment& s, const Graph& g, double r);

/// The first conflict between agent i's and agent j's paths, if any, for the footprints of
/// `geometry` (the rule above holds for any convex footprints under translation: the
/// colliding start offsets of two moves are one interval).
std::optional<MotionConflict> firstConflict(int i, const TimedPath& pi, int j, const TimedPath& pj,
                                      const Graph& g, const PairGeometry& geometry);
/// The same for discs of radii ri and rj.
std::optional<MotionConflict> firstConflict(int i, const TimedPath& pi, double ri, int j,
                                      const TimedPath& pj, double rj, const Graph& g);

/// A constraint on one agent: a move constraint, a vertex constraint, or (isTarget) a
/// target constraint "final arrival at the goal at finalArrivalFrom or later".
struct AgentConstraint {
  int agent = -1;
  bool isMove = true;
  bool isTarget = false;
  MoveConstraint move;
  VertexConstraint vertex;
  double finalArrivalFrom = 0;
};

struct ConflictSplit {
  bool ok = false;  // false for a degenerate conflict (wait vs wait)
  bool target = false;  // a target split (below): no disjoint splitting
  bool swap = false;    // a swap split (swapSplit)
  AgentConstraint ci, cj;
};

/// The two constraints of the branching rule above; `precision` is the bisection tolerance
/// of move/move interval ends (see unsafeIntervalEnd; 0 = exact to double resolution).
/// `moveWaitBias` in (0, 1) places tau at lower + bias * (upper - lower) (0.5: midpoint);
/// any value keeps the split sound. CCBS raises it when the mover was already delayed to the
/// end of an earlier constraint (a chain of delays) and lowers it when the waiter already
/// leaves at the start of an earlier vacate constraint, so such chains shrink fast.
ConflictSplit splitConflict(const MotionConflict& c, const Graph& g, const PairGeometry& geometry,
                            double precision, double moveWaitBias = 0.5,
                            bool targetSplits = false, bool linger = false);
/// Move vs (finite) wait only: the full-delay split. With (c, d) the mover's overlap of the
/// waiter's vertex v during its move (without the lingering after its arrival that the
/// midpoint split counts: measured on the sparse roadmap, the longer window made the search
/// slower) and upper = min(d, b) (b: when the waiter leaves), C_m = "the mover may
/// not start in [s, s + upper - c)" (it waits until the waiter has gone) and C_w = "the
/// waiter may not be at v during (upper - kSliverTime, d)". As with the sliver rule this
/// can only prune plans that graze a collision to within kSliverTime: a mover starting less
/// than kSliverTime before the end of its window overlaps v from just before upper on.
/// CCBS uses it instead of splitConflict's when the waiter's replan under C_w also respects
/// the midpoint split's (stronger) vacate constraint: the waiter's child then costs the
/// same and the mover's child is more constrained. ok = false when the conflict is not a
/// move against a finite wait or its window is a sliver.
ConflictSplit fullDelaySplit(const MotionConflict& c, const Graph& g, const PairGeometry& geometry);
/// The same for discs of radii ri and rj.
ConflictSplit fullDelaySplit(const MotionConflict& c, double ri, double rj, const Graph& g);

/// Swap split, for a mover m on u -> v against a waiter w at v whose next move is v -> u
/// (their paths swap along the edge). With X, Y the start times of the two moves, Dm, Dw
/// their durations, L the edge's length and R the geometry's contact distance, the two
/// discs collide whatever else they do when -(Dw + R Dw / L) < Y - X < Dm + R Dm / L: if
/// both are on the edge at once they meet head-on on one line; if w starts less than
/// R Dm / L after m arrived at v, m is still within R of v then (it moves at most its
/// speed), and symmetrically at u. The band is convex, so C_m = "m may not start u -> v in
/// [X0, Y0 + Dw + R Dw / L)" and C_w = "w may not start v -> u in [Y0, X0 + Dm + R Dm / L)"
/// have all their violating pairs inside it (the move/move rule of the header, with the
/// whole traversals as the moves). Each child delays its agent by a whole traversal, where
/// the move/wait split only gains the discs' overlap. ok = false unless the conflict has
/// that form and the current starts lie in the band (discs only: R > 0).
ConflictSplit swapSplit(const MotionConflict& c, const TimedPath& pi, const TimedPath& pj,
                        const Graph& g, const PairGeometry& geometry);

/// Whether path `p` is never at x.v during the open interval (x.t1, x.t2).
bool respects(const TimedPath& p, const VertexConstraint& x);

/// The same for discs of radii ri and rj.
ConflictSplit splitConflict(const MotionConflict& c, double ri, double rj, const Graph& g,
                            double precision, double moveWaitBias = 0.5);

}  // namespace mapf
