#include <mapf/geometry/shape.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <mapf/geometry/convex_hull.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::geometry {

namespace {

constexpr double kPi = 3.14159265358979323846;

void requirePositive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0))
    throw ShapeError(what + " must be a positive number, not " + json::formatNumber(v));
}

void requireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw ShapeError(what + " must be a finite number");
}

Vec3 rotateZ(const Vec3& p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
}

double cross2(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
}

std::string joinPoints(const std::vector<Vec3>& pts, int dim) {
  std::string out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i) out += ";";
    out += json::formatNumber(pts[i].x()) + "," + json::formatNumber(pts[i].y());
    if (dim == 3) out += "," + json::formatNumber(pts[i].z());
  }
  return out;
}

}  // namespace

Shape Shape::point(int dimension) {
  if (dimension != 2 && dimension != 3) throw ShapeError("a point has dimension 2 or 3");
  Shape s;
  s.kind_ = ShapeKind::Point;
  s.dimension_ = dimension;
  s.core_ = {Vec3::Zero()};
  return s;
}

Shape Shape::disc(double radius) {
  requirePositive(radius, "disc radius");
  Shape s;
  s.kind_ = ShapeKind::Disc;
  s.radius_ = s.roundRadius_ = radius;
  s.core_ = {Vec3::Zero()};
  return s;
}

Shape Shape::rectangle(double width, double height, double yaw) {
  requirePositive(width, "box width");
  requirePositive(height, "box height");
  requireFinite(yaw, "box yaw");
  Shape s;
  s.kind_ = ShapeKind::Rectangle;
  s.size_ = Vec3(width, height, 0);
  s.yaw_ = yaw;
  for (const auto& [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    s.core_.push_back(rotateZ(Vec3(x * width / 2, y * height / 2, 0), yaw));
  return s;
}

Shape Shape::polygon(const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 3) throw ShapeError("a polygon needs at least 3 points");
  for (const Vec3& p : points) requireFinite(p.x() + p.y(), "a polygon point");
  // Strictly convex and simple: every turn has the same sign, and the turns add up to one
  // full revolution (a star polygon turns the same way but winds more than once).
  double sign = 0, turning = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 &a = points[i], &b = points[(i + 1) % n], &c = points[(i + 2) % n];
    const double cr = cross2(a, b, c);
    // Scene obstacles are not bounded by kMaxShapeLength: products that overflow would make
    // the tests below depend on the order of the points.
    if (!std::isfinite(cr)) throw ShapeError("the polygon's coordinates are too large");
    if (cr == 0) throw ShapeError("polygon point " + std::to_string((i + 1) % n) +
                                  " is collinear with its neighbours or repeated");
    if (sign == 0) sign = cr;
    if ((cr > 0) != (sign > 0))
      throw ShapeError("the polygon is not convex at point " + std::to_string((i + 1) % n));
    const Vec3 u = b - a, v = c - b;
    turning += std::atan2(u.x() * v.y() - u.y() * v.x(), u.x() * v.x() + u.y() * v.y());
  }
  if (std::abs(std::abs(turning) - 2 * kPi) > 1e-6)
    throw ShapeError("the polygon is not simple (it winds around more than once)");
  Shape s;
  s.kind_ = ShapeKind::Polygon;
  for (const Vec3& p : points) s.points_.emplace_back(p.x(), p.y(), 0);
  if (sign < 0) std::reverse(s.points_.begin(), s.points_.end());
  s.core_ = s.points_;
  return s;
}

Shape Shape::sphere(double radius) {
  requirePositive(radius, "sphere radius");
  Shape s;
  s.kind_ = ShapeKind::Sphere;
  s.radius_ = s.roundRadius_ = radius;
  s.core_ = {Vec3::Zero()};
  return s;
}

Shape Shape::box(double width, double height, double depth, double yaw) {
  requirePositive(width, "box width");
  requirePositive(height, "box height");
  requirePositive(depth, "box depth");
  requireFinite(yaw, "box yaw");
  Shape s;
  s.kind_ = ShapeKind::Box;
  s.size_ = Vec3(width, height, depth);
  s.yaw_ = yaw;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1})
        s.core_.push_back(rotateZ(Vec3(x * width / 2, y * height / 2, z * depth / 2), yaw));
  return s;
}

Shape Shape::capsule(double radius, double length) {
  requirePositive(radius, "capsule radius");
  if (!(std::isfinite(length) && length >= 0))
    throw ShapeError("capsule length must be a number >= 0");
  Shape s;
  s.kind_ = ShapeKind::Capsule;
  s.radius_ = s.roundRadius_ = radius;
  s.length_ = length;
  s.core_ = {Vec3(0, 0, -length / 2), Vec3(0, 0, length / 2)};
  return s;
}

