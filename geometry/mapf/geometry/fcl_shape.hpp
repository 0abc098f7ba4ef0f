#pragma once
// A shape as an FCL collision geometry, for FCL's broad phase and as an independent oracle of
// the closed-form timed queries. 2D shapes become prisms of height 1 around z = 0 (a disc a
// cylinder, a rectangle a box, a polygon a convex prism), so two 2D shapes placed in the plane
// z = 0 collide in FCL exactly when they overlap in the plane.
#include <fcl/fcl.h>

#include <memory>

#include <mapf/geometry/shape.hpp>

namespace mapf::geometry {

/// The shape in its own frame (the yaw of a box is in fclPose, not in the geometry).
std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape& shape);
/// The pose of fclGeometry(shape) when the agent's reference point is at `at`.
fcl::Transform3d fclPose(const Shape& shape, const Vec3& at);
/// FCL's discrete collision test (GJK with libccd) of the two shapes at these positions.
/// FCL counts contact within its tolerance (about 1e-6) as a collision.
bool fclCollide(const Shape& a, const Vec3& atA, const Shape& b, const Vec3& atB);

/// A shape with its FCL geometry built once, for repeated tests.
struct FclShape {
  explicit FclShape(const Shape& s) : shape(s), geometry(fclGeometry(s)) {}
  Shape shape;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};
bool fclCollide(const FclShape& a, const Vec3& atA, const FclShape& b, const Vec3& atB);
/// FCL's distance between the two shapes (GJK with libccd); <= 0 when they touch or overlap.
double fclDistance(const FclShape& a, const Vec3& atA, const FclShape& b, const Vec3& atB);

}  // namespace mapf::geometry
