#include <mapf/continuous/conflicts.hpp>

#include <algorithm>
#include <vector>

#include <mapf/continuous/point_headway.hpp>

namespace mapf {

namespace {
Vector3 pos(const Graph& g, VertexId v) { return {g.position(v).x, g.position(v).y, g.position(v).z}; }

// Whether the boxes swept by the two segments over their common window [T0, T1], grown by
// the agents' reaches, are disjoint: then the agents cannot collide there.
bool farApart(const TimedSegment& sa, const TimedSegment& sb, double T0, double T1,
              const Graph& g, double reach) {
  auto box = [&](const TimedSegment& s, double& xlo, double& xhi, double& ylo, double& yhi) {
    const Point& p = g.position(s.from);
    const Point& q = g.position(s.to);
    double a0 = 0, a1 = 0;  // fractions of the move done at T0 and T1
    if (s.isMove()) {
      const double d = s.t1 - s.t0;
      a0 = (T0 - s.t0) / d;
      a1 = (T1 - s.t0) / d;
    }
    const double x0 = p.x + (q.x - p.x) * a0, x1 = p.x + (q.x - p.x) * a1;
    const double y0 = p.y + (q.y - p.y) * a0, y1 = p.y + (q.y - p.y) * a1;
    xlo = std::min(x0, x1);
    xhi = std::max(x0, x1);
    ylo = std::min(y0, y1);
    yhi = std::max(y0, y1);
  };
  double axl, axh, ayl, ayh, bxl, bxh, byl, byh;
  box(sa, axl, axh, ayl, ayh);
  box(sb, bxl, bxh, byl, byh);
  return axl - bxh > reach || bxl - axh > reach || ayl - byh > reach || byl - ayh > reach;
}

TimedSegment segmentOf(const TimedPath& p, size_t k) {
  if (k + 1 < p.size()) return {p[k].v, p[k + 1].v, p[k].t, p[k + 1].t};
  return {p[k].v, p[k].v, p[k].t, kInf};
}
}  // namespace

DiscMotion segmentMotion(const TimedSegment& s, const Graph& g, double r) {
  if (!s.isMove()) return DiscMotion::wait(pos(g, s.from), s.t0, s.t1, r);
  return DiscMotion{pos(g, s.from), pos(g, s.to), s.t0, s.t1, r};
}

namespace {
// A disc geometry indexed by agent for the radius-based forms.
DiscPairGeometry discsOf(int i, double ri, int j, double rj) {
  std::vector<double> radii(std::max(i, j) + 1, 0);
  radii[i] = ri;
  radii[j] = rj;
  return DiscPairGeometry(std::move(radii));
}
}  // namespace

std::optional<MotionConflict> firstConflict(int i, const TimedPath& pi, double ri, int j,
                                      const TimedPath& pj, double rj, const Graph& g) {
  return firstConflict(i, pi, j, pj, g, discsOf(i, ri, j, rj));
}

ConflictSplit splitConflict(const MotionConflict& c, double ri, double rj, const Graph& g,
                            double precision, double moveWaitBias) {
  return splitConflict(c, g, discsOf(c.i, ri, c.j, rj), precision, moveWaitBias);
}

ConflictSplit fullDelaySplit(const MotionConflict& c, double ri, double rj, const Graph& g) {
  return fullDelaySplit(c, g, discsOf(c.i, ri, c.j, rj));
}

namespace {

// The segments of a path that carry time (zero-length ones, repeated waypoints, do not).
std::vector<TimedSegment> timedSegments(const TimedPath& p) {
  std::vector<TimedSegment> out;
  for (size_t k = 0; k < p.size(); ++k) {
    const TimedSegment s = segmentOf(p, k);
    if (s.t1 > s.t0) out.push_back(s);
  }
  return out;
}

// Whether the boxes of two segments' positions are more than `tolerance` apart.
bool apart(const TimedSegment& sa, const TimedSegment& sb, const Graph& g, double tolerance) {
  const Point &a0 = g.position(sa.from), &a1 = g.position(sa.to);
  const Point &b0 = g.position(sb.from), &b1 = g.position(sb.to);
  const auto gap = [&](double alo, double ahi, double blo, double bhi) {
    return std::max(std::min(alo, ahi) - std::max(blo, bhi),
                    std::min(blo, bhi) - std::max(alo, ahi));
  };
  return gap(a0.x, a1.x, b0.x, b1.x) > tolerance || gap(a0.y, a1.y, b0.y, b1.y) > tolerance ||
         gap(a0.z, a1.z, b0.z, b1.z) > tolerance;
}

// Two points with headway h (point_headway.hpp): segments up to h apart in time can collide,
// so every pair within h is tried; the conflict is the one of the earliest time (the later of
// the two first visits of a shared point). Pairs of two waits are skipped: two points waiting
// at one point less than h apart always come with a move/wait collision of the later arrival
// (its move ends there when its wait starts), or they start there together, which CCBS
// rejects before searching, and a wait/wait conflict has no split.
std::optional<MotionConflict> firstHeadwayConflict(int i, const TimedPath& pi, int j,
                                                   const TimedPath& pj, const Graph& g,
                                                   const PairGeometry& geo, double h) {
  const std::vector<TimedSegment> as = timedSegments(pi), bs = timedSegments(pj);
  std::optional<MotionConflict> best;
  size_t first = 0;  // the segments of pj before it end at least h before sa (and later ones)
  for (const TimedSegment& sa : as) {
    // A conflict's time is no earlier than its segments' starts: none of sa or later is first.
    if (best && sa.t0 >= best->time) break;
    while (first < bs.size() && bs[first].t1 + h <= sa.t0) ++first;
    for (size_t k = first; k < bs.size() && bs[k].t0 < sa.t1 + h; ++k) {
      const TimedSegment& sb = bs[k];
      if (!sa.isMove() && !sb.isMove()) continue;
      if (apart(sa, sb, g, kPointShareTolerance)) continue;
      const TimeInterval c =
          geo.collisionInterval(i, segmentMotion(sa, g, 0), j, segmentMotion(sb, g, 0));
      if (!c.empty() && (!best || c.lo < best->time)) best = MotionConflict{i, j, c.lo, sa, sb};
    }
  }
  return best;
}

}  // namespace

std::optional<MotionConflict> firstConflict(int i, const TimedPath& pi, int j, const TimedPath& pj,
                                      const Graph& g, const PairGeometry& geo) {
  if (pi.empty() || pj.empty()) return std::nullopt;
  if (const double h = geo.headway(i, j); h > 0)
    return firstHeadwayConflict(i, pi, j, pj, g, geo, h);
  // 2D boxes: on 3D graphs the pre-test would need z as well, so it is skipped there.
  const bool pretest = g.dimension() == 2;
  const double reach = geo.reach(i) + geo.reach(j);
  size_t a = 0, b = 0;
  while (true) {
    const TimedSegment sa = segmentOf(pi, a), sb = segmentOf(pj, b);
    const double T0 = std::max(sa.t0, sb.t0), T1 = std::min(sa.t1, sb.t1);
    // Zero-length segments (repeated waypoints) carry no time.
    if (sa.t1 > sa.t0 && sb.t1 > sb.t0 && T0 < T1 &&
        !(pretest && T1 < kInf && farApart(sa, sb, T0, T1, g, reach))) {
      const TimeInterval c =
          geo.collisionInterval(i, segmentMotion(sa, g, 0), j, segmentMotion(sb, g, 0));
      if (!c.empty()) return MotionConflict{i, j, c.lo, sa, sb};
    }
    const bool lastA = a + 1 >= pi.size(), lastB = b + 1 >= pj.size();
    if (lastA && lastB) return std::nullopt;
    // Advance the segment that ends first (both when they end together).
    if (lastB || (!lastA && sa.t1 <= sb.t1)) {
      const bool both = !lastB && sa.t1 == sb.t1;
      ++a;
      if (both) ++b;
    } else {
      ++b;
    }
  }
}

namespace {

AgentConstraint moveConstraint(int agent, const TimedSegment& s, double end) {
  AgentConstraint c;
  c.agent = agent;
  c.isMove = true;
  c.move = {s.from, s.to, s.t0, end};
  return c;
}

// The open interval of times during which mover m on sm overlaps w resting at sw.from. When
// the move ends at that vertex the interval goes on after the arrival: whatever m does next,
// it stays closer than the contact distance R to the vertex for R / speed. A mover started
// x later is there during the interval shifted by x (its later moves are its own, but the
// bound holds for any of them), which is all the branching rule needs.
TimeInterval moverPresence(int m, const TimedSegment& sm, int w, const TimedSegment& sw,
                           const Graph& g, const PairGeometry& geo, bool linger) {
  TimeInterval over = geo.presenceOverlap(m, segmentMotion(sm, g, 0), w, pos(g, sw.from));
  if (!linger || over.empty() || sm.to != sw.from) return over;
  const double length = g.distance(sm.from, sm.to);
  const double R = geo.contactDistance(m, w);
  if (R > 0 && length > 0) over.hi = sm.t1 + R * (sm.t1 - sm.t0) / length;
  return over;
}

// Mover m (segment sm, radius rm) against waiter w resting at sw.from during [sw.t0, sw.t1].
bool splitMoveWait(int m, const TimedSegment& sm, int w, const TimedSegment& sw, const Graph& g,
                   const PairGeometry& geo, double bias, bool targetSplits, bool linger,
                   AgentConstraint& cm, AgentConstraint& cw, bool& target) {
  const TimeInterval over = moverPresence(m, sm, w, sw, g, geo, linger);
  if (over.empty()) return false;
  const double lower = std::max(over.lo, sw.t0), upper = std::min(over.hi, sw.t1);
  if (!(lower < upper)) return false;
  if (targetSplits && sw.t1 == kInf) {
    // Target split (see conflicts.hpp); T close to d makes j's child as strong as possible.
    const double T = lower + 0.99 * (upper - lower);
    if (!(T > sw.t0 && T < over.hi)) return false;
    cm = moveConstraint(m, sm, kInf);
    cw.agent = w;
    cw.isMove = false;
    cw.isTarget = true;
    cw.finalArrivalFrom = T;
    target = true;
    return true;
  }
  double tau = lower + bias * (upper - lower), delay = tau - over.lo, vacateFrom = tau;
  if (upper - lower <= kSliverTime) {
    if (lower > over.lo) {
      tau = vacateFrom = lower;  // the waiter arrived inside the window: split at its arrival
      delay = tau - over.lo;
    } else {
      // A sliver at the start of the mover's window (the limit of repeated halving): the
      // mover waits until the waiter has left, the waiter vacates the whole window.
      delay = std::max(upper - over.lo, kSliverTime);
      vacateFrom = over.lo;
    }
  }
  cm = moveConstraint(m, sm, sm.t0 + delay);
  cw.agent = w;
  cw.isMove = false;
  cw.vertex = {sw.from, vacateFrom, over.hi};
  return cm.move.t2 > cm.move.t1 && vacateFrom < over.hi;
}

// The full-delay form of the move/wait split (see conflicts.hpp); it uses the move's own
// overlap, not moverPresence's longer one.
bool fullDelayMoveWait(int m, const TimedSegment& sm, int w, const TimedSegment& sw,
                       const Graph& g, const PairGeometry& geo, AgentConstraint& cm,
                       AgentConstraint& cw) {
  if (sw.t1 == kInf) return false;  // the waiter never leaves: no full delay
  const TimeInterval over = geo.presenceOverlap(m, segmentMotion(sm, g, 0), w, pos(g, sw.from));
  if (over.empty()) return false;
  const double lower = std::max(over.lo, sw.t0), upper = std::min(over.hi, sw.t1);
  if (!(upper - lower > kSliverTime)) return false;
  cm = moveConstraint(m, sm, sm.t0 + (upper - over.lo));
  cw.agent = w;
  cw.isMove = false;
  cw.vertex = {sw.from, upper - kSliverTime, over.hi};
  return cm.move.t2 > cm.move.t1 && cw.vertex.t1 < cw.vertex.t2;
}

}  // namespace

ConflictSplit swapSplit(const MotionConflict& c, const TimedPath& pi, const TimedPath& pj,
                        const Graph& g, const PairGeometry& geo) {
  ConflictSplit out;
  const bool mi = c.si.isMove(), mj = c.sj.isMove();
  if (mi == mj) return out;
  const int m = mi ? c.i : c.j, w = mi ? c.j : c.i;
  const TimedSegment& sm = mi ? c.si : c.sj;
  const TimedSegment& sw = mi ? c.sj : c.si;
  if (sw.t1 == kInf || sw.from != sm.to) return out;
  // The waiter's departure: the segment that starts when its wait ends.
  const TimedPath& pw = mi ? pj : pi;
  TimedSegment back;
  for (size_t k = 0; k + 1 < pw.size(); ++k)
    if (pw[k].t == sw.t1 && pw[k].v == sw.from && pw[k + 1].v != sw.from) {
      back = segmentOf(pw, k);
      break;
    }
  if (back.to != sm.from) return out;
  const double R = geo.contactDistance(m, w);
  const double L = g.distance(sm.from, sm.to);
  if (!(R > 0) || !(L > 0)) return out;
  const double X0 = sm.t0, Dm = sm.t1 - sm.t0, Y0 = back.t0, Dw = back.t1 - back.t0;
  const double mEnd = X0 + Dm + R * Dm / L;  // w starting before this collides with m
  const double wEnd = Y0 + Dw + R * Dw / L;  // m starting before this collides with w
  if (!(Y0 < mEnd && X0 < wEnd)) return out;  // the current starts are not in the band
  AgentConstraint& cm = mi ? out.ci : out.cj;
  AgentConstraint& cw = mi ? out.cj : out.ci;
  cm = moveConstraint(m, sm, wEnd);
  cw = moveConstraint(w, back, mEnd);
  out.swap = true;
  out.ok = true;
  return out;
}

ConflictSplit fullDelaySplit(const MotionConflict& c, const Graph& g, const PairGeometry& geo) {
  ConflictSplit out;
  const bool mi = c.si.isMove(), mj = c.sj.isMove();
  if (mi && !mj)
    out.ok = fullDelayMoveWait(c.i, c.si, c.j, c.sj, g, geo, out.ci, out.cj);
  else if (mj && !mi)
    out.ok = fullDelayMoveWait(c.j, c.sj, c.i, c.si, g, geo, out.cj, out.ci);
  return out;
}

bool respects(const TimedPath& p, const VertexConstraint& x) {
  for (size_t k = 0; k < p.size(); ++k) {
    if (p[k].v != x.v) continue;
    // Present at v from p[k].t until the next waypoint if that one is at v too (a wait),
    // forever after the last waypoint, else only at the instant p[k].t.
    const double from = p[k].t;
    const double until = k + 1 == p.size() ? kInf : p[k + 1].v == x.v ? p[k + 1].t : p[k].t;
    if (from < x.t2 && until > x.t1) return false;
  }
  return true;
}

ConflictSplit splitConflict(const MotionConflict& c, const Graph& g, const PairGeometry& geo,
                            double precision, double moveWaitBias, bool targetSplits,
                            bool linger) {
  const double bias = moveWaitBias > 0 && moveWaitBias < 1 ? moveWaitBias : 0.5;
  ConflictSplit out;
  const bool mi = c.si.isMove(), mj = c.sj.isMove();
  if (mi && mj) {
    const DiscMotion a = segmentMotion(c.si, g, 0), b = segmentMotion(c.sj, g, 0);
    out.ci = moveConstraint(c.i, c.si, geo.unsafeIntervalEnd(c.i, a, c.j, b, precision));
    out.cj = moveConstraint(c.j, c.sj, geo.unsafeIntervalEnd(c.j, b, c.i, a, precision));
    out.ok = out.ci.move.t2 > out.ci.move.t1 && out.cj.move.t2 > out.cj.move.t1;
  } else if (mi) {
    out.ok = splitMoveWait(c.i, c.si, c.j, c.sj, g, geo, bias, targetSplits, linger, out.ci,
                           out.cj, out.target);
  } else if (mj) {
    out.ok = splitMoveWait(c.j, c.sj, c.i, c.si, g, geo, bias, targetSplits, linger, out.cj,
                           out.ci, out.target);
  }
  return out;
}

}  // namespace mapf