Shape Shape::convexMesh(const std::vector<Vec3>& points) {
  if (points.size() < 4) throw ShapeError("a convex mesh needs at least 4 points");
  for (const Vec3& p : points) requireFinite(p.sum(), "a mesh point");
  const Polytope3 hull = convexHull3(points);
  if (hull.dimension < 3) throw ShapeError("the mesh points are coplanar (no volume)");
  Shape s;
  s.kind_ = ShapeKind::ConvexMesh;
  s.points_ = points;
  s.core_ = hull.vertices;
  return s;
}

int Shape::dimension() const {
  switch (kind_) {
    case ShapeKind::Point: return dimension_;
    case ShapeKind::Disc:
    case ShapeKind::Rectangle:
    case ShapeKind::Polygon:
      return 2;
    default:
      return 3;
  }
}

const char* Shape::typeName() const {
  switch (kind_) {
    case ShapeKind::Point: return "point";
    case ShapeKind::Disc: return "disc";
    case ShapeKind::Rectangle:
    case ShapeKind::Box: return "box";
    case ShapeKind::Polygon: return "polygon";
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Capsule: return "capsule";
    case ShapeKind::ConvexMesh: return "mesh";
  }
  return "?";
}

double Shape::boundingRadius() const {
  double r = 0;
  for (const Vec3& p : core_) r = std::max(r, std::hypot(p.x(), p.y(), p.z()));  // no overflow
  return r + roundRadius_;
}

Vec3 Shape::aabbMin() const {
  Vec3 lo = core_[0];
  for (const Vec3& p : core_) lo = lo.cwiseMin(p);
  const double z = dimension() == 2 ? 0 : roundRadius_;
  return lo - Vec3(roundRadius_, roundRadius_, z);
}

Vec3 Shape::aabbMax() const {
  Vec3 hi = core_[0];
  for (const Vec3& p : core_) hi = hi.cwiseMax(p);
  const double z = dimension() == 2 ? 0 : roundRadius_;
  return hi + Vec3(roundRadius_, roundRadius_, z);
}

std::string Shape::describe() const {
  const auto num = [](double v) { return json::formatNumber(v); };
  const std::string yaw = yaw_ != 0 ? "@" + num(yaw_) : "";
  switch (kind_) {
    case ShapeKind::Point: return "point:" + std::to_string(dimension_);
    case ShapeKind::Disc: return "disc:" + num(radius_);
    case ShapeKind::Rectangle: return "box:" + num(size_.x()) + "x" + num(size_.y()) + yaw;
    case ShapeKind::Polygon: return "polygon:" + joinPoints(points_, 2);
    case ShapeKind::Sphere: return "sphere:" + num(radius_);
    case ShapeKind::Box:
      return "box:" + num(size_.x()) + "x" + num(size_.y()) + "x" + num(size_.z()) + yaw;
    case ShapeKind::Capsule: return "capsule:" + num(radius_) + "x" + num(length_);
    case ShapeKind::ConvexMesh: return "mesh:" + joinPoints(points_, 3);
  }
  return "?";
}

namespace {

std::vector<Vec3> toPoints(const std::vector<std::vector<double>>& pts) {
  std::vector<Vec3> out;
  for (const std::vector<double>& q : pts) out.emplace_back(q[0], q[1], q.size() == 3 ? q[2] : 0);
  return out;
}

}  // namespace

// The members were checked once, by lib/io/shape_spec (shapeSpec); this only builds.
Shape makeShape(const ShapeSpec& spec) {
  const std::string& type = spec.type;
  const ShapeParams& p = spec.params;
  if (type == "disc") return Shape::disc(*p.radius);
  if (type == "sphere") return Shape::sphere(*p.radius);
  const double yaw = p.yaw.value_or(0);
  if (type == "box" && p.size.size() == 2) return Shape::rectangle(p.size[0], p.size[1], yaw);
  if (type == "box") return Shape::box(p.size[0], p.size[1], p.size[2], yaw);
  if (type == "capsule") return Shape::capsule(*p.radius, *p.length);
  if (type == "polygon") return Shape::polygon(toPoints(p.points));
  return Shape::convexMesh(toPoints(p.points));
}

Shape makeShape(const std::string& type, const ShapeParams& p) {
  return makeShape(shapeSpec(type, p));
}

Shape parseShapeSpec(const std::string& spec) { return makeShape(parseShapeSpecText(spec)); }

Shape shapeFromJson(const json::Value& v, const json::Source& src, const std::string& what) {
  const ShapeSpec spec = readShapeSpecJson(v, src, what);
  try {
    return makeShape(spec);
  } catch (const ShapeError& e) {
    src.fail(v, what + ": " + e.what());
  }
}

}  // namespace mapf::geometry
