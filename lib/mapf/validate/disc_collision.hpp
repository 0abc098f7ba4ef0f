#pragma once
// Narrow phase of the continuous validator: one pair of discs on straight constant-velocity
// motions, and a disc's segment against one grid cell. Conventions are those of
// continuous_validator.hpp (touching is not a collision; two point agents are checked by
// point_headway.hpp instead).
#include <optional>

#include <mapf/model/graph.hpp>

namespace mapf {

/// A disc moving at constant velocity from `from` (at t0) to `to` (at t1), or waiting when
/// from == to; t1 may be +infinity for a wait. With t1 == t0 it is the disc at `from` at
/// that instant.
struct MovingDisc {
  double t0 = 0, t1 = 0;
  Point from, to;
  double radius = 0;
};

struct OverlapTimes {
  double enter = 0, exit = 0;
};

/// The times within both motions' common time window at which the two discs collide
/// (conventions of continuous_validator.hpp), or nullopt. The overlap set of two straight
/// constant-velocity motions is one interval: the squared distance is a quadratic in t.
std::optional<OverlapTimes> discCollisionInterval(const MovingDisc& a, const MovingDisc& b,
                                                  double overlapTolerance = 1e-9);

/// Euclidean distance between the segment p-q and the closed axis-aligned box [lo, hi]
/// (2D; z ignored); 0 when they meet.
double segmentBoxDistance(const Point& p, const Point& q, const Point& lo, const Point& hi);

}  // namespace mapf
