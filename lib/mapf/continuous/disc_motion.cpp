#include <mapf/continuous/disc_motion.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

namespace {
Vector3 sub(Vector3 a, Vector3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vector3 add(Vector3 a, Vector3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vector3 scale(Vector3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vector3 a, Vector3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Restricts [x0, x1] to the x with c x <= d.
void clipLinear(double c, double d, double& x0, double& x1) {
  if (c > 0) {
    x1 = std::min(x1, d / c);
  } else if (c < 0) {
    x0 = std::max(x0, d / c);
  } else if (d < 0) {
    x1 = -kInf;
  }
}

DiscMotion shifted(const DiscMotion& m, double dt) {
  DiscMotion s = m;
  s.t0 += dt;
  s.t1 += dt;
  return s;
}
}  // namespace

Vector3 DiscMotion::velocity() const {
  if (waiting() || !(t1 > t0)) return {0, 0, 0};
  const double d = t1 - t0;
  return {(to.x - from.x) / d, (to.y - from.y) / d, (to.z - from.z) / d};
}

Vector3 DiscMotion::positionAt(double t) const {
  if (waiting()) return from;
  const Vector3 v = velocity();
  return {from.x + v.x * (t - t0), from.y + v.y * (t - t0), from.z + v.z * (t - t0)};
}

TimeInterval quadraticBelow(Vector3 p0, Vector3 v, double R, double lo, double hi) {
  TimeInterval none;
  if (!(R > 0) || !(lo < hi)) return none;
  // |p0 + v t|^2 - R^2 = qa t^2 + qb t + qc
  const double qa = dot(v, v), qb = 2 * dot(p0, v), qc = dot(p0, p0) - R * R;
  if (qa == 0) return qc < 0 ? TimeInterval{lo, hi} : none;
  const double disc = qb * qb - 4 * qa * qc;
  if (!(disc > 0)) return none;  // at most tangent: touching is not a collision
  // Numerically stable roots (no cancellation between -qb and sqrt(disc)).
  const double sq = std::sqrt(disc);
  const double q = qb >= 0 ? -0.5 * (qb + sq) : -0.5 * (qb - sq);
  double r1 = q / qa, r2 = q != 0 ? qc / q : -r1;
  if (r1 > r2) std::swap(r1, r2);
  TimeInterval out{std::max(lo, r1), std::min(hi, r2)};
  return out.empty() ? none : out;
}

TimeInterval collisionInterval(const DiscMotion& a, const DiscMotion& b) {
  const double T0 = std::max(a.t0, b.t0), T1 = std::min(a.t1, b.t1);
  if (!(T0 < T1)) return {};
  // Move vs wait: through the mover's overlap with the resting disc, so that conflict
  // detection and the CCBS move/wait split see the very same numbers.
  if (a.waiting() != b.waiting()) {
    const DiscMotion& m = a.waiting() ? b : a;
    const DiscMotion& w = a.waiting() ? a : b;
    const TimeInterval p = presenceOverlap(m, w.from, w.radius);
    const TimeInterval c{std::max(p.lo, w.t0), std::min(p.hi, w.t1)};
    return p.empty() || c.empty() ? TimeInterval{} : c;
  }
  // Relative motion measured from T0 (keeps the quadratic's coefficients well scaled).
  const Vector3 p0 = sub(a.positionAt(T0), b.positionAt(T0));
  const Vector3 v = sub(a.velocity(), b.velocity());
  const double R = a.radius + b.radius - kOverlapTolerance;
  TimeInterval rel = quadraticBelow(p0, v, R, 0, T1 - T0);
  if (rel.empty()) return {};
  return {T0 + rel.lo, T0 + rel.hi};
}

TimeInterval presenceOverlap(const DiscMotion& a, Vector3 at, double radius) {
  const Vector3 p0 = sub(a.from, at);
  const double R = a.radius + radius - kOverlapTolerance;
  TimeInterval rel = quadraticBelow(p0, a.velocity(), R, 0, a.t1 - a.t0);
  if (rel.empty()) return {};
  return {a.t0 + rel.lo, a.t0 + rel.hi};
}

TimeInterval unsafeStartsVsWait(const DiscMotion& a, Vector3 at, double radius, double w0,
                                double w1) {
  // Overlap times relative to the start of the move, then shift: a move started at s
  // overlaps the resting disc during (s + c, s + d), which meets (w0, w1) iff
  // s in (w0 - d, w1 - c).
  const TimeInterval rel = presenceOverlap(shifted(a, -a.t0), at, radius);
  if (rel.empty() || !(w0 < w1)) return {};
  return {w0 - rel.hi, w1 - rel.lo};
}

TimeInterval unsafeStarts(const DiscMotion& a, const DiscMotion& b) {
  if (b.waiting()) return unsafeStartsVsWait(a, b.from, b.radius, b.t0, b.t1);
  const double dA = a.t1 - a.t0, dB = b.t1 - b.t0;
  if (!(dA > 0) || !(dB > 0) || !(dB < kInf)) return {};
  const double R = a.radius + b.radius - kOverlapTolerance;
  const Vector3 vA = a.velocity(), D = sub(a.from, b.from), w = sub(vA, b.velocity());
  const double ww = dot(w, w);
  double xlo = kInf, xhi = -kInf;
  // tau = c0 + c1 x for x in [x0, x1]: the relative position is (D + w c0) + (w c1 - vA) x.
  auto cover = [&](double c0, double c1, double x0, double x1) {
    const TimeInterval iv = quadraticBelow(add(D, scale(w, c0)), sub(scale(w, c1), vA), R, x0, x1);
    if (iv.empty()) return;
    xlo = std::min(xlo, iv.lo);
    xhi = std::max(xhi, iv.hi);
  };
  const double cuts[4] = {-dA, std::min(0.0, dB - dA), std::max(0.0, dB - dA), dB};
  for (int p = 0; p < 3; ++p) {
    const double x0 = cuts[p], x1 = cuts[p + 1];
    if (!(x0 < x1)) continue;
    const double mid = 0.5 * (x0 + x1);
    // tau's range on this piece: [l0 + l1 x, h0 + h1 x].
    const double l0 = 0, l1 = mid < 0 ? 0 : 1;
    const double h0 = mid < dB - dA ? dA : dB, h1 = mid < dB - dA ? 1 : 0;
    cover(l0, l1, x0, x1);
    cover(h0, h1, x0, x1);
    if (!(ww > 0)) continue;  // same velocities: the distance does not depend on tau
    // The minimiser tau*(x) = c0 + c1 x, where it lies within the range.
    const double c0 = -dot(D, w) / ww, c1 = dot(vA, w) / ww;
    double y0 = x0, y1 = x1;
    clipLinear(l1 - c1, c0 - l0, y0, y1);
    clipLinear(c1 - h1, h0 - c0, y0, y1);
    if (y0 < y1) cover(c0, c1, y0, y1);
  }
  if (!(xlo < xhi)) return {};
  return {b.t0 + xlo, b.t0 + xhi};
}

double unsafeIntervalEnd(const DiscMotion& a, const DiscMotion& b, double precision) {
  auto collidesAt = [&](double dx) { return collide(shifted(a, dx), b); };
  if (!collidesAt(0)) return a.t0;
  if (b.waiting()) {  // closed form
    const TimeInterval s = unsafeStartsVsWait(a, b.from, b.radius, b.t0, b.t1);
    return s.empty() ? a.t0 : std::max(a.t0, s.hi);
  }
  // Bisection on the absolute start time: `lo` always collides, `hi` never does (A started
  // at or after B's end shares no open time window with B). By convexity every start in
  // [a.t0, lo] collides; with precision 0 the loop ends when lo and hi are adjacent doubles,
  // so [a.t0, hi) holds colliding starts only and a start at hi is collision-free.
  double lo = a.t0, hi = std::max(b.t1, a.t0);
  while (hi - lo > precision) {
    const double mid = lo + 0.5 * (hi - lo);
    if (mid <= lo || mid >= hi) break;
    (collidesAt(mid - a.t0) ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace mapf
