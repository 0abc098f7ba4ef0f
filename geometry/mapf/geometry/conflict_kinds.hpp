#pragma once
// Conflicts of large agents by kind (Hönig et al. 2018; Li et al. 2019): vertex-vertex (both
// agents waiting), edge-vertex (one moving, one waiting), edge-edge (both moving), and the
// queries a continuous-time solver (CCBS) needs on top of the timed pair query:
//
// - unsafeStartTimes: agent a is to traverse from -> to in `duration`, starting at a time tau
//   still to be chosen; agent b follows a fixed motion. The set of start times tau for which
//   a's move collides with b's motion is one open interval for convex shapes (see below),
//   and this returns it. CCBS's unsafe interval for a move started at t is the part of it
//   from t on.
// - sweptVolumesIntersect: whether a on one segment and b on another can ever collide for
//   some timing, i.e. whether the two swept volumes overlap (used by the conflict table).
//
// Method of unsafeStartTimes. With s = t - tau the time into a's move (s in [0, dA]) and
// w = t - t0b the time into b's motion (w in [0, dB]), the relative position is
// r(s, w) = c + s vA - w vB (affine), and tau = t0b + w - s. The set C of (s, w) in the
// rectangle [0, dA] x [0, dB] with r(s, w) in the open convex region M is convex, so its
// projection on tau' = w - s is an interval. The projection's ends lie either on an edge of
// the rectangle (four straight-line queries: a at its start or end, b at its start or end) or
// at an interior point where a line of constant tau' is tangent to M; there tau' is an end of
// J, the set of tau' whose whole line {r = c - tau' vB + sigma (vA - vB)} meets M (closed form:
// M projected along vA - vB). One timed query at a point between the two candidates tells
// which end is the true one. As for overlapInterval, a start time is unsafe when the depth
// exceeds the overlap tolerance at some moment (computed on the shrunk region), and the
// interval reported is then the exact one of positive depth (computed on the exact region);
// the tests check hand-computed cases to 1e-9 and compare random ones with dense sampling.
#include <optional>

#include <mapf/geometry/timed_pair.hpp>

namespace mapf::geometry {

enum class ConflictKind { VertexVertex, EdgeVertex, EdgeEdge };

/// "vertex-vertex", "edge-vertex", "edge-edge" (the validator's JSON names).
const char* conflictKindName(ConflictKind kind);
/// The kind of a conflict between these two motions: by how many of them are waits.
ConflictKind conflictKind(const Motion& a, const Motion& b);

struct Conflict {
  ConflictKind kind;
  Interval t;  // [enter, exit] of the overlap
};

/// The conflict of agents pair.a() on `a` and pair.b() on `b`, if they collide.
std::optional<Conflict> findConflict(const ShapePair& pair, const Motion& a, const Motion& b);

/// The open interval of start times tau at which agent pair.a(), moving from `from` to `to`
/// during [tau, tau + duration] (a wait when from == to), collides with agent pair.b() on
/// motion `b` (only b's own window [b.t0, b.t1] counts; b.t1 may be +infinity for a wait).
/// nullopt when no start time collides. Throws std::invalid_argument if duration <= 0.
std::optional<Interval> unsafeStartTimes(const ShapePair& pair, const Point& from, const Point& to,
                                         double duration, const Motion& b);

/// Whether agent pair.a() somewhere on the segment pa-qa and agent pair.b() somewhere on the
/// segment pb-qb collide (depth > tolerance) for some choice of the two points: the swept
/// volumes of the two segments overlap. A vertex is a segment of length 0.
bool sweptVolumesIntersect(const ShapePair& pair, const Point& pa, const Point& qa,
                           const Point& pb, const Point& qb);

}  // namespace mapf::geometry
