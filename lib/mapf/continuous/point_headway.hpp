#pragma once
// The conflict geometry of two point agents for CCBS: the headway rule of
// model/point_agents.hpp (two points collide when they are at one point less than a headway h
// apart in time), on two straight constant-speed motions (DiscMotions; their radius is not
// used).
//
// Everything follows from one quantity: over the points both motions visit (their shared
// set: a point, a piece of a common line, or nothing), the range [lo, hi] of the time gap
// tB(x) - tA(x) between b's and a's times at the same point x (a wait is at its point during
// its whole window, so its times there are an interval). The two motions collide when some
// gap lies in (-h, h), i.e. lo < h and hi > -h. Delaying a by d shifts every gap by -d, so
// the colliding delays of a are the one open interval (lo - h, hi + h): CCBS's move/move rule
// (one interval of colliding start offsets) holds, in closed form.
#include <mapf/continuous/disc_motion.hpp>

namespace mapf {

/// Positions this close count as one point (distance units; twice the continuous validator's
/// tolerance, so that the solver sees every shared point the validator sees).
constexpr double kPointShareTolerance = 2e-9;

/// The time gaps of two point motions over their shared points.
struct HeadwayGaps {
  double lo = kInf, hi = -kInf;         ///< range of tB(x) - tA(x); empty when lo > hi
  double firstA = kInf, firstB = kInf;  ///< the earliest time each is at a shared point
  bool empty() const { return lo > hi; }
  /// Whether some gap is shorter than `headway` (a collision of two points).
  bool collide(double headway) const { return !empty() && lo < headway && hi > -headway; }
};

/// The gaps of motions a and b (either may wait; a wait may last until +inf).
HeadwayGaps headwayGaps(const DiscMotion& a, const DiscMotion& b);

/// The time at which `a` is at point `at`, if it passes it (a wait: its start time); +inf
/// when it never does.
double passageTime(const DiscMotion& a, Vector3 at);

}  // namespace mapf
