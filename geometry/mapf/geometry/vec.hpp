#pragma once
// Vectors of the geometry module: Eigen's 3-vectors, also for 2D shapes (which live in the
// plane z = 0), and conversions from the model's Point.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <mapf/model/graph.hpp>

namespace mapf::geometry {

/// A point or direction (z = 0 in 2D).
using Vec3 = Eigen::Vector3d;

/// The Point as a vector.
inline Vec3 toVec(const Point& p) { return Vec3(p.x, p.y, p.z); }
/// The vector as a Point.
inline Point toPoint(const Vec3& v) { return Point{v.x(), v.y(), v.z()}; }

/// An open interval of time (or of a line parameter) [enter, exit], enter <= exit.
struct Interval {
  double enter = 0;  ///< start
  double exit = 0;   ///< end
  double length() const { return exit - enter; }  ///< exit - enter
};

}  // namespace mapf::geometry
