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
  double radius = 0;        // Round: a disc (2D) or sphere (3D); 0: a point
  std::vector<V3> corners;  // Polygon: counter-clockwise, relative to the reference point
  V3 half;                  // Box: half extents along its own axes
  double yaw = 0;           // Box: turn about z
  std::string spec;         // the Agent::shape text ("" for an unshaped disc or point)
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
  for (const auto& [x, y] :
       {std::pair{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}})
    b.corners.push_back({c * x - s * y, s * x + c * y, 0});
  b.spec =
      "box:" + shapeNumber(w) + "x" + shapeNumber(h) + (yaw != 0 ? "@" + shapeNumber(yaw) : "");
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

namespace sampled_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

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

}  // namespace sampled_detail

/// The separation of body a at pa and body b at pb (see the top of this file), for many
/// placements of one pair: the axes and the bodies' projections on them are found once.
class PairSeparation {
 public:
  PairSeparation(const Body& a, const Body& b) : a_(a), b_(b) {
    using namespace sampled_detail;
    if (a.kind == Body::Round && b.kind == Body::Round) return;
    if (a.kind == Body::Round || b.kind == Body::Round) {
      const Body& solid = a.kind == Body::Round ? b : a;
      if (solid.kind == Body::Polygon) corners_ = solid.corners;
      return;
    }
    std::vector<V3> ca, cb, axes;
    if (a.kind == Body::Polygon) {
      ca = a.corners, cb = b.corners;
      for (const auto* poly : {&ca, &cb})
        for (size_t i = 0; i < poly->size(); ++i) {
          const V3 e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
          axes.push_back(V3{e.y, -e.x, 0} * (1 / norm(e)));
        }
    } else {
      ca = boxCorners(a, {}), cb = boxCorners(b, {});
      axes = boxAxes(a);
      for (V3 n : boxAxes(b)) axes.push_back(n);
      for (V3 u : boxAxes(a))
        for (V3 w : boxAxes(b)) {
          const V3 n = cross(u, w);
          if (norm(n) > 1e-9) axes.push_back(n * (1 / norm(n)));
        }
    }
    for (V3 n : axes) {
      Axis x{n, kInf, -kInf, kInf, -kInf};
      for (V3 p : ca) x.a0 = std::min(x.a0, dot(p, n)), x.a1 = std::max(x.a1, dot(p, n));
      for (V3 p : cb) x.b0 = std::min(x.b0, dot(p, n)), x.b1 = std::max(x.b1, dot(p, n));
      axes_.push_back(x);
    }
  }

  double operator()(V3 pa, V3 pb) const {
    using namespace sampled_detail;
    if (a_.kind == Body::Round && b_.kind == Body::Round) {
      V3 d = pa - pb;
      if (a_.dimension == 2) d.z = 0;
      return norm(d) - a_.radius - b_.radius;
    }
    if (a_.kind == Body::Round || b_.kind == Body::Round) {
      const bool aRound = a_.kind == Body::Round;
      const Body& solid = aRound ? b_ : a_;
      const double r = aRound ? a_.radius : b_.radius;
      const V3 centre = (aRound ? pa : pb) - (aRound ? pb : pa);  // relative to the solid
      if (solid.kind == Body::Polygon)
        return polygonSignedDistance(corners_, V3{centre.x, centre.y, 0}) - r;
      return boxSignedDistance(solid, {}, centre) - r;
    }
    // Separating axes: the gap of the projections, shifted by the placements.
    double best = -kInf;
    for (const Axis& x : axes_) {
      const double sa = dot(pa, x.n), sb = dot(pb, x.n);
      best = std::max(best, std::max(x.b0 + sb - (x.a1 + sa), x.a0 + sa - (x.b1 + sb)));
    }
    return best;
  }

 private:
  struct Axis {
    V3 n;
    double a0, a1, b0, b1;  // the bodies' projections at the origin
  };
  Body a_, b_;
  std::vector<V3> corners_;  // the polygon against a round body
  std::vector<Axis> axes_;
};

/// One placement of a pair (see PairSeparation).
inline double separation(const Body& a, V3 pa, const Body& b, V3 pb) {
  return PairSeparation(a, b)(pa, pb);
}

}  // namespace mapf::test
