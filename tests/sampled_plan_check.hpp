#pragma once
// The tests' brute-force check of continuous plans (agents that are discs, spheres, points or
// shapes of sampled_geometry.hpp), the second opinion on lib/validate's continuous validator
// and the geometry module's shaped validator. It shares no code with either:
// - Bodies: positions are sampled densely in time and the bodies' separation is measured at
//   each sample. A pair collides for sure when some sample overlaps by more than kDeep; it is
//   free for sure when every sample is apart by more than the most the separation can change
//   between samples (relative speed x half the step) plus kDeep; else it is unsure and left
//   out of comparisons.
// - Two point agents (model/point_agents.hpp): for every two segments (a wait, a move, the rest
//   at the target) the points they share are found by segment intersection, and the two
//   agents' times there compared with the headway: a collision when the smallest gap is below
//   the headway by more than kHeadwayBand, free when it is not below it by more than 1e-10.
// Conventions are those of continuous_validator.hpp: a path starts at t = 0; between
// waypoints the agent moves straight at constant speed; after its last waypoint it rests there
// for ever (stay-at-target) or is gone (disappear-at-target).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

#include "sampled_geometry.hpp"

namespace mapf::test {

constexpr double kDeep = 1e-6;         // overlap depth that counts as a sure collision
constexpr double kHeadwayBand = 1e-6;  // shortfall of the headway that counts as sure

enum class Verdict { Free, Collide, Unsure };
inline const char* verdictName(Verdict v) {
  return v == Verdict::Free ? "free" : v == Verdict::Collide ? "collide" : "unsure";
}

/// A timed path with its positions, as the tests read it.
struct Track {
  std::vector<double> t;
  std::vector<V3> p;
  bool stay = true;
  double end() const { return t.back(); }
  /// The position at time t (within [0, end()], or later under stay).
  V3 at(double time) const {
    if (time >= t.back()) return p.back();
    size_t k = std::upper_bound(t.begin(), t.end(), time) - t.begin();  // t[k-1] <= time < t[k]
    if (k == 0) return p.front();
    const double span = t[k] - t[k - 1];
    const double u = span > 0 ? (time - t[k - 1]) / span : 1;
    return p[k - 1] + (p[k] - p[k - 1]) * u;
  }
  /// The highest speed of its moves (infinite for a move of no duration).
  double maxSpeed() const {
    double v = 0;
    for (size_t k = 1; k < t.size(); ++k) {
      const double d = norm(p[k] - p[k - 1]);
      if (d == 0) continue;
      v = std::max(
          v, t[k] > t[k - 1] ? d / (t[k] - t[k - 1]) : std::numeric_limits<double>::infinity());
    }
    return v;
  }
};

inline Track trackOf(const Graph& g, const TimedPath& path, bool stay) {
  Track tr;
  tr.stay = stay;
  for (const Waypoint& w : path) {
    tr.t.push_back(w.t);
    tr.p.push_back(v3(g.position(w.v)));
  }
  return tr;
}

/// What sampling says of two bodies on their tracks, with the sampled overlap for comparing
/// intervals: `check` (when set) is called at every sample time with the separation there.
struct BodyScan {
  Verdict verdict = Verdict::Free;
  double minSeparation = std::numeric_limits<double>::infinity();
  double slack = 0;  // the most the separation may dip between two samples
};

template <class Check>
BodyScan scanBodies(const Body& a, const Track& ta, const Body& b, const Track& tb, double step,
                    Check&& check) {
  BodyScan scan;
  const double lo = 0;
  const double hi = ta.stay && tb.stay ? std::max(ta.end(), tb.end()) + 1
                    : ta.stay          ? tb.end()
                    : tb.stay          ? ta.end()
                                       : std::min(ta.end(), tb.end());
  if (hi < lo) return scan;
  // The samples: a regular grid and every waypoint time of either track inside the window.
  std::vector<double> times;
  for (double t = lo; t < hi; t += step) times.push_back(t);
  times.push_back(hi);
  for (const Track* tr : {&ta, &tb})
    for (double t : tr->t)
      if (t >= lo && t <= hi) times.push_back(t);
  std::sort(times.begin(), times.end());
  double widest = 0;
  for (size_t k = 1; k < times.size(); ++k) widest = std::max(widest, times[k] - times[k - 1]);
  scan.slack = (ta.maxSpeed() + tb.maxSpeed()) * widest / 2;
  const PairSeparation separation(a, b);
  for (double t : times) {
    const double s = separation(ta.at(t), tb.at(t));
    scan.minSeparation = std::min(scan.minSeparation, s);
    check(t, s);
  }
  scan.verdict = scan.minSeparation < -kDeep               ? Verdict::Collide
                 : scan.minSeparation > scan.slack + kDeep ? Verdict::Free
                                                           : Verdict::Unsure;
  return scan;
}

inline BodyScan scanBodies(const Body& a, const Track& ta, const Body& b, const Track& tb,
                           double step) {
  return scanBodies(a, ta, b, tb, step, [](double, double) {});
}

namespace sampled_detail {

// One piece of a point's track: at p0 at t0 moving to p1 at t1, or waiting at p0 over
// [t0, t1] (t1 may be infinite) when p0 == p1.
struct Piece {
  V3 p0, p1;
  double t0, t1;
  bool waits() const { return p0.x == p1.x && p0.y == p1.y && p0.z == p1.z; }
  // The time(s) at a point x of the piece: an instant for a move, [t0, t1] for a wait.
  std::pair<double, double> timesAt(V3 x) const {
    if (waits()) return {t0, t1};
    const V3 d = p1 - p0;
    const double u = std::clamp(dot(x - p0, d) / dot(d, d), 0.0, 1.0);
    const double t = t0 + u * (t1 - t0);
    return {t, t};
  }
};

inline std::vector<Piece> piecesOf(const Track& tr) {
  std::vector<Piece> out;
  for (size_t k = 0; k + 1 < tr.t.size(); ++k)
    out.push_back({tr.p[k], tr.p[k + 1], tr.t[k], tr.t[k + 1]});
  const double rest = tr.stay ? std::numeric_limits<double>::infinity() : tr.end();
  out.push_back({tr.p.back(), tr.p.back(), tr.end(), rest});
  return out;
}

inline double gapOf(std::pair<double, double> a, std::pair<double, double> b) {
  return std::max({a.first - b.second, b.first - a.second, 0.0});
}

// Closest points of segments [p0, p1] and [q0, q1] (parameters u, w in [0, 1]): the best of
// every endpoint projected on the other segment and, for segments that are not parallel, the
// closest points of the two lines when both fall inside.
inline std::pair<double, double> closestParameters(V3 p0, V3 p1, V3 q0, V3 q1) {
  const V3 d = p1 - p0, e = q1 - q0;
  auto project = [](V3 x, V3 a, V3 dir) {
    return dot(dir, dir) > 0 ? std::clamp(dot(x - a, dir) / dot(dir, dir), 0.0, 1.0) : 0.0;
  };
  std::vector<std::pair<double, double>> candidates = {{0, project(p0, q0, e)},
                                                       {1, project(p1, q0, e)},
                                                       {project(q0, p0, d), 0},
                                                       {project(q1, p0, d), 1}};
  const double dd = dot(d, d), ee = dot(e, e), de = dot(d, e);
  const double det = dd * ee - de * de;
  if (det > 1e-12 * dd * ee) {
    const V3 r = p0 - q0;
    const double u = (de * dot(e, r) - ee * dot(d, r)) / det;
    const double w = (dd * dot(e, r) - de * dot(d, r)) / det;
    if (u >= 0 && u <= 1 && w >= 0 && w <= 1) candidates.push_back({u, w});
  }
  std::pair<double, double> best{0, 0};
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [u, w] : candidates) {
    const double dist = norm(p0 + d * u - (q0 + e * w));
    if (dist < least) least = dist, best = {u, w};
  }
  return best;
}

// Whether x lies on the segment [p0, p1] (within 1e-12).
inline bool onSegment(V3 x, V3 p0, V3 p1) {
  const auto [u, w] = closestParameters(x, x, p0, p1);
  (void)u;
  return norm(x - (p0 + (p1 - p0) * w)) < 1e-12;
}

}  // namespace sampled_detail

