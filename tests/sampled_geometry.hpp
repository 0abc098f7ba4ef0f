#pragma once
// The tests' own convex bodies and their overlap test, written without FCL, CGAL or the
// geometry module, as the second opinion on the continuous and shaped validators: discs,
// spheres and points (round bodies), convex polygons and rectangles (2D), boxes turned about z
// (3D). A body is built from the same numbers as the shape text an Agent carries, and the
// separation of two placed bodies is measured directly:
//   separation > 0: apart (a lower bound of their distance),
//   separation < 0: overlapping, by exactly that penetration depth,
// by the separating axis theorem for polytopes (every face normal and, in 3D, every cross
// product of edge directions: the minimum overlap over them is the penetration depth) and by
// signed distances for round bodies. Moving either body by d changes it by at most |d|, so a
// sampled minimum over time is off by at most the relative speed times half the step.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <mapf/io/json.hpp>
#include <mapf/model/graph.hpp>

namespace mapf::test {

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 v3(const Point& p) { return {p.x, p.y, p.z}; }

/// A convex body that translates with its reference point.
struct Body {
  enum Kind { Round, Polygon, Box } kind = Round;
  int dimension = 2;
  double radius = 0;           // Round: a disc (2D) or sphere (3D); 0: a point
  std::vector<V3> corners;     // Polygon: counter-clockwise, relative to the reference point
  V3 half;                     // Box: half extents along its own axes
  double yaw = 0;              // Box: turn about z
  std::string spec;            // the Agent::shape text ("" for an unshaped disc or point)
};

/// Numbers of the shape texts: k / 100, printed exactly as the shape parser reads them back.
inline std::string shapeNumber(double v) { return json::formatNumber(v); }

inline Body roundBody(double radius, int dimension, bool shaped) {
  Body b;
  b.dimension = dimension;
  b.radius = radius;
  if (shaped && radius > 0) b.spec = (dimension == 2 ? "disc:" : "sphere:") + shapeNumber(radius);
  return b;
}

/// A w x h rectangle turned by yaw: its corners computed here (not by the geometry module).
inline Body rectangleBody(double w, double h, double yaw) {
  Body b;
  b.kind = Body::Polygon;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const auto& [x, y] : {std::pair{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2},
                             {-w / 2, h / 2}})
    b.corners.push_back({c * x - s * y, s * x + c * y, 0});
  b.spec = "box:" + shapeNumber(w) + "x" + shapeNumber(h) + (yaw != 0 ? "@" + shapeNumber(yaw) : "");
  return b;
}

/// The convex polygon of these corners (counter-clockwise, strictly convex).
inline Body polygonBody(const std::vector<V3>& ccw) {
  Body b;
  b.kind = Body::Polygon;
  b.corners = ccw;
  b.spec = "polygon:";
  for (size_t k = 0; k < ccw.size(); ++k)
    b.spec += (k ? ";" : "") + shapeNumber(ccw[k].x) + "," + shapeNumber(ccw[k].y);
  return b;
}

/// A w x h x d box turned by yaw about z.
inline Body boxBody(double w, double h, double d, double yaw) {
  Body b;
  b.kind = Body::Box;
  b.dimension = 3;
  b.half = {w / 2, h / 2, d / 2};
  b.yaw = yaw;
  b.spec = "box:" + shapeNumber(w) + "x" + shapeNumber(h) + "x" + shapeNumber(d) +
           (yaw != 0 ? "@" + shapeNumber(yaw) : "");
  return b;
}

