#include <mapf/validate/point_headway.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

namespace {

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 v3(const Point& p) { return {p.x, p.y, p.z}; }
V3 minus(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 plus(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 times(const V3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double inner(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(const V3& a) { return std::sqrt(inner(a, a)); }

// A motion: at `from` during [t0, t1] when it does not move, else from `from` at t0 to `to`
// at t1 at constant speed.
struct Track {
  V3 from, to;
  double t0, t1;
  bool still;
};

Track trackOf(const MovingDisc& m, double tol) {
  Track k{v3(m.from), v3(m.to), m.t0, m.t1, false};
  k.still = !(m.t1 > m.t0) || length(minus(k.to, k.from)) <= tol;
  return k;
}

// The time at which a moving track is at x (x on it): by the distance travelled.
double timeAt(const Track& k, const V3& x) {
  const double total = length(minus(k.to, k.from));
  const double s = std::clamp(length(minus(x, k.from)) / total, 0.0, 1.0);
  return k.t0 + s * (k.t1 - k.t0);
}

// The point of segment from-to nearest to x.
V3 nearestOn(const Track& k, const V3& x) {
  const V3 d = minus(k.to, k.from);
  const double s = std::clamp(inner(minus(x, k.from), d) / inner(d, d), 0.0, 1.0);
  return plus(k.from, times(d, s));
}

// Times [p0, p1] of one agent and [q0, q1] of the other at one point: the smallest gap, and
// where it is (the overlap of the two, or the end of the earlier and the start of the later).
HeadwayHit gapOfSpans(double p0, double p1, double q0, double q1) {
  HeadwayHit h;
  const double lo = std::max(p0, q0), hi = std::min(p1, q1);
  if (lo <= hi) {
    h.gap = 0;
    h.first = lo;
    h.second = hi;
  } else {
    h.gap = lo - hi;
    h.first = hi;
    h.second = lo;
  }
  return h;
}

void keepSmaller(std::optional<HeadwayHit>& best, const HeadwayHit& h) {
  if (!best || h.gap < best->gap) best = h;
}

// Two moving tracks on one line: the gap tB - tA is affine along their common stretch; it is
// smallest at an end of the stretch, or zero where it changes sign.
std::optional<HeadwayHit> alongOneLine(const Track& a, const Track& b, double tol) {
  const V3 da = minus(a.to, a.from);
  const double la = length(da);
  const V3 u = times(da, 1 / la);
  const double b0 = inner(minus(b.from, a.from), u), b1 = inner(minus(b.to, a.from), u);
  const double lo = std::max(0.0, std::min(b0, b1)), hi = std::min(la, std::max(b0, b1));
  if (lo > hi + tol) return std::nullopt;
  const auto gapAt = [&](double x, double& ta, double& tb) {
    ta = a.t0 + (x / la) * (a.t1 - a.t0);
    tb = b.t0 + ((x - b0) / (b1 - b0)) * (b.t1 - b.t0);
    return tb - ta;
  };
  double ta0, tb0, ta1, tb1;
  const double g0 = gapAt(lo, ta0, tb0), g1 = gapAt(std::max(lo, hi), ta1, tb1);
  HeadwayHit h;
  if ((g0 <= 0 && g1 >= 0) || (g0 >= 0 && g1 <= 0)) {
    const double f = g0 == g1 ? 0 : g0 / (g0 - g1);
    h.gap = 0;
    h.first = h.second = ta0 + f * (ta1 - ta0);
  } else {
    const bool start = std::fabs(g0) <= std::fabs(g1);
    h.gap = std::fabs(start ? g0 : g1);
    h.first = std::min(start ? ta0 : ta1, start ? tb0 : tb1);
    h.second = std::max(start ? ta0 : ta1, start ? tb0 : tb1);
  }
  return h;
}

// Whether x lies within tol of the (infinite) line of track k.
bool onLineOf(const Track& k, const V3& x, double tol) {
  const V3 d = minus(k.to, k.from);
  const V3 foot = plus(k.from, times(d, inner(minus(x, k.from), d) / inner(d, d)));
  return length(minus(x, foot)) <= tol;
}

// Two moving tracks on different lines: they share at most one point, the crossing of the
// lines if it lies on both segments, or an end of one lying on the other.
std::optional<HeadwayHit> crossing(const Track& a, const Track& b, double tol) {
  std::optional<HeadwayHit> best;
  const auto at = [&](const V3& x) {
    const double ta = timeAt(a, x), tb = timeAt(b, x);
    keepSmaller(best, HeadwayHit{std::fabs(ta - tb), std::min(ta, tb), std::max(ta, tb)});
  };
  for (const V3& e : {a.from, a.to})
    if (length(minus(nearestOn(b, e), e)) <= tol) at(e);
  for (const V3& e : {b.from, b.to})
    if (length(minus(nearestOn(a, e), e)) <= tol) at(e);
  // The lines' closest points: p = a.from + s da, q = b.from + w db with p - q orthogonal to
  // both directions (a 2 x 2 linear system).
  const V3 da = minus(a.to, a.from), db = minus(b.to, b.from), r = minus(a.from, b.from);
  const double m11 = inner(da, da), m12 = -inner(da, db), m22 = inner(db, db);
  const double det = m11 * m22 - m12 * m12;
  if (det > 0) {
    const double c1 = -inner(da, r), c2 = inner(db, r);
    const double s = (c1 * m22 - m12 * c2) / det, w = (m11 * c2 - m12 * c1) / det;
    if (s >= 0 && s <= 1 && w >= 0 && w <= 1) {
      const V3 p = plus(a.from, times(da, s)), q = plus(b.from, times(db, w));
      if (length(minus(p, q)) <= tol) at(p);
    }
  }
  return best;
}

const char* kindOf(const Track& a, const Track& b) {
  if (!a.still && !b.still) return "edge-edge";
  if (!a.still || !b.still) return "edge-vertex";
  return "vertex-vertex";
}

}  // namespace

std::optional<HeadwayHit> closestPassage(const MovingDisc& ma, const MovingDisc& mb,
                                         double tol) {
  const Track a = trackOf(ma, tol), b = trackOf(mb, tol);
  if (a.still && b.still) {
    if (length(minus(a.from, b.from)) > tol) return std::nullopt;
    return gapOfSpans(a.t0, a.t1, b.t0, b.t1);
  }
  if (a.still || b.still) {
    const Track& still = a.still ? a : b;
    const Track& moving = a.still ? b : a;
    if (length(minus(nearestOn(moving, still.from), still.from)) > tol) return std::nullopt;
    const double t = timeAt(moving, nearestOn(moving, still.from));
    return gapOfSpans(still.t0, still.t1, t, t);
  }
  const bool oneLine = onLineOf(a, b.from, tol) && onLineOf(a, b.to, tol) &&
                       onLineOf(b, a.from, tol) && onLineOf(b, a.to, tol);
  return oneLine ? alongOneLine(a, b, tol) : crossing(a, b, tol);
}

void sweepPointPair(int i, const sweep::Trajectory<MovingDisc>& a, int j,
                    const sweep::Trajectory<MovingDisc>& b, double headway,
                    double headwayTolerance, double tol, std::vector<CollisionReport>& out) {
  if (!a.box.meets(b.box)) return;
  struct Found {
    HeadwayHit hit;
    const char* kind;
  };
  std::vector<Found> found;
  size_t start = 0;  // b's segments before it end at least `headway` before a's current one
  for (const auto& sa : a.segments) {
    while (start < b.segments.size() && b.segments[start].motion.t1 + headway <= sa.motion.t0)
      ++start;
    for (size_t k = start;
         k < b.segments.size() && b.segments[k].motion.t0 < sa.motion.t1 + headway; ++k) {
      const auto& sb = b.segments[k];
      if (!sa.box.meets(sb.box)) continue;
      const std::optional<HeadwayHit> hit = closestPassage(sa.motion, sb.motion, tol);
      if (hit && hit->gap < headway - headwayTolerance)
        found.push_back({*hit, kindOf(trackOf(sa.motion, tol), trackOf(sb.motion, tol))});
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Found& x, const Found& y) { return x.hit.first < y.hit.first; });
  std::optional<CollisionReport> open;
  for (const Found& f : found) {
    if (open && f.hit.first <= open->tExit + sweep::kMergeGap) {
      open->tExit = std::max(open->tExit, f.hit.second);
      continue;
    }
    if (open) out.push_back(*open);
    open = CollisionReport{f.kind, {i, j}, f.hit.first, f.hit.second};
  }
  if (open) out.push_back(*open);
}

}  // namespace mapf