/// The smallest time gap of two point agents at a point both pass (infinite when they share
/// none), and whether some two pieces come within (1e-12, 1e-6) of each other in space, where
/// "shared or not" is left unsure.
struct PointScan {
  double gap = std::numeric_limits<double>::infinity();
  bool nearMiss = false;
  Verdict verdict(double headway) const {
    if (gap < headway - kHeadwayBand) return Verdict::Collide;
    if (nearMiss || gap < headway - 1e-10) return Verdict::Unsure;
    return Verdict::Free;
  }
};

inline PointScan scanPoints(const Track& ta, const Track& tb, double headway = kPointHeadway) {
  using namespace sampled_detail;
  PointScan scan;
  for (const Piece& a : piecesOf(ta))
    for (const Piece& b : piecesOf(tb)) {
      // Pieces the headway or more apart in time keep it wherever they meet.
      if (a.t0 - b.t1 >= headway || b.t0 - a.t1 >= headway) continue;
      const auto [u, w] = closestParameters(a.p0, a.p1, b.p0, b.p1);
      const V3 x = a.p0 + (a.p1 - a.p0) * u, y = b.p0 + (b.p1 - b.p0) * w;
      const double d = norm(x - y);
      if (d > 1e-6) continue;
      if (d > 1e-12) {
        scan.nearMiss = true;
        continue;
      }
      // Shared points: x alone, or, for two moves along one line, the stretch between the
      // ends that lie on both. The time difference of two moves is affine along the stretch:
      // its least size is at an end, or 0 where it changes sign.
      std::vector<V3> shared{x};
      const V3 da = a.p1 - a.p0, db = b.p1 - b.p0;
      if (!a.waits() && !b.waits() && norm(cross(da, db)) < 1e-12 * norm(da) * norm(db))
        for (V3 end : {a.p0, a.p1, b.p0, b.p1})
          if (onSegment(end, a.p0, a.p1) && onSegment(end, b.p0, b.p1)) shared.push_back(end);
      std::vector<double> deltas;
      for (V3 s : shared) {
        const auto ta0 = a.timesAt(s), tb0 = b.timesAt(s);
        scan.gap = std::min(scan.gap, gapOf(ta0, tb0));
        deltas.push_back(ta0.first - tb0.first);
      }
      for (double d1 : deltas)
        for (double d2 : deltas)
          if (d1 < 0 && d2 > 0) scan.gap = 0;
    }
  return scan;
}

