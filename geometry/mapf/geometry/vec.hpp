#pragma once
// Vectors of the geometry module: Eigen's 3-vectors, also for 2D shapes (which live in the
// plane z = 0), and conversions from the model's Point.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <mapf/model/graph.hpp>

namespace mapf::geometry {

using Vec3 = Eigen::Vector3d;

inline Vec3 toVec(const Point& p) { return Vec3(p.x, p.y, p.z); }
inline Point toPoint(const Vec3& v) { return Point{v.x(), v.y(), v.z()}; }

/// An open interval of time (or of a line parameter) [enter, exit], enter <= exit.
struct Interval {
  double enter = 0, exit = 0;
  double length() const { return exit - enter; }
};

}  // namespace mapf::geometry