/// The strictly convex hull of points in the plane, counter-clockwise (monotone chain).
inline std::vector<V3> convexHullOf(std::vector<V3> p) {
  std::sort(p.begin(), p.end(), [](V3 a, V3 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto turn = [](V3 o, V3 a, V3 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<V3> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

namespace sampled_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The gap of two sets' projections on the unit axis n (negative: their overlap).
inline double axisGap(const std::vector<V3>& a, const std::vector<V3>& b, V3 n) {
  double a0 = kInf, a1 = -kInf, b0 = kInf, b1 = -kInf;
  for (V3 p : a) a0 = std::min(a0, dot(p, n)), a1 = std::max(a1, dot(p, n));
  for (V3 p : b) b0 = std::min(b0, dot(p, n)), b1 = std::max(b1, dot(p, n));
  return std::max(b0 - a1, a0 - b1);
}

inline std::vector<V3> placed(const std::vector<V3>& corners, V3 at) {
  std::vector<V3> out;
  for (V3 c : corners) out.push_back(c + at);
  return out;
}

// Separating axis theorem over the edge normals of two convex polygons.
inline double polygonSeparation(const std::vector<V3>& a, const std::vector<V3>& b) {
  double best = -kInf;
  for (const auto* poly : {&a, &b})
    for (size_t i = 0; i < poly->size(); ++i) {
      const V3 e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const V3 n = V3{e.y, -e.x, 0} * (1 / norm(e));
      best = std::max(best, axisGap(a, b, n));
    }
  return best;
}

// Signed distance from c to a convex counter-clockwise polygon (negative inside).
inline double polygonSignedDistance(const std::vector<V3>& poly, V3 c) {
  double outside = kInf, inside = -kInf;
  bool in = true;
  for (size_t i = 0; i < poly.size(); ++i) {
    const V3 a = poly[i], b = poly[(i + 1) % poly.size()];
    const V3 e = b - a;
    const double u = std::clamp(dot(c - a, e) / dot(e, e), 0.0, 1.0);
    const V3 d = c - (a + e * u);
    outside = std::min(outside, std::hypot(d.x, d.y));
    const double side = (e.x * (c.y - a.y) - e.y * (c.x - a.x)) / norm(e);  // > 0: inner side
    if (side < 0) in = false;
    inside = std::max(inside, -side);
  }
  return in ? inside : outside;
}

inline V3 unYaw(V3 p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * p.x + s * p.y, -s * p.x + c * p.y, p.z};
}

inline std::vector<V3> boxCorners(const Body& b, V3 at) {
  std::vector<V3> out;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  for (int k = 0; k < 8; ++k) {
    const V3 q{k & 1 ? b.half.x : -b.half.x, k & 2 ? b.half.y : -b.half.y,
               k & 4 ? b.half.z : -b.half.z};
    out.push_back(V3{c * q.x - s * q.y, s * q.x + c * q.y, q.z} + at);
  }
  return out;
}

inline std::vector<V3> boxAxes(const Body& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  return {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
}

// Signed distance from c to a yawed box (negative inside).
inline double boxSignedDistance(const Body& b, V3 at, V3 c) {
  const V3 q = unYaw(c - at, b.yaw);
  const V3 d{std::abs(q.x) - b.half.x, std::abs(q.y) - b.half.y, std::abs(q.z) - b.half.z};
  const V3 out{std::max(d.x, 0.0), std::max(d.y, 0.0), std::max(d.z, 0.0)};
  return norm(out) + std::min(std::max({d.x, d.y, d.z}), 0.0);
}

inline double boxSeparation(const Body& a, V3 pa, const Body& b, V3 pb) {
  const std::vector<V3> ca = boxCorners(a, pa), cb = boxCorners(b, pb);
  std::vector<V3> axes = boxAxes(a);
  for (V3 n : boxAxes(b)) axes.push_back(n);
  for (V3 u : boxAxes(a))
    for (V3 w : boxAxes(b)) {
      const V3 n = cross(u, w);
      if (norm(n) > 1e-9) axes.push_back(n * (1 / norm(n)));
    }
  double best = -kInf;
  for (V3 n : axes) best = std::max(best, axisGap(ca, cb, n));
  return best;
}

}  // namespace sampled_detail

/// The separation of body a at pa and body b at pb (see the top of this file).
inline double separation(const Body& a, V3 pa, const Body& b, V3 pb) {
  using namespace sampled_detail;
  if (a.kind == Body::Round && b.kind == Body::Round) {
    V3 d = pa - pb;
    if (a.dimension == 2) d.z = 0;
    return norm(d) - a.radius - b.radius;
  }
  if (a.kind == Body::Round) return separation(b, pb, a, pa);
  if (a.kind == Body::Polygon && b.kind == Body::Round)
    return polygonSignedDistance(placed(a.corners, pa), V3{pb.x, pb.y, 0}) - b.radius;
  if (a.kind == Body::Polygon) return polygonSeparation(placed(a.corners, pa), placed(b.corners, pb));
  if (b.kind == Body::Round) return boxSignedDistance(a, pa, pb) - b.radius;
  return boxSeparation(a, pa, b, pb);
}

}  // namespace mapf::test