/// Whether `body` on `path` (vertices of the graph) overlaps a blocked cell of the problem's
/// grid (cells outside the map count) while resting at a waypoint or moving, sampled every
/// `spaceStep` along each move: Free off grids and for points (the grid graph keeps those off
/// blocked cells).
inline Verdict blockedCellVerdict(const Problem& problem, const TimedPath& path, const Body& body,
                                  double spaceStep = 0.01) {
  const Graph& g = problem.g();
  const bool point = body.kind == Body::Round && body.radius == 0;
  if (!problem.onGrid() || point) return Verdict::Free;
  const GridMap& map = problem.grid->map();
  const PairSeparation separation(body, rectangleBody(1, 1, 0));
  double least = std::numeric_limits<double>::infinity();
  auto probe = [&](V3 at) {
    const int x0 = int(std::floor(at.x)) - 2, y0 = int(std::floor(at.y)) - 2;
    for (int y = y0; y <= y0 + 5; ++y)
      for (int x = x0; x <= x0 + 5; ++x)
        if (map.blocked(x, y)) least = std::min(least, separation(at, V3{double(x), double(y), 0}));
  };
  for (size_t k = 0; k < path.size(); ++k) {
    const V3 a = v3(g.position(path[k].v));
    probe(a);
    if (k + 1 == path.size() || path[k + 1].v == path[k].v) continue;
    const V3 b = v3(g.position(path[k + 1].v));
    const int n = std::max(1, int(std::ceil(norm(b - a) / spaceStep)));
    for (int s = 1; s <= n; ++s) probe(a + (b - a) * (double(s) / n));
  }
  return least < -kDeep                  ? Verdict::Collide
         : least > spaceStep / 2 + kDeep ? Verdict::Free
                                         : Verdict::Unsure;
}

