#include <mapf/validate/continuous_validator.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include <mapf/model/point_agents.hpp>
#include <mapf/validate/point_headway.hpp>
#include <mapf/validate/trajectory_sweep.hpp>

namespace mapf {

namespace {

std::string num(double v) {
  std::ostringstream ss;
  ss.precision(10);
  ss << v;
  return ss.str();
}

// "(x, y)" on grids (column, row), "vertex v (x, y)" on roadmaps.
std::string describe(const Problem& problem, VertexId v) {
  if (!problem.g().valid(v)) return "vertex " + std::to_string(v) + " (not in the graph)";
  if (problem.onGrid()) {
    const Cell c = problem.grid->cellOf(v);
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
  }
  const Point& p = problem.g().position(v);
  return "vertex " + std::to_string(v) + " (" + num(p.x) + ", " + num(p.y) + ")";
}

// ---- Path checks ----

class PathChecker {
 public:
  PathChecker(const Problem& problem, const ContinuousValidationOptions& options,
              std::vector<std::string>& errors)
      : problem_(problem), options_(options), errors_(errors) {}

  /// Checks agent i's path; returns false when the path is too broken to simulate
  /// (empty, unknown vertices, times not finite or going backwards, bad radius or speed).
  bool check(int i, const TimedPath& path) {
    agent_ = i;
    const Agent& agent = problem_.agents[i];
    if (!(agent.radius >= 0) || !std::isfinite(agent.radius))
      return fail("radius " + num(agent.radius) + " is not a non-negative number");
    if (!(agent.speed > 0) || !std::isfinite(agent.speed))
      return fail("speed " + num(agent.speed) + " is not a positive number");
    if (path.empty()) return fail("path is empty");
    for (size_t k = 0; k < path.size(); ++k) {
      if (!problem_.g().valid(path[k].v))
        return fail("waypoint " + std::to_string(k) + ": " + std::to_string(path[k].v) +
                    " is not a vertex of the graph");
      if (!std::isfinite(path[k].t))
        return fail("waypoint " + std::to_string(k) + ": time is not a finite number");
      if (k > 0 && path[k].t < path[k - 1].t)
        return fail("waypoint " + std::to_string(k) + ": time " + num(path[k].t) +
                    " is earlier than the previous waypoint's " + num(path[k - 1].t));
    }
    bool usable = true;
    if (path.front().t != 0) {
      usable = fail("path starts at t = " + num(path.front().t) + ", not at t = 0");
    }
    if (path.front().v != agent.start)
      fail("path does not start at its source " + describe(problem_, agent.start));
    if (path.back().v != agent.goal)
      fail("path does not end at its target " + describe(problem_, agent.goal));
    for (size_t k = 1; k < path.size(); ++k) checkStep(path[k - 1], path[k], agent);
    if (problem_.onGrid() && agent.radius > 0) {
      for (size_t k = 0; k < path.size(); ++k)
        if (k == 0 || path[k].v != path[k - 1].v) checkSweep(path[k], path[k], agent.radius);
      for (size_t k = 1; k < path.size(); ++k)
        if (path[k].v != path[k - 1].v) checkSweep(path[k - 1], path[k], agent.radius);
    }
    return usable;
  }

 private:
  bool fail(const std::string& what) {
    errors_.push_back("agent " + std::to_string(agent_) + ": " + what);
    return false;
  }

  void checkStep(const Waypoint& a, const Waypoint& b, const Agent& agent) {
    if (a.v == b.v) return;  // a wait of any duration
    const std::optional<double> w = problem_.g().edgeWeight(a.v, b.v);
    if (!w) {
      fail(moveText(a, b) + " is not an edge of the graph");
      return;
    }
    const double expected = *w / agent.speed, actual = b.t - a.t;
    // An infinite expected duration (an edge between points too far apart for doubles) is
    // never kept to: the tolerance would be infinite too.
    if (!std::isfinite(expected) ||
        std::fabs(actual - expected) > options_.durationTolerance * std::max(1.0, expected))
      fail(moveText(a, b) + " takes " + num(actual) + ", but the edge (weight " + num(*w) +
           ") takes " + num(expected) + " at speed " + num(agent.speed));
  }

  std::string moveText(const Waypoint& a, const Waypoint& b) const {
    return "move at t = " + num(a.t) + " from " + describe(problem_, a.v) + " to " +
           describe(problem_, b.v);
  }

  // The disc swept along a -> b (a == b: the disc resting at a) against the blocked cells.
  // The cells scanned are those the swept disc's box reaches, but at most one ring of
  // outside cells around the map: the swept disc is convex and its segment lies on the map,
  // so if it overlaps an outside cell farther out it overlaps one of that ring too (this
  // also keeps a huge radius from overflowing the cell coordinates or scanning for ever).
  void checkSweep(const Waypoint& a, const Waypoint& b, double r) {
    const GridMap& map = problem_.grid->map();
    const Point& p = problem_.g().position(a.v);
    const Point& q = problem_.g().position(b.v);
    const auto cell = [](double c, double lo, double hi) {
      return static_cast<int>(std::clamp(c, lo, hi));
    };
    const double w = map.width(), h = map.height();
    const int x0 = cell(std::floor(std::min(p.x, q.x) - r - 0.5), -1, w);
    const int x1 = cell(std::ceil(std::max(p.x, q.x) + r + 0.5), -1, w);
    const int y0 = cell(std::floor(std::min(p.y, q.y) - r - 0.5), -1, h);
    const int y1 = cell(std::ceil(std::max(p.y, q.y) + r + 0.5), -1, h);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (!map.blocked(x, y)) continue;  // cells outside the map count as blocked
        const Point lo{x - 0.5, y - 0.5, 0}, hi{x + 0.5, y + 0.5, 0};
        if (segmentBoxDistance(p, q, lo, hi) >= r - options_.overlapTolerance) continue;
        const std::string cell = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
        if (a.v == b.v)
          fail("disc of radius " + num(r) + " at " + describe(problem_, a.v) + " (t = " + num(a.t) +
               ") overlaps blocked cell " + cell);
        else
          fail(moveText(a, b) + " sweeps its disc of radius " + num(r) + " over blocked cell " +
               cell);
        return;  // one message per sweep
      }
  }

