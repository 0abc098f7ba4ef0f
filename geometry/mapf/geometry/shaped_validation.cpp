#include <mapf/geometry/shaped_validation.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/timed_pair.hpp>
#include <mapf/validate/trajectory_sweep.hpp>

namespace mapf::geometry {

namespace {

std::string num(double v) {
  std::ostringstream ss;
  ss.precision(10);
  ss << v;
  return ss.str();
}

bool shaped(const Agent& a) { return !a.shape.empty(); }

// "(x, y)" on grids, "vertex v" on roadmaps (the continuous validator already describes
// the paths' positions in its own errors).
std::string describe(const Problem& problem, VertexId v) {
  if (problem.onGrid()) {
    const Cell c = problem.grid->cellOf(v);
    return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
  }
  return "vertex " + std::to_string(v);
}

/// Whether the continuous validator simulates this path (its other errors do not stop the
/// collision check): not empty, known vertices, finite non-decreasing times from t = 0.
bool simulable(const Problem& problem, const Agent& agent, const TimedPath& path) {
  if (path.empty() || path.front().t != 0) return false;
  if (!(agent.speed > 0) || !std::isfinite(agent.speed)) return false;
  for (size_t k = 0; k < path.size(); ++k) {
    if (!problem.g().valid(path[k].v) || !std::isfinite(path[k].t)) return false;
    if (k > 0 && path[k].t < path[k - 1].t) return false;
  }
  return true;
}

// ---- Trajectories with the boxes of the swept shapes (lib/validate/trajectory_sweep.hpp) ----

using Trajectory = sweep::Trajectory<Motion>;

Trajectory trajectory(const Problem& problem, const Shape& shape, const TimedPath& path) {
  const Vec3 mn = shape.aabbMin(), mx = shape.aabbMax();
  const double lo[3] = {mn.x(), mn.y(), mn.z()}, hi[3] = {mx.x(), mx.y(), mx.z()};
  return sweep::buildTrajectory<Motion>(
      problem, path, [&](const Point& from, const Point& to, double t0, double t1) {
        sweep::Segment<Motion> s{Motion{t0, t1, from, to}, {}};
        s.box.add(from, lo, hi);
        s.box.add(to, lo, hi);
        return s;
      });
}

// The collisions of one pair of agents, exact shapes.
void sweepShapes(int i, const Trajectory& a, int j, const Trajectory& b, const ShapePair& pair,
                 std::vector<CollisionReport>& out) {
  sweep::sweepPair(
      i, a, j, b,
      [&](const sweep::Segment<Motion>& sa,
          const sweep::Segment<Motion>& sb) -> std::optional<sweep::Hit> {
        const std::optional<Conflict> hit = findConflict(pair, sa.motion, sb.motion);
        if (!hit) return std::nullopt;
        return sweep::Hit{conflictKindName(hit->kind), hit->t.enter, hit->t.exit};
      },
      out);
}

// ---- Shapes against the blocked cells of a grid ----

class CellSweep {
 public:
  CellSweep(const Problem& problem, ShapePairCache& pairs, std::vector<std::string>& errors)
      : problem_(problem), pairs_(pairs), errors_(errors), cell_(Shape::rectangle(1, 1)) {}

  void check(int i, const Shape& shape, const TimedPath& path) {
    const ShapePair& pair = pairs_.get(shape, cell_);
    for (size_t k = 0; k < path.size(); ++k)
      if (k == 0 || path[k].v != path[k - 1].v) sweep(i, pair, path[k], path[k]);
    for (size_t k = 1; k < path.size(); ++k)
      if (path[k].v != path[k - 1].v) sweep(i, pair, path[k - 1], path[k]);
  }

 private:
  // The shape resting at a (a == b) or swept along a -> b against every blocked cell that
  // its bounding box reaches; one message per sweep.
  void sweep(int i, const ShapePair& pair, const Waypoint& a, const Waypoint& b) {
    const Shape& shape = pair.a();
    const Vec3 p = toVec(problem_.g().position(a.v)), q = toVec(problem_.g().position(b.v));
    const Vec3 lo = p.cwiseMin(q) + shape.aabbMin(), hi = p.cwiseMax(q) + shape.aabbMax();
    const Motion motion = a.v == b.v ? Motion::wait(toPoint(p), 0, 1)
                                     : Motion::move(toPoint(p), toPoint(q), 0, 1);
    const GridMap& map = problem_.grid->map();
    const std::string who = "agent " + std::to_string(i) + ": ";
    const std::string resting =
        shape.describe() + " at " + describe(problem_, a.v) + " (t = " + num(a.t) + ")";
    const std::string moving = "move at t = " + num(a.t) + " from " + describe(problem_, a.v) +
                               " to " + describe(problem_, b.v) + " sweeps its " + shape.describe();
    // The box is the shape's own (tight) box: reaching past the ring of outside cells around
    // the map, the shape overlaps an outside cell farther out. Checked first, so that the
    // cells scanned below stay within that ring however large the shape is.
    if (lo.x() < -1.5 || lo.y() < -1.5 || hi.x() > map.width() + 0.5 ||
        hi.y() > map.height() + 0.5) {
      errors_.push_back(who + (a.v == b.v ? resting + " reaches" : moving) +
                        " outside the map (the cells around it count as blocked)");
      return;
    }
    for (int y = static_cast<int>(std::floor(lo.y() - 0.5));
         y <= static_cast<int>(std::ceil(hi.y() + 0.5)); ++y)
      for (int x = static_cast<int>(std::floor(lo.x() - 0.5));
           x <= static_cast<int>(std::ceil(hi.x() + 0.5)); ++x) {
        if (!map.blocked(x, y)) continue;  // cells outside the map count as blocked
        if (!pair.collide(motion, Motion::wait(Point{double(x), double(y), 0}, 0, 1))) continue;
        const std::string cell = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
        errors_.push_back(who + (a.v == b.v ? resting + " overlaps" : moving + " over") +
                          " blocked cell " + cell);
        return;
      }
  }

