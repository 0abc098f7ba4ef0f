#pragma once
// A rounded convex polytope K (+) B(R): the convex hull K of finitely many points, grown by a
// ball (disc in 2D) of radius R >= 0, and the exact parameter interval in which a straight line
// runs through its interior.
//
// Every pair of the module's shapes has such a Minkowski difference (a disc or sphere is a
// point grown by its radius, a capsule a segment grown by its radius, a box or polygon a
// polytope with R = 0), so this one class answers all timed pair queries.
//
// The line query is closed form: K (+) B(R) is the union of K (clipped by its facet planes,
// Cyrus-Beck), a ball at every vertex, a finite cylinder around every edge and (in 3D) a slab
// over every facet triangle; the line meets each piece in an interval given by half-space
// clips and one quadratic, and since the union is convex the line's interval is the hull of
// the pieces' intervals. All sets are open: a line that only touches the boundary, or slides
// along a face, is not inside.
#include <array>
#include <optional>
#include <vector>

#include <mapf/geometry/vec.hpp>

namespace mapf::geometry {

class ConvexRegion {
 public:
  /// conv(points) (+) B(radius) in `dimension` 2 (z ignored) or 3; throws std::invalid_argument
  /// on an empty point set, a negative radius or a dimension other than 2 or 3.
  ConvexRegion(int dimension, const std::vector<Vec3>& points, double radius);

  /// The points of this region whose depth inside it exceeds `depth` (the inner parallel
  /// body): the radius shrinks first, then the facet planes move inward.
  ConvexRegion shrunk(double depth) const;

  /// The open sub-interval (enter, exit) of [sLo, sHi] where r0 + s d lies in the interior,
  /// or nullopt. sHi may be +infinity; d may be zero (then all of [sLo, sHi] or nothing).
  std::optional<Interval> lineInside(const Vec3& r0, const Vec3& d, double sLo, double sHi) const;
  /// Whether p lies in the interior.
  bool contains(const Vec3& p) const;

  int dimension() const { return dimension_; }
  bool hasInterior() const { return solid_ || radius_ > 0; }
  double radius() const { return radius_; }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  /// max |x| over the region (a ball around the origin that contains it).
  double boundingRadius() const { return boundingRadius_; }

 private:
  struct Plane {
    Vec3 normal;  // unit, outward
    double offset;  // inside: normal . x < offset
  };
  struct Facet {  // a triangle of a 3D hull: its plane and its three side planes
    Plane plane;
    std::array<Plane, 3> sides;
  };

  ConvexRegion() = default;
  void addPieceIntervals(const Vec3& r0, const Vec3& d, double sLo, double sHi, double& enter,
                         double& exit) const;

  int dimension_ = 2;
  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<Facet> facets_;  // 3D, with R > 0
  std::vector<Plane> planes_;  // the facet planes of a full-dimensional K (its interior)
  bool solid_ = false;         // K itself has an interior
  double radius_ = 0;
  double boundingRadius_ = 0;
};

}  // namespace mapf::geometry
