#include <mapf/geometry/convex_region.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <mapf/geometry/convex_hull.hpp>

namespace mapf::geometry {

namespace {

// Each clip narrows the open interval (lo, hi) of the line r0 + s d to the part inside one
// open convex set and returns whether anything is left.

bool clipHalfspace(const Vec3& n, double offset, const Vec3& r0, const Vec3& d, double& lo,
                   double& hi) {
  const double a = n.dot(d), b = offset - n.dot(r0);
  if (a == 0) return b > 0;
  const double s = b / a;
  if (a > 0)
    hi = std::min(hi, s);
  else
    lo = std::max(lo, s);
  return lo < hi;
}

// |w0 + s d| < R.
bool clipBall(const Vec3& w0, const Vec3& d, double radius, double& lo, double& hi) {
  const double a = d.squaredNorm();
  if (a == 0) return w0.squaredNorm() < radius * radius;
  // Closest approach computed from the positions, not from expanded coefficients.
  const double sMin = -w0.dot(d) / a;
  const double gap = radius * radius - (w0 + sMin * d).squaredNorm();
  if (gap <= 0) return false;
  const double half = std::sqrt(gap / a);
  lo = std::max(lo, sMin - half);
  hi = std::min(hi, sMin + half);
  return lo < hi;
}

// The open finite cylinder of radius R around the segment p-q (without the end caps).
bool clipCylinder(const Vec3& p, const Vec3& q, double radius, const Vec3& r0, const Vec3& d,
                  double& lo, double& hi) {
  const Vec3 e = q - p;
  const double len2 = e.squaredNorm();
  if (!clipHalfspace(-e, -e.dot(p), r0, d, lo, hi) || !clipHalfspace(e, e.dot(q), r0, d, lo, hi))
    return false;
  const Vec3 w0 = r0 - p;
  const Vec3 w0Perp = w0 - (w0.dot(e) / len2) * e;
  const Vec3 dPerp = d - (d.dot(e) / len2) * e;
  return clipBall(w0Perp, dPerp, radius, lo, hi);
}

void widen(double lo, double hi, double& enter, double& exit) {
  enter = std::min(enter, lo);
  exit = std::max(exit, hi);
}

}  // namespace

ConvexRegion::ConvexRegion(int dimension, const std::vector<Vec3>& points, double radius)
    : dimension_(dimension), radius_(radius) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("a convex region has dimension 2 or 3");
  if (points.empty()) throw std::invalid_argument("a convex region needs at least one point");
  if (!(radius >= 0)) throw std::invalid_argument("a convex region's radius must be >= 0");
  if (dimension == 2) {
    vertices_ = convexHull2(points);
    const int n = static_cast<int>(vertices_.size());
    const int numEdges = n >= 3 ? n : n - 1;  // a polygon is closed; a segment has one edge
    for (int i = 0; i < numEdges; ++i) edges_.push_back({i, (i + 1) % n});
    solid_ = n >= 3;
    if (solid_)
      for (int i = 0; i < n; ++i) {  // counter-clockwise: the outward normal is (dy, -dx)
        const Vec3 e = vertices_[(i + 1) % n] - vertices_[i];
        const Vec3 normal = Vec3(e.y(), -e.x(), 0).normalized();
        planes_.push_back({normal, normal.dot(vertices_[i])});
      }
  } else {
    const Polytope3 hull = convexHull3(points);
    vertices_ = hull.vertices;
    edges_ = hull.edges;
    solid_ = hull.dimension == 3;
    for (const auto& t : hull.triangles) {
      const Vec3 &a = vertices_[t[0]], &b = vertices_[t[1]], &c = vertices_[t[2]];
      const Vec3 normal = (b - a).cross(c - a).normalized();
      Facet f;
      f.plane = {normal, normal.dot(a)};
      const Vec3* corner[3] = {&a, &b, &c};
      for (int k = 0; k < 3; ++k) {
        const Vec3& from = *corner[k];
        const Vec3& to = *corner[(k + 1) % 3];
        const Vec3& other = *corner[(k + 2) % 3];
        Vec3 side = (to - from).cross(normal).normalized();
        if (side.dot(other - from) > 0) side = -side;  // flat fans have either orientation
        f.sides[k] = {side, side.dot(from)};
      }
      if (solid_) planes_.push_back(f.plane);
      facets_.push_back(f);
    }
  }
  for (const Vec3& v : vertices_) boundingRadius_ = std::max(boundingRadius_, v.norm());
  boundingRadius_ += radius_;
}

ConvexRegion ConvexRegion::shrunk(double depth) const {
  ConvexRegion out = *this;
  const double fromRadius = std::min(depth, radius_);
  out.radius_ = radius_ - fromRadius;
  const double fromPlanes = depth - fromRadius;
  for (Plane& p : out.planes_) p.offset -= fromPlanes;
  out.boundingRadius_ = boundingRadius_ - fromRadius;
  return out;
}

void ConvexRegion::addPieceIntervals(const Vec3& r0, const Vec3& d, double sLo, double sHi,
                                     double& enter, double& exit) const {
  if (solid_) {  // K itself
    double lo = sLo, hi = sHi;
    bool inside = true;
    for (const Plane& p : planes_)
      if (!(inside = clipHalfspace(p.normal, p.offset, r0, d, lo, hi))) break;
    if (inside) widen(lo, hi, enter, exit);
  }
  if (radius_ <= 0) return;
  for (const Vec3& v : vertices_) {
    double lo = sLo, hi = sHi;
    if (clipBall(r0 - v, d, radius_, lo, hi)) widen(lo, hi, enter, exit);
  }
  for (const auto& e : edges_) {
    double lo = sLo, hi = sHi;
    if (clipCylinder(vertices_[e[0]], vertices_[e[1]], radius_, r0, d, lo, hi))
      widen(lo, hi, enter, exit);
  }
  for (const Facet& f : facets_) {  // the slab of thickness 2R over the triangle
    double lo = sLo, hi = sHi;
    if (clipHalfspace(f.plane.normal, f.plane.offset + radius_, r0, d, lo, hi) &&
        clipHalfspace(-f.plane.normal, -f.plane.offset + radius_, r0, d, lo, hi) &&
        clipHalfspace(f.sides[0].normal, f.sides[0].offset, r0, d, lo, hi) &&
        clipHalfspace(f.sides[1].normal, f.sides[1].offset, r0, d, lo, hi) &&
        clipHalfspace(f.sides[2].normal, f.sides[2].offset, r0, d, lo, hi))
      widen(lo, hi, enter, exit);
  }
}

std::optional<Interval> ConvexRegion::lineInside(const Vec3& r0, const Vec3& d, double sLo,
                                                 double sHi) const {
  if (!hasInterior() || !(sLo < sHi)) return std::nullopt;
  {  // broad reject: the line misses the bounding ball
    double lo = sLo, hi = sHi;
    if (!clipBall(r0, d, boundingRadius_, lo, hi)) return std::nullopt;
  }
  double enter = std::numeric_limits<double>::infinity();
  double exit = -enter;
  addPieceIntervals(r0, d, sLo, sHi, enter, exit);
  if (!(enter < exit)) return std::nullopt;
  return Interval{enter, exit};
}

bool ConvexRegion::contains(const Vec3& p) const {
  return lineInside(p, Vec3::Zero(), 0, 1).has_value();
}

}  // namespace mapf::geometry
