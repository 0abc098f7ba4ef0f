#pragma once
// The broad phase of both continuous validators, shared: the validator of discs and points
// (continuous_validator.cpp) and the validator of shapes (geometry/shaped_validation.cpp)
// differ only in the motion they store per segment and in the narrow phase.
//
// Each agent's trajectory is cut into segments of positive duration (one per pair of
// consecutive waypoints; under stay-at-target a wait at the last vertex until +infinity, under
// disappear-at-target a lone waypoint is present at its instant only), each with the
// axis-aligned box of the body swept along it, grouped in runs of kChunkSize consecutive
// segments with the box of the run. Two agents' trajectories are walked together in time
// order: runs, then segments, are compared only where their time windows overlap and their
// boxes meet, so overlaps arrive in time order and the intervals of consecutive segments that
// touch in time (within kMergeGap) are merged into one collision.
#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

namespace mapf::sweep {

/// An axis-aligned box (empty until a point is added).
struct Box {
  double lo[3] = {kHuge, kHuge, kHuge}, hi[3] = {-kHuge, -kHuge, -kHuge};
  /// Adds the box [p + lo, p + hi] (offsets per axis).
  void add(const Point& p, const double (&dlo)[3], const double (&dhi)[3]) {
    const double c[3] = {p.x, p.y, p.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k] + dlo[k]);
      hi[k] = std::max(hi[k], c[k] + dhi[k]);
    }
  }
  void add(const Box& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.hi[k]);
    }
  }
  bool meets(const Box& b) const {
    for (int k = 0; k < 3; ++k)
      if (lo[k] > b.hi[k] || b.lo[k] > hi[k]) return false;
    return true;
  }
  static constexpr double kHuge = std::numeric_limits<double>::infinity();
};

/// One segment: a motion (with t0 and t1 members) and the box of the body swept along it.
template <class Motion>
struct Segment {
  Motion motion;
  Box box;
};

template <class Motion>
struct Trajectory {
  struct Chunk {
    size_t first = 0, last = 0;  // segment indices, inclusive
    double t0 = 0, t1 = 0;
    Box box;
  };
  std::vector<Segment<Motion>> segments;  // time-ordered, contiguous in time
  std::vector<Chunk> chunks;
  Box box;  // of the whole trajectory: most pairs of agents stop here
};

constexpr size_t kChunkSize = 16;
constexpr double kMergeGap = 1e-9;

/// The trajectory of `path` (its vertices valid, its times finite and non-decreasing);
/// `segment(from, to, t0, t1)` builds one Segment<Motion>.
template <class Motion, class MakeSegment>
Trajectory<Motion> buildTrajectory(const Problem& problem, const TimedPath& path,
                                   MakeSegment segment) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Trajectory<Motion> tr;
  auto& segs = tr.segments;
  const Graph& g = problem.g();
  segs.reserve(path.size());
  for (size_t k = 1; k < path.size(); ++k) {
    if (path[k].t <= path[k - 1].t) continue;  // an instant: covered by its neighbours
    segs.push_back(segment(g.position(path[k - 1].v), g.position(path[k].v), path[k - 1].t,
                           path[k].t));
  }
  const Point& last = g.position(path.back().v);
  if (problem.rules.atTarget == AtTarget::Stay)
    segs.push_back(segment(last, last, path.back().t, kInf));
  else if (segs.empty())  // a single waypoint: present at that instant only
    segs.push_back(segment(last, last, path.back().t, path.back().t));
  for (size_t first = 0; first < segs.size(); first += kChunkSize) {
    typename Trajectory<Motion>::Chunk c;
    c.first = first;
    c.last = std::min(segs.size(), first + kChunkSize) - 1;
    c.t0 = segs[c.first].motion.t0;
    c.t1 = segs[c.last].motion.t1;
    for (size_t k = c.first; k <= c.last; ++k) c.box.add(segs[k].box);
    tr.box.add(c.box);
    tr.chunks.push_back(c);
  }
  return tr;
}

/// What the narrow phase reports for one pair of segments: the kind at entry and the times.
struct Hit {
  const char* kind;
  double enter, exit;
};

/// The collisions of agents i and j (appended to `out` in time order);
/// `narrow(segment of i, segment of j)` returns the Hit of two segments, or nullopt.
template <class Motion, class Narrow>
void sweepPair(int i, const Trajectory<Motion>& a, int j, const Trajectory<Motion>& b,
               Narrow narrow, std::vector<CollisionReport>& out) {
  std::optional<CollisionReport> open;
  auto visit = [&](const Segment<Motion>& sa, const Segment<Motion>& sb) {
    const std::optional<Hit> hit = narrow(sa, sb);
    if (!hit) return;
    if (open && hit->enter <= open->tExit + kMergeGap) {
      open->tExit = std::max(open->tExit, hit->exit);
      return;
    }
    if (open) out.push_back(*open);
    open = CollisionReport{hit->kind, {i, j}, hit->enter, hit->exit};
  };
  // Segment pairs of two chunks whose time windows overlap, in time order.
  auto segments = [&](const auto& ca, const auto& cb) {
    size_t x = ca.first, y = cb.first;
    while (x <= ca.last && a.segments[x].motion.t1 < cb.t0) ++x;
    while (y <= cb.last && b.segments[y].motion.t1 < ca.t0) ++y;
    while (x <= ca.last && y <= cb.last) {
      const Segment<Motion>& sa = a.segments[x];
      const Segment<Motion>& sb = b.segments[y];
      if (sa.box.meets(sb.box)) visit(sa, sb);
      const double ea = sa.motion.t1, eb = sb.motion.t1;
      if (ea <= eb) ++x;
      if (eb <= ea) ++y;
    }
  };
  if (!a.box.meets(b.box)) return;
  size_t x = 0, y = 0;
  while (x < a.chunks.size() && y < b.chunks.size()) {
    const auto& ca = a.chunks[x];
    const auto& cb = b.chunks[y];
    if (ca.t0 <= cb.t1 && cb.t0 <= ca.t1 && ca.box.meets(cb.box)) segments(ca, cb);
    if (ca.t1 <= cb.t1) ++x;
    if (cb.t1 <= ca.t1) ++y;
  }
  if (open) out.push_back(*open);
}

}  // namespace mapf::sweep
