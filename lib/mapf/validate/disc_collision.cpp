#include <mapf/validate/disc_collision.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

namespace {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 vec(const Point& p) { return {p.x, p.y, p.z}; }

// Velocity of a motion; a wait (from == to) has velocity 0, also when t1 is infinite, and
// so has a motion of no duration (it is the instant t0 at `from`).
Vec3 velocity(const MovingDisc& m) {
  const Vec3 d = vec(m.to) - vec(m.from);
  if ((d.x == 0 && d.y == 0 && d.z == 0) || !(m.t1 > m.t0)) return {};
  return d * (1.0 / (m.t1 - m.t0));
}

Vec3 positionAt(const MovingDisc& m, double t) { return vec(m.from) + velocity(m) * (t - m.t0); }

// Relative speed below which two motions count as relatively still (|v|^2 < this).
constexpr double kStillSquared = 1e-20;

}  // namespace

std::optional<OverlapTimes> discCollisionInterval(const MovingDisc& a, const MovingDisc& b,
                                                  double overlapTolerance) {
  const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
  if (!(lo <= hi)) return std::nullopt;
  // Relative position p(s) = p0 + d s for s = t - lo in [0, hi - lo].
  const Vec3 p0 = positionAt(b, lo) - positionAt(a, lo);
  const Vec3 d = velocity(b) - velocity(a);
  const double sumRadii = a.radius + b.radius;
  // Discs collide when |p| < R - tol somewhere; the reported interval is then where |p| < R.
  // (Two points never overlap: their rule is point_headway.hpp's.)
  const double reach = sumRadii - overlapTolerance;
  if (reach <= 0) return std::nullopt;
  const double reach2 = reach * reach;
  const double bound2 = sumRadii * sumRadii;
  const auto inside = [&](double dist2) { return dist2 < reach2; };

  const double a2 = dot(d, d);
  if (a2 < kStillSquared) {  // constant distance over the whole window
    if (!inside(dot(p0, p0))) return std::nullopt;
    return OverlapTimes{lo, hi};
  }
  // |p(s)|^2 = a2 (s - sMin)^2 + dMin2: the closest approach, computed directly from the
  // positions rather than from the expanded quadratic's coefficients (which cancel badly).
  const double sMin = -dot(p0, d) / a2;
  const Vec3 closest = p0 + d * sMin;
  const double dMin2 = dot(closest, closest);
  // The depth test uses the closest approach within the shared window, not that of the
  // infinite lines: two discs whose lines pass deep inside each other outside the window may
  // only graze (or not touch) within it.
  const double width = hi - lo;
  const double sWindow = std::clamp(sMin, 0.0, width);
  const Vec3 closestInWindow = p0 + d * sWindow;
  if (!inside(dot(closestInWindow, closestInWindow))) return std::nullopt;
  const double half = std::sqrt((bound2 - dMin2) / a2);
  const double sEnter = sMin - half, sExit = sMin + half;  // interval of overlap
  if (sExit <= 0 || sEnter >= width) return std::nullopt;
  return OverlapTimes{lo + std::max(sEnter, 0.0), lo + std::min(sExit, width)};
}

namespace {

double pointBoxDistance(double x, double y, const Point& lo, const Point& hi) {
  const double dx = std::max({lo.x - x, 0.0, x - hi.x});
  const double dy = std::max({lo.y - y, 0.0, y - hi.y});
  return std::hypot(dx, dy);
}

double pointSegmentDistance(double x, double y, const Point& p, const Point& q) {
  const double ux = q.x - p.x, uy = q.y - p.y;
  const double len2 = ux * ux + uy * uy;
  double s = len2 > 0 ? ((x - p.x) * ux + (y - p.y) * uy) / len2 : 0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(x - (p.x + s * ux), y - (p.y + s * uy));
}

// Does the closed segment p-q meet the closed box? Clips the parameter range [0, 1] against
// each slab of the box.
bool segmentMeetsBox(const Point& p, const Point& q, const Point& lo, const Point& hi) {
  double s0 = 0, s1 = 1;
  const double start[2] = {p.x, p.y}, delta[2] = {q.x - p.x, q.y - p.y};
  const double low[2] = {lo.x, lo.y}, high[2] = {hi.x, hi.y};
  for (int k = 0; k < 2; ++k) {
    if (delta[k] == 0) {
      if (start[k] < low[k] || start[k] > high[k]) return false;
      continue;
    }
    double e0 = (low[k] - start[k]) / delta[k], e1 = (high[k] - start[k]) / delta[k];
    if (e0 > e1) std::swap(e0, e1);
    s0 = std::max(s0, e0);
    s1 = std::min(s1, e1);
    if (s0 > s1) return false;
  }
  return true;
}

}  // namespace

double segmentBoxDistance(const Point& p, const Point& q, const Point& lo, const Point& hi) {
  if (segmentMeetsBox(p, q, lo, hi)) return 0;
  // Disjoint convex sets in the plane: the distance is attained at a vertex of one of them
  // (an endpoint of the segment or a corner of the box).
  double best = std::min(pointBoxDistance(p.x, p.y, lo, hi), pointBoxDistance(q.x, q.y, lo, hi));
  for (double cx : {lo.x, hi.x})
    for (double cy : {lo.y, hi.y}) best = std::min(best, pointSegmentDistance(cx, cy, p, q));
  return best;
}

}  // namespace mapf
