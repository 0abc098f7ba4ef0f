#include <mapf/geometry/convex_hull.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace mapf::geometry {

namespace {

double cross2(const Vec3& o, const Vec3& a, const Vec3& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Index of the point farthest from `measure(p)`, and that distance.
template <typename F>
std::pair<int, double> farthest(const std::vector<Vec3>& pts, F measure) {
  int best = 0;
  double dist = -1;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const double d = measure(pts[i]);
    if (d > dist) dist = d, best = i;
  }
  return {best, dist};
}

void addEdgesOfTriangles(Polytope3& p) {
  std::set<std::array<int, 2>> seen;
  for (const auto& t : p.triangles)
    for (int k = 0; k < 3; ++k) {
      std::array<int, 2> e{t[k], t[(k + 1) % 3]};
      if (e[0] > e[1]) std::swap(e[0], e[1]);
      if (seen.insert(e).second) p.edges.push_back(e);
    }
}

// Hull of points that lie in one plane (through `origin`, spanned by u and v).
Polytope3 flatHull(const std::vector<Vec3>& pts, const Vec3& origin, const Vec3& u,
                   const Vec3& v) {
  std::vector<Vec3> local;
  local.reserve(pts.size());
  for (const Vec3& p : pts) local.emplace_back((p - origin).dot(u), (p - origin).dot(v), 0);
  const std::vector<Vec3> hull = convexHull2(local);
  Polytope3 out;
  out.dimension = 2;
  for (const Vec3& h : hull) out.vertices.push_back(origin + h.x() * u + h.y() * v);
  for (int i = 1; i + 1 < static_cast<int>(hull.size()); ++i) out.triangles.push_back({0, i, i + 1});
  addEdgesOfTriangles(out);
  return out;
}

Polytope3 solidHull(const std::vector<Vec3>& pts) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  std::vector<K::Point_3> cgalPoints;
  cgalPoints.reserve(pts.size());
  for (const Vec3& p : pts) cgalPoints.emplace_back(p.x(), p.y(), p.z());
  Mesh mesh;
  CGAL::convex_hull_3(cgalPoints.begin(), cgalPoints.end(), mesh);
  Polytope3 out;
  out.dimension = 3;
  std::vector<int> index(mesh.num_vertices(), -1);
  for (auto vd : mesh.vertices()) {
    index[vd.idx()] = static_cast<int>(out.vertices.size());
    const auto& p = mesh.point(vd);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto fd : mesh.faces()) {
    std::vector<int> ids;
    for (auto vd : CGAL::vertices_around_face(mesh.halfedge(fd), mesh)) ids.push_back(index[vd.idx()]);
    for (int i = 1; i + 1 < static_cast<int>(ids.size()); ++i)
      out.triangles.push_back({ids[0], ids[i], ids[i + 1]});
  }
  addEdgesOfTriangles(out);
  return out;
}

}  // namespace

std::vector<Vec3> convexHull2(std::vector<Vec3> points) {
  for (Vec3& p : points) p.z() = 0;
  std::sort(points.begin(), points.end(), [](const Vec3& a, const Vec3& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() <= 2) return points;
  std::vector<Vec3> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // lower chain
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

Polytope3 convexHull3(const std::vector<Vec3>& points) {
  if (points.empty()) throw std::invalid_argument("convex hull of no points");
  // The affine dimension, with a tolerance relative to the extent of the set.
  const Vec3& p0 = points[0];
  const auto [i1, d1] = farthest(points, [&](const Vec3& p) { return (p - p0).norm(); });
  const double eps = 1e-12 * std::max(1.0, d1);
  if (d1 <= eps) {
    Polytope3 out;
    out.vertices = {p0};
    return out;
  }
  const Vec3 u = (points[i1] - p0) / d1;
  const auto [i2, d2] =
      farthest(points, [&](const Vec3& p) { return ((p - p0) - (p - p0).dot(u) * u).norm(); });
  if (d2 <= eps) {  // collinear: the two extreme points along u
    const auto lo = farthest(points, [&](const Vec3& p) { return -(p - p0).dot(u); });
    const auto hi = farthest(points, [&](const Vec3& p) { return (p - p0).dot(u); });
    Polytope3 out;
    out.dimension = 1;
    out.vertices = {points[lo.first], points[hi.first]};
    out.edges = {{0, 1}};
    return out;
  }
  const Vec3 w = points[i2] - p0;
  const Vec3 v = (w - w.dot(u) * u).normalized();
  const Vec3 n = u.cross(v);
  const auto [i3, d3] = farthest(points, [&](const Vec3& p) { return std::abs((p - p0).dot(n)); });
  (void)i3;
  if (d3 <= eps) return flatHull(points, p0, u, v);
  return solidHull(points);
}

}  // namespace mapf::geometry
