#include <mapf/continuous/point_headway.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

namespace {

Vector3 sub(Vector3 a, Vector3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vector3 along(Vector3 p, Vector3 d, double s) {
  return {p.x + s * d.x, p.y + s * d.y, p.z + s * d.z};
}
double dot(Vector3 a, Vector3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(Vector3 a) { return std::sqrt(dot(a, a)); }
Vector3 cross(Vector3 a, Vector3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// A motion as a piece of space with its times: at fraction s in [0, 1] of from -> to it is
// there at t0 + s (t1 - t0); a point piece (a wait, or a move of no length) is at `from`
// during all of [t0, t1].
struct Piece {
  Vector3 from, dir;  // dir = to - from
  double t0, t1;
  bool point;
  double timeAt(double s) const { return t0 + s * (t1 - t0); }
};

Piece pieceOf(const DiscMotion& m) {
  const Vector3 d = sub(m.to, m.from);
  return Piece{m.from, d, m.t0, m.t1, m.waiting() || norm(d) <= kPointShareTolerance};
}

// The fraction of segment piece p closest to x.
double closestFraction(const Piece& p, Vector3 x) {
  return std::clamp(dot(sub(x, p.from), p.dir) / dot(p.dir, p.dir), 0.0, 1.0);
}

// Gaps over one shared point, a at its times [ta0, ta1] there, b at [tb0, tb1].
HeadwayGaps atOnePoint(double ta0, double ta1, double tb0, double tb1) {
  HeadwayGaps g;
  g.lo = tb0 - ta1;
  g.hi = tb1 - ta0;
  g.firstA = ta0;
  g.firstB = tb0;
  return g;
}

// The closest points of two segment pieces (fractions sa, sb), Ericson's clamped form.
void closestFractions(const Piece& a, const Piece& b, double& sa, double& sb) {
  const Vector3 r = sub(a.from, b.from);
  const double aa = dot(a.dir, a.dir), bb = dot(b.dir, b.dir), ab = dot(a.dir, b.dir);
  const double ar = dot(a.dir, r), br = dot(b.dir, r);
  const double denom = aa * bb - ab * ab;
  sa = denom > 0 ? std::clamp((ab * br - ar * bb) / denom, 0.0, 1.0) : 0.0;
  sb = (ab * sa + br) / bb;
  if (sb < 0) {
    sb = 0;
    sa = std::clamp(-ar / aa, 0.0, 1.0);
  } else if (sb > 1) {
    sb = 1;
    sa = std::clamp((ab - ar) / aa, 0.0, 1.0);
  }
}

// Two segments on one line: the gaps at the two ends of their common stretch (the gap is
// affine along it). Empty when they do not overlap.
HeadwayGaps onOneLine(const Piece& a, const Piece& b) {
  const double len = norm(a.dir);
  const double u0 = dot(sub(b.from, a.from), a.dir) / (len * len);
  const double u1 = dot(sub(along(b.from, b.dir, 1), a.from), a.dir) / (len * len);
  const double slack = kPointShareTolerance / len;
  const double lo = std::max(0.0, std::min(u0, u1)), hi = std::min(1.0, std::max(u0, u1));
  HeadwayGaps g;
  if (lo > hi + slack) return g;
  for (double s : {lo, std::max(lo, hi)}) {
    const double ta = a.timeAt(s);
    const double tb = b.timeAt(closestFraction(b, along(a.from, a.dir, s)));
    g.lo = std::min(g.lo, tb - ta);
    g.hi = std::max(g.hi, tb - ta);
    g.firstA = std::min(g.firstA, ta);
    g.firstB = std::min(g.firstB, tb);
  }
  return g;
}

// Whether segment b lies on segment a's line (both of b's ends within the tolerance of it).
bool collinear(const Piece& a, const Piece& b) {
  const double len = norm(a.dir);
  const auto offLine = [&](Vector3 x) { return norm(cross(a.dir, sub(x, a.from))) / len; };
  return offLine(b.from) <= kPointShareTolerance &&
         offLine(along(b.from, b.dir, 1)) <= kPointShareTolerance;
}

}  // namespace

HeadwayGaps headwayGaps(const DiscMotion& ma, const DiscMotion& mb) {
  const Piece a = pieceOf(ma), b = pieceOf(mb);
  if (a.point && b.point) {
    if (norm(sub(a.from, b.from)) > kPointShareTolerance) return {};
    return atOnePoint(a.t0, a.t1, b.t0, b.t1);
  }
  if (a.point || b.point) {
    const Piece& seg = a.point ? b : a;
    const Piece& pt = a.point ? a : b;
    const double s = closestFraction(seg, pt.from);
    if (norm(sub(along(seg.from, seg.dir, s), pt.from)) > kPointShareTolerance) return {};
    const double t = seg.timeAt(s);
    return a.point ? atOnePoint(a.t0, a.t1, t, t) : atOnePoint(t, t, b.t0, b.t1);
  }
  if (collinear(a, b)) return onOneLine(a, b);
  double sa = 0, sb = 0;
  closestFractions(a, b, sa, sb);
  if (norm(sub(along(a.from, a.dir, sa), along(b.from, b.dir, sb))) > kPointShareTolerance)
    return {};
  const double ta = a.timeAt(sa), tb = b.timeAt(sb);
  return atOnePoint(ta, ta, tb, tb);
}

double passageTime(const DiscMotion& m, Vector3 at) {
  const Piece p = pieceOf(m);
  if (p.point) return norm(sub(p.from, at)) <= kPointShareTolerance ? p.t0 : kInf;
  const double s = closestFraction(p, at);
  return norm(sub(along(p.from, p.dir, s), at)) <= kPointShareTolerance ? p.timeAt(s) : kInf;
}

}  // namespace mapf
