#include <mapf/geometry/conflict_kinds.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mapf::geometry {

const char* conflictKindName(ConflictKind kind) {
  switch (kind) {
    case ConflictKind::VertexVertex: return "vertex-vertex";
    case ConflictKind::EdgeVertex: return "edge-vertex";
    case ConflictKind::EdgeEdge: return "edge-edge";
  }
  return "?";
}

ConflictKind conflictKind(const Motion& a, const Motion& b) {
  const int moving = (a.isWait() ? 0 : 1) + (b.isWait() ? 0 : 1);
  return moving == 0 ? ConflictKind::VertexVertex
                     : moving == 1 ? ConflictKind::EdgeVertex : ConflictKind::EdgeEdge;
}

std::optional<Conflict> findConflict(const ShapePair& pair, const Motion& a, const Motion& b) {
  const auto t = pair.overlapInterval(a, b);
  if (!t) return std::nullopt;
  return Conflict{conflictKind(a, b), *t};
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// J: the tau' for which the line r = c - tau' vB + sigma u (sigma free, u = vA - vB) meets the
// region, found by projecting the region along u. `depth` is the overlap tolerance: the
// projection's support shrinks by it (a superset of the exact J of the deep region, which is
// all the caller needs; see unsafeStartTimes).
std::optional<Interval> tangencyRange(const ConvexRegion& region, double depth, const Vec3& c,
                                      const Vec3& vB, const Vec3& u) {
  if (u.squaredNorm() == 0) return region.shrunk(depth).lineInside(c, -vB, -kInf, kInf);
  if (region.dimension() == 2) {  // one normal n to u: n . r must lie between the supports
    const Vec3 n = Vec3(-u.y(), u.x(), 0).normalized();
    double hi = -kInf, lo = kInf;
    for (const Vec3& k : region.vertices()) {
      hi = std::max(hi, n.dot(k));
      lo = std::min(lo, n.dot(k));
    }
    hi += region.radius() - depth;
    lo -= region.radius() - depth;
    if (!(lo < hi)) return std::nullopt;
    const double f0 = n.dot(c), slope = -n.dot(vB);  // n . r = f0 + slope tau'
    if (slope == 0) {
      if (f0 > lo && f0 < hi) return Interval{-kInf, kInf};
      return std::nullopt;
    }
    double a = (lo - f0) / slope, b = (hi - f0) / slope;
    if (a > b) std::swap(a, b);
    return Interval{a, b};
  }
  // 3D: project on the plane orthogonal to u and solve there in 2D.
  const Vec3 axis = u.normalized();
  const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const auto project = [&](const Vec3& v) { return Vec3(v.dot(e1), v.dot(e2), 0); };
  std::vector<Vec3> shadow;
  shadow.reserve(region.vertices().size());
  for (const Vec3& k : region.vertices()) shadow.push_back(project(k));
  const ConvexRegion flat(2, shadow, region.radius());
  return flat.shrunk(depth).lineInside(project(c), -project(vB), -kInf, kInf);
}

void widen(const std::optional<Interval>& iv, double scale, double shift, double& lo,
           double& hi) {
  if (!iv) return;
  const double x = shift + scale * iv->enter, y = shift + scale * iv->exit;
  lo = std::min({lo, x, y});
  hi = std::max({hi, x, y});
}

// The projection on tau' of {(s, w) in [0, dA] x [0, dB] : c + s vA - w vB in `region`}, where
// `region` is `exact` shrunk by `depth` (see the header for the method).
std::optional<Interval> startOffsets(const ConvexRegion& exact, const ConvexRegion& region,
                                     double depth, const Vec3& c, const Vec3& vA, double dA,
                                     const Vec3& vB, double dB) {
  if (!region.hasInterior()) return std::nullopt;
  if (!std::isfinite(dB)) {  // b waits forever (vB = 0): C = S x [0, inf), S a's colliding s
    const auto S = region.lineInside(c, vA, 0, dA);
    if (!S) return std::nullopt;
    return Interval{-S->exit, kInf};
  }
  // Rectangle edges.
  double lo = kInf, hi = -kInf;
  widen(region.lineInside(c, -vB, 0, dB), 1, 0, lo, hi);             // s = 0
  widen(region.lineInside(c + dA * vA, -vB, 0, dB), 1, -dA, lo, hi);  // s = dA
  widen(region.lineInside(c, vA, 0, dA), -1, 0, lo, hi);              // w = 0
  widen(region.lineInside(c - dB * vB, vA, 0, dA), -1, dB, lo, hi);  // w = dB

  auto J = tangencyRange(exact, depth, c, vB, vA - vB);
  if (!J) return std::nullopt;
  J->enter = std::max(J->enter, -dA);  // tau' = w - s lies in [-dA, dB]
  J->exit = std::min(J->exit, dB);
  // Does a's move started at offset tau' meet the region? (Relative position at a's start
  // time t0b + tau', clipped to the common window.)
  const auto meets = [&](double tau) {
    const double w0 = std::max(0.0, tau), w1 = std::min(dB, tau + dA);  // b's clock
    if (!(w0 <= w1)) return false;
    const Vec3 r0 = c + (w0 - tau) * vA - w0 * vB;
    if (w0 == w1) return region.contains(r0);
    return region.lineInside(r0, vA - vB, 0, w1 - w0).has_value();
  };
  if (!(lo < hi)) {  // no edge meets the region: C, if not empty, is inside the rectangle: C = J
    if (!(J->enter < J->exit) || !std::isfinite(J->enter) || !std::isfinite(J->exit)) return std::nullopt;
    if (!meets((J->enter + J->exit) / 2)) return std::nullopt;
    return *J;
  }
  if (std::isfinite(J->enter) && J->enter < lo && meets((J->enter + lo) / 2)) lo = J->enter;
  if (std::isfinite(J->exit) && J->exit > hi && meets((J->exit + hi) / 2)) hi = J->exit;
  return Interval{lo, hi};
}

}  // namespace