  const Problem& problem_;
  const ContinuousValidationOptions& options_;
  std::vector<std::string>& errors_;
  int agent_ = 0;
};

// ---- Trajectories and the pairwise sweep over time (trajectory_sweep.hpp) ----

using Trajectory = sweep::Trajectory<MovingDisc>;

// A point's boxes are grown by the tolerance within which two positions are one point.
Trajectory trajectory(const Problem& problem, const Agent& agent, const TimedPath& path,
                      double tolerance) {
  const double r = agent.radius, pad = r > 0 ? r : tolerance;
  const double lo[3] = {-pad, -pad, -pad}, hi[3] = {pad, pad, pad};
  return sweep::buildTrajectory<MovingDisc>(
      problem, path, [&](const Point& from, const Point& to, double t0, double t1) {
        sweep::Segment<MovingDisc> s{MovingDisc{t0, t1, from, to, r}, {}};
        s.box.add(from, lo, hi);
        s.box.add(to, lo, hi);
        return s;
      });
}

bool moving(const MovingDisc& m) {
  return m.from.x != m.to.x || m.from.y != m.to.y || m.from.z != m.to.z;
}

const char* collisionKind(const MovingDisc& a, const MovingDisc& b) {
  if (moving(a) && moving(b)) return "edge-edge";
  if (moving(a) || moving(b)) return "edge-vertex";
  return "vertex-vertex";
}

// ---- Costs ----

void addCosts(const Problem& problem, const Agent& agent, const TimedPath& path,
              ValidationReport& report) {
  if (path.empty()) return;
  // Final arrival: the first waypoint of the trailing run at the target.
  size_t k = path.size();
  while (k > 0 && path[k - 1].v == agent.goal) --k;
  const double arrival = k == path.size() ? path.back().t : path[k].t;
  report.soc += arrival;
  report.makespan = std::max(report.makespan, arrival);
  for (size_t m = 1; m < path.size(); ++m)
    if (path[m].v != path[m - 1].v && problem.g().valid(path[m].v) &&
        problem.g().valid(path[m - 1].v))
      report.fuel += problem.g().distance(path[m - 1].v, path[m].v);
}

}  // namespace

ValidationReport validateTimedPlan(const Problem& problem, const Plan& plan) {
  return validateTimedPlan(problem, plan, ContinuousValidationOptions{});
}

ValidationReport validateTimedPlan(const Problem& problem, const Plan& plan,
                                   const ContinuousValidationOptions& options) {
  ValidationReport report;
  const int n = problem.numAgents();
  if (static_cast<int>(plan.paths.size()) != n)
    report.errors.push_back("plan has " + std::to_string(plan.paths.size()) + " paths for " +
                            std::to_string(n) + " agents");
  const int m = std::min<int>(n, static_cast<int>(plan.paths.size()));

  PathChecker checker(problem, options, report.errors);
  std::vector<Trajectory> trajectories(m);
  std::vector<char> usable(m, 0);
  for (int i = 0; i < m; ++i) {
    usable[i] = checker.check(i, plan.paths[i]);
    if (usable[i])
      trajectories[i] =
          trajectory(problem, problem.agents[i], plan.paths[i], options.overlapTolerance);
    addCosts(problem, problem.agents[i], plan.paths[i], report);
  }

  const auto point = [&](int i) { return problem.agents[i].radius == 0; };
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      if (usable[i] && usable[j] && point(i) && point(j))
        sweepPointPair(i, trajectories[i], j, trajectories[j], kPointHeadway,
                       options.headwayTolerance, options.overlapTolerance, report.collisions);
      else if (usable[i] && usable[j])
        sweep::sweepPair(
            i, trajectories[i], j, trajectories[j],
            [&](const sweep::Segment<MovingDisc>& a, const sweep::Segment<MovingDisc>& b)
                -> std::optional<sweep::Hit> {
              const auto hit = discCollisionInterval(a.motion, b.motion, options.overlapTolerance);
              if (!hit) return std::nullopt;
              return sweep::Hit{collisionKind(a.motion, b.motion), hit->enter, hit->exit};
            },
            report.collisions);
  std::sort(report.collisions.begin(), report.collisions.end(),
            [](const CollisionReport& x, const CollisionReport& y) {
              if (x.tEnter != y.tEnter) return x.tEnter < y.tEnter;
              return x.agents < y.agents;
            });
  report.valid = report.errors.empty() && report.collisions.empty();
  return report;
}

}  // namespace mapf