/// The tests' own path checks of a continuous plan, agent by agent, with the continuous
/// validator's conventions (continuous_validator.hpp): `usable` is false for a path too broken
/// to simulate (empty, a non-vertex, times not finite or going back, not starting at t = 0);
/// `errors` counts those and the other faults (wrong source or target, a move that is not an
/// edge or lasts other than weight / speed); on grids a body that is not a point must not
/// overlap a blocked cell (outside cells count) while resting at a waypoint or moving, sampled
/// every `spaceStep` along each move: `obstacle` says so, Unsure when sampling cannot tell.
struct AgentPathCheck {
  bool usable = true;
  int errors = 0;
  Verdict obstacle = Verdict::Free;
  bool faulty() const { return errors > 0 || obstacle == Verdict::Collide; }
};

inline AgentPathCheck checkAgentPath(const Problem& problem, int i, const TimedPath& path,
                                     const Body& body, double spaceStep = 0.01) {
  AgentPathCheck out;
  const Agent& agent = problem.agents[i];
  const Graph& g = problem.g();
  auto broken = [&] {
    out.usable = false;
    ++out.errors;
    return out;
  };
  if (path.empty()) return broken();
  for (size_t k = 0; k < path.size(); ++k) {
    if (!g.valid(path[k].v) || !std::isfinite(path[k].t)) return broken();
    if (k > 0 && path[k].t < path[k - 1].t) return broken();
  }
  if (path.front().t != 0) {
    out.usable = false;
    ++out.errors;
  }
  out.errors += path.front().v != agent.start;
  out.errors += path.back().v != agent.goal;
  for (size_t k = 1; k < path.size(); ++k) {
    const VertexId u = path[k - 1].v, v = path[k].v;
    if (u == v) continue;
    std::optional<double> weight;
    for (const Edge& e : g.neighbors(u))
      if (e.to == v) weight = e.weight;
    if (!weight) {
      ++out.errors;
      continue;
    }
    const double expected = *weight / agent.speed, actual = path[k].t - path[k - 1].t;
    out.errors += std::abs(actual - expected) > 1e-6 * std::max(1.0, expected);
  }
  out.obstacle = blockedCellVerdict(problem, path, body, spaceStep);
  return out;
}

/// The paper's costs of a continuous plan with the validator's conventions: an agent's cost is
/// the time of the first waypoint of the trailing run at its target (its last waypoint's time
/// when it ends elsewhere); fuel is the distance travelled.
inline PlanCosts sampledCosts(const Problem& problem, const Plan& plan) {
  PlanCosts c;
  for (size_t i = 0; i < plan.paths.size() && i < problem.agents.size(); ++i) {
    const TimedPath& p = plan.paths[i];
    if (p.empty()) continue;
    size_t k = p.size() - 1;
    if (p[k].v == problem.agents[i].goal)
      while (k > 0 && p[k - 1].v == problem.agents[i].goal) --k;
    c.soc += p[k].t;
    c.makespan = std::max(c.makespan, p[k].t);
    for (size_t m = 1; m < p.size(); ++m)
      if (problem.g().valid(p[m].v) && problem.g().valid(p[m - 1].v))
        c.fuel += norm(v3(problem.g().position(p[m].v)) - v3(problem.g().position(p[m - 1].v)));
  }
  return c;
}

/// Whether two agents follow the headway rule: both unshaped points.
inline bool pointPair(const Body& a, const Body& b) {
  return a.kind == Body::Round && a.radius == 0 && a.spec.empty() && b.kind == Body::Round &&
         b.radius == 0 && b.spec.empty();
}

/// Both bodies' separation sampled, or the headway for two unshaped points.
inline Verdict pairVerdict(const Body& a, const Track& ta, const Body& b, const Track& tb,
                           double step) {
  if (pointPair(a, b)) return scanPoints(ta, tb, kPointHeadway).verdict(kPointHeadway);
  return scanBodies(a, ta, b, tb, step).verdict;
}

}  // namespace mapf::test
