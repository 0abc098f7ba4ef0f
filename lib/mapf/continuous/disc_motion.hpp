#pragma once
// Exact conflict geometry of two disc agents, each moving along a straight segment at
// constant speed (or waiting) over a time interval.
//
// Collision predicate, used everywhere in lib/continuous and the CCBS solver: two discs of
// radii r1, r2 collide at time t when the distance of their centres is less than
// r1 + r2 - kOverlapTolerance. Discs that touch exactly do not collide; the tolerance only
// absorbs rounding (it is 10x below the continuous validator's ignored overlap depth).
//
// With both discs on linear motions, the squared distance minus (r1 + r2)^2 is a quadratic
// in t, so the set of colliding times is one open interval: closed form.
#include <limits>

namespace mapf {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kOverlapTolerance = 1e-10;

/// A point or vector in space; z = 0 on grids and planar roadmaps (discs), z from the graph on
/// 3D roadmaps (the disc formulas hold unchanged for spheres).
struct Vector3 {
  double x = 0, y = 0, z = 0;
};

/// An open time interval (lo, hi); empty when !(lo < hi).
struct TimeInterval {
  double lo = kInf, hi = -kInf;
  bool empty() const { return !(lo < hi); }
};

/// A disc moving linearly: centre at `from` at time t0 and at `to` at time t1 (t1 > t0),
/// or waiting at `from` (== to) over [t0, t1], where t1 may be +inf.
struct DiscMotion {
  Vector3 from, to;
  double t0 = 0, t1 = 0;
  double radius = 0;

  static DiscMotion move(Vector3 from, Vector3 to, double t0, double duration, double radius) {
    return DiscMotion{from, to, t0, t0 + duration, radius};
  }
  static DiscMotion wait(Vector3 at, double t0, double t1, double radius) {
    return DiscMotion{at, at, t0, t1, radius};
  }
  bool waiting() const { return from.x == to.x && from.y == to.y && from.z == to.z; }
  Vector3 velocity() const;
  Vector3 positionAt(double t) const;
};

/// The open interval of times inside both motions' time windows (open at the window ends)
/// during which the two discs collide; empty when they never do.
TimeInterval collisionInterval(const DiscMotion& a, const DiscMotion& b);
inline bool collide(const DiscMotion& a, const DiscMotion& b) {
  return !collisionInterval(a, b).empty();
}

/// The set of times t at which the linear motion p(t) = p0 + v t stays within (lo, hi) and
/// |p(t)| < R (R already net of the tolerance): the quadratic |p0 + v t|^2 - R^2 < 0.
TimeInterval quadraticBelow(Vector3 p0, Vector3 v, double R, double lo, double hi);

/// Move vs move, the CCBS unsafe interval: move A starts at time a.t0 and collides with
/// move B (fixed). Returns `end` such that A starting at any time in [a.t0, end) collides
/// with B and A starting at `end` does not. The colliding start times form one open interval
/// (the set of colliding (t, start) pairs is convex), found by bisection: with precision 0
/// to the resolution of doubles (exact up to rounding); with precision p > 0 it stops when
/// the bracket is shorter than p and returns its upper end, which may forbid up to p of
/// safe start times (upstream CCBS's behaviour). Returns a.t0 when A and B do not collide.
/// B waiting: closed form (unsafeStartsVsWait).
double unsafeIntervalEnd(const DiscMotion& a, const DiscMotion& b, double precision);

/// Move vs wait in closed form: the open interval of start times s of move `a` (its
/// duration and geometry fixed, a.t0 ignored) for which it collides with the disc waiting at
/// `at` (radius `radius`) over [w0, w1] (w1 may be +inf).
TimeInterval unsafeStartsVsWait(const DiscMotion& a, Vector3 at, double radius, double w0,
                                double w1);

/// Move vs any motion in closed form: the open interval of start times s of move `a` (its
/// duration and geometry fixed, a.t0 ignored) for which it collides with disc motion `b` (a
/// move, or a wait that may last until +inf). With x = s - b.t0 and tau = t - b.t0 the time
/// into b's window, a collision is a tau in [max(0, x), min(dB, x + dA)] at which the relative
/// position D + (vA - vB) tau - vA x is within the contact distance; the smallest distance
/// over tau is at one end of that range or at the unconstrained minimiser, each affine in x on
/// the three pieces of x where the ends of the range are, so each is one quadratic in x.
TimeInterval unsafeStarts(const DiscMotion& a, const DiscMotion& b);

/// The open interval of absolute times during which moving disc `a` overlaps a disc of
/// radius `radius` resting at `at` (only within a's own time window).
TimeInterval presenceOverlap(const DiscMotion& a, Vector3 at, double radius);

}  // namespace mapf
