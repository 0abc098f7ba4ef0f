#include <mapf/geometry/fcl_shape.hpp>

#include <mapf/geometry/convex_hull.hpp>

namespace mapf::geometry {

namespace {

constexpr double kPrismHeight = 1.0;

// An FCL convex polytope from a hull: vertices and faces encoded as [n, i1 .. in, ...].
std::shared_ptr<fcl::CollisionGeometryd> convexFromHull(const Polytope3& hull) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const Vec3& v : hull.vertices) vertices->push_back(v);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
}

std::shared_ptr<fcl::CollisionGeometryd> prism(const std::vector<Vec3>& polygon) {
  std::vector<Vec3> pts;
  for (const Vec3& p : polygon) {
    pts.emplace_back(p.x(), p.y(), -kPrismHeight / 2);
    pts.emplace_back(p.x(), p.y(), kPrismHeight / 2);
  }
  return convexFromHull(convexHull3(pts));
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape& s) {
  switch (s.kind()) {
    case ShapeKind::Point: return std::make_shared<fcl::Sphered>(1e-9);  // FCL has no points
    case ShapeKind::Disc: return std::make_shared<fcl::Cylinderd>(s.radius(), kPrismHeight);
    case ShapeKind::Rectangle:
      return std::make_shared<fcl::Boxd>(s.size().x(), s.size().y(), kPrismHeight);
    case ShapeKind::Polygon: return prism(s.core());
    case ShapeKind::Sphere: return std::make_shared<fcl::Sphered>(s.radius());
    case ShapeKind::Box: return std::make_shared<fcl::Boxd>(s.size().x(), s.size().y(), s.size().z());
    case ShapeKind::Capsule: return std::make_shared<fcl::Capsuled>(s.radius(), s.length());
    case ShapeKind::ConvexMesh: return convexFromHull(convexHull3(s.core()));
  }
  return nullptr;
}

fcl::Transform3d fclPose(const Shape& s, const Vec3& at) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = at;
  if (s.kind() == ShapeKind::Rectangle || s.kind() == ShapeKind::Box)
    pose.linear() = Eigen::AngleAxisd(s.yaw(), Vec3::UnitZ()).toRotationMatrix();
  return pose;
}

bool fclCollide(const Shape& a, const Vec3& atA, const Shape& b, const Vec3& atB) {
  return fclCollide(FclShape(a), atA, FclShape(b), atB);
}

bool fclCollide(const FclShape& a, const Vec3& atA, const FclShape& b, const Vec3& atB) {
  const fcl::CollisionObjectd oa(a.geometry, fclPose(a.shape, atA));
  const fcl::CollisionObjectd ob(b.geometry, fclPose(b.shape, atB));
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result;
  fcl::collide(&oa, &ob, request, result);
  return result.isCollision();
}

double fclDistance(const FclShape& a, const Vec3& atA, const FclShape& b, const Vec3& atB) {
  const fcl::CollisionObjectd oa(a.geometry, fclPose(a.shape, atA));
  const fcl::CollisionObjectd ob(b.geometry, fclPose(b.shape, atB));
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return result.min_distance;
}

}  // namespace mapf::geometry
