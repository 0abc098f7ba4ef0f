#pragma once
// Narrow and broad phase of the continuous validator for pairs of point agents: the headway
// rule of model/point_agents.hpp (two points collide when they are at one point less than the
// headway apart in time). Written for the validator alone: it shares no code with the
// solvers' point_headway (lib/continuous), so that the two check each other.
//
// A pair of motions (MovingDisc, radius unused) shares a set of points: none, one point, or a
// stretch of a common line. Each motion is at a shared point at one time (moving) or during
// its whole window (waiting). The pair collides when at some shared point the two times are
// less than `headway - headwayTolerance` apart; positions within `overlapTolerance` are one
// point.
#include <optional>
#include <vector>

#include <mapf/validate/disc_collision.hpp>
#include <mapf/validate/report.hpp>
#include <mapf/validate/trajectory_sweep.hpp>

namespace mapf {

struct HeadwayHit {
  double gap = 0;            ///< the smallest time gap at a shared point
  double first = 0, second = 0;  ///< the two agents' times there (first <= second)
};

/// The closest passage in time of two point motions at a shared point, or nullopt when they
/// share no point.
std::optional<HeadwayHit> closestPassage(const MovingDisc& a, const MovingDisc& b,
                                         double overlapTolerance);

/// The collisions of point agents i and j (appended to `out`): every pair of their segments up
/// to `headway` apart in time whose closest passage is less than headway - headwayTolerance
/// apart; hits of one pair whose time spans [first, second] meet are merged into one
/// collision, reported with t = [first, second] and the kind of its first hit.
void sweepPointPair(int i, const sweep::Trajectory<MovingDisc>& a, int j,
                    const sweep::Trajectory<MovingDisc>& b, double headway,
                    double headwayTolerance, double overlapTolerance,
                    std::vector<CollisionReport>& out);

}  // namespace mapf