std::optional<Interval> unsafeStartTimes(const ShapePair& pair, const Point& from, const Point& to,
                                         double duration, const Motion& b) {
  if (!(duration > 0)) throw std::invalid_argument("unsafeStartTimes: duration must be > 0");
  const double dA = duration, dB = b.t1 - b.t0;
  const Vec3 vA = (toVec(to) - toVec(from)) / dA;
  const Vec3 vB = b.velocity();
  const Vec3 c = toVec(from) - toVec(b.from);
  // A collision needs depth > tolerance somewhere; the interval reported is then the exact
  // one of positive depth (as for overlapInterval).
  if (!startOffsets(pair.overlapRegion(), pair.collisionRegion(), pair.overlapTolerance(), c, vA,
                    dA, vB, dB))
    return std::nullopt;
  const auto offsets = startOffsets(pair.overlapRegion(), pair.overlapRegion(), 0, c, vA, dA, vB, dB);
  if (!offsets) return std::nullopt;
  return Interval{b.t0 + offsets->enter, b.t0 + offsets->exit};
}

bool sweptVolumesIntersect(const ShapePair& pair, const Point& pa, const Point& qa,
                           const Point& pb, const Point& qb) {
  const ConvexRegion& deep = pair.collisionRegion();
  const Vec3 c = toVec(pa) - toVec(pb), ea = toVec(qa) - toVec(pa), eb = toVec(qb) - toVec(pb);
  // Cheap reject: the relative positions c + alpha ea - beta eb lie in a ball around the
  // parallelogram's centre.
  const Vec3 centre = c + (ea - eb) / 2;
  if (centre.norm() >= deep.boundingRadius() + (ea.norm() + eb.norm()) / 2) return false;
  if (eb.squaredNorm() == 0) return deep.lineInside(c, ea, 0, 1).has_value();
  if (ea.squaredNorm() == 0) return deep.lineInside(c, -eb, 0, 1).has_value();
  return startOffsets(pair.overlapRegion(), deep, pair.overlapTolerance(), c, ea, 1, eb, 1)
      .has_value();
}

}  // namespace mapf::geometry