  const Problem& problem_;
  ShapePairCache& pairs_;
  std::vector<std::string>& errors_;
  Shape cell_;
};

}  // namespace

Shape agentShape(const Agent& agent, int dimension) {
  if (shaped(agent)) return parseShapeSpec(agent.shape);
  if (agent.radius > 0) return dimension == 3 ? Shape::sphere(agent.radius) : Shape::disc(agent.radius);
  return Shape::point(dimension);
}

ValidationReport validateShapedPlan(const Problem& problem, const Plan& plan,
                                    const ContinuousValidationOptions& options) {
  // Paths, durations and costs, and the collisions of unshaped pairs, by the continuous
  // validator; shaped agents enter it as points, so that its disc checks (of the bounding
  // radius) neither report false collisions nor false blocked cells.
  Problem asPoints = problem;
  for (Agent& a : asPoints.agents)
    if (shaped(a)) a.radius = 0;
  ValidationReport report = validateTimedPlan(asPoints, plan, options);
  const auto involvesShape = [&](const CollisionReport& c) {
    return std::any_of(c.agents.begin(), c.agents.end(),
                       [&](int i) { return shaped(problem.agents[i]); });
  };
  report.collisions.erase(
      std::remove_if(report.collisions.begin(), report.collisions.end(), involvesShape),
      report.collisions.end());

  const int dim = problem.g().dimension();
  const int m = std::min<int>(problem.numAgents(), static_cast<int>(plan.paths.size()));
  ShapePairCache pairs(options.overlapTolerance);
  CellSweep cells(problem, pairs, report.errors);
  std::vector<std::optional<Shape>> shapes(m);
  std::vector<Trajectory> trajectories(m);
  for (int i = 0; i < m; ++i) {
    const Agent& agent = problem.agents[i];
    const std::string who = "agent " + std::to_string(i) + ": ";
    try {
      shapes[i] = agentShape(agent, dim);
    } catch (const ShapeError& e) {
      report.errors.push_back(who + "shape: " + e.what());
      continue;
    }
    if (shapes[i]->dimension() != dim) {
      report.errors.push_back(who + "shape " + agent.shape + " is " +
                              std::to_string(shapes[i]->dimension()) + "D, the graph " +
                              std::to_string(dim) + "D");
      shapes[i].reset();
      continue;
    }
    if (!simulable(problem, agent, plan.paths[i])) {
      shapes[i].reset();  // the continuous validator reported why
      continue;
    }
    trajectories[i] = trajectory(problem, *shapes[i], plan.paths[i]);
    if (problem.onGrid() && shaped(agent)) cells.check(i, *shapes[i], plan.paths[i]);
  }

  // Agents usually share a few shapes: number the distinct ones, so that finding a pair's
  // ShapePair does not describe both shapes again for every pair of agents.
  std::map<std::string, int> shapeIds;
  std::vector<int> shapeId(m, -1);
  for (int i = 0; i < m; ++i)
    if (shapes[i]) shapeId[i] = shapeIds.emplace(shapes[i]->describe(), shapeIds.size()).first->second;
  std::map<std::pair<int, int>, const ShapePair*> pairOf;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      if (!shapes[i] || !shapes[j]) continue;
      if (!shaped(problem.agents[i]) && !shaped(problem.agents[j])) continue;
      if (!trajectories[i].box.meets(trajectories[j].box)) continue;
      const ShapePair*& pair = pairOf[{shapeId[i], shapeId[j]}];
      if (!pair) pair = &pairs.get(*shapes[i], *shapes[j]);
      sweepShapes(i, trajectories[i], j, trajectories[j], *pair, report.collisions);
    }
  std::sort(report.collisions.begin(), report.collisions.end(),
            [](const CollisionReport& x, const CollisionReport& y) {
              if (x.tEnter != y.tEnter) return x.tEnter < y.tEnter;
              return x.agents < y.agents;
            });
  report.valid = report.errors.empty() && report.collisions.empty();
  return report;
}

}  // namespace mapf::geometry
