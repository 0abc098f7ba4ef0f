#pragma once
// Convex hulls of point sets: in the plane (Andrew's monotone chain, counter-clockwise, no
// collinear vertices) and in space (CGAL's convex_hull_3 for full-dimensional sets; flat,
// collinear and single-point sets are recognised first and returned in reduced form).
#include <array>
#include <vector>

#include <mapf/geometry/vec.hpp>

namespace mapf::geometry {

/// The vertices of the convex hull of `points` (z ignored) counter-clockwise, without
/// repeated or collinear vertices: 1 vertex for a point set, 2 for a segment.
std::vector<Vec3> convexHull2(std::vector<Vec3> points);

/// A convex polytope in space given by its hull.
struct Polytope3 {
  int dimension = 0;                           // affine dimension of the points: 0..3
  std::vector<Vec3> vertices;                  // the hull's vertices
  std::vector<std::array<int, 3>> triangles;  // dimension 3: outward (CCW seen from outside);
                                               // dimension 2: a fan over the flat polygon
  std::vector<std::array<int, 2>> edges;       // the triangles' edges (or the segment)
};

/// The convex hull of `points` in space; throws std::invalid_argument when empty.
Polytope3 convexHull3(const std::vector<Vec3>& points);

}  // namespace mapf::geometry
