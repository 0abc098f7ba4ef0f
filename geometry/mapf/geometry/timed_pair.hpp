#pragma once
// Timed pair queries: two shaped agents, each on a straight constant-velocity motion over a
// time interval (a wait is a motion of length 0), and the exact time interval in which their
// shapes overlap.
//
// Method. Agent a occupies pos_a(t) + A and agent b occupies pos_b(t) + B; they overlap exactly
// when the relative position pos_a(t) - pos_b(t) lies in the interior of the Minkowski
// difference M = B (+) (-A), a convex region (ConvexRegion). Under translation the relative
// position moves on a straight line, so the overlap is one open interval, found in closed form
// by ConvexRegion::lineInside: a quadratic for discs and spheres, half-plane clipping for
// polygons and boxes, both for the rounded cases (disc/polygon, sphere/box, capsules).
//
// Conventions (the same as lib/validate/continuous_validator.hpp):
// - Touching is not overlapping. A pair collides when the penetration depth (the distance by
//   which one shape would have to move to clear the other) exceeds `overlapTolerance`
//   (default 1e-9, distance units) at some time; shapes that touch exactly, or slide along each
//   other's sides, do not collide. The reported interval is the exact one of positive depth.
// - Accuracy: the interval's ends are exact up to floating-point rounding (no iteration);
//   the tests check them to 1e-9 in time.
// - A collision within a window of length 0 (both motions meet at one instant) is [t, t].
// - A 2D shape and a 3D shape cannot be paired (std::invalid_argument).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <mapf/geometry/convex_region.hpp>
#include <mapf/model/graph.hpp>
#include <mapf/geometry/shape.hpp>

namespace mapf::geometry {

constexpr double kOverlapTolerance = 1e-9;

/// One agent's motion: at `from` at time t0, at `to` at time t1, constant velocity in between.
/// A wait has from == to, and may last forever (t1 = +infinity). A move needs t1 > t0 (one
/// with t1 <= t0 is taken as standing at `from`; checking durations is the caller's job).
struct Motion {
  double t0 = 0, t1 = 0;
  Point from, to;

  static Motion move(const Point& from, const Point& to, double t0, double t1) {
    return Motion{t0, t1, from, to};
  }
  static Motion wait(const Point& at, double t0, double t1) { return Motion{t0, t1, at, at}; }
  bool isWait() const { return from.x == to.x && from.y == to.y && from.z == to.z; }
  Vec3 velocity() const;               // 0 for a wait
  Vec3 positionAt(double t) const;     // extrapolates linearly outside [t0, t1]
};

/// The two shapes of a pair of agents and their Minkowski difference, computed once (building
/// it takes a convex hull; every query after that is closed form).
class ShapePair {
 public:
  ShapePair(const Shape& a, const Shape& b, double overlapTolerance = kOverlapTolerance);

  const Shape& a() const { return a_; }
  const Shape& b() const { return b_; }
  double overlapTolerance() const { return tolerance_; }
  /// The relative positions pos_a - pos_b at which the shapes overlap (open set).
  const ConvexRegion& overlapRegion() const { return overlap_; }
  /// The relative positions at which they overlap by more than the tolerance.
  const ConvexRegion& collisionRegion() const { return collision_; }

  /// Whether agent a at pa and agent b at pb collide (depth > tolerance).
  bool collideAt(const Vec3& pa, const Vec3& pb) const;
  /// The time interval [enter, exit] of overlap within both motions' common window, when the
  /// two collide in it (depth > tolerance at some time); nullopt otherwise.
  std::optional<Interval> overlapInterval(const Motion& a, const Motion& b) const;
  /// Whether the motions collide at some time (cheaper than overlapInterval when they do).
  bool collide(const Motion& a, const Motion& b) const;

 private:
  Shape a_, b_;
  double tolerance_;
  ConvexRegion overlap_, collision_;
};

/// The ShapePair of every pair of shapes met so far, built on first use (for a validator or a
/// solver that meets the same few shapes over and over). Not thread-safe.
class ShapePairCache {
 public:
  explicit ShapePairCache(double overlapTolerance = kOverlapTolerance) : tolerance_(overlapTolerance) {}
  const ShapePair& get(const Shape& a, const Shape& b);

 private:
  double tolerance_;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<ShapePair>> pairs_;
};

/// Convenience form that builds the ShapePair on every call (prefer a ShapePair in loops).
std::optional<Interval> overlapInterval(const Shape& a, const Motion& ma, const Shape& b,
                                        const Motion& mb);

}  // namespace mapf::geometry
