#include <mapf/roadmaps/obstacle_check.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/roadmaps/scene_collision.hpp>

namespace mapf::roadmaps {

namespace {

std::string fmt(double t) {
  if (std::isinf(t)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

bool simulable(const Graph& g, const TimedPath& path) {
  if (path.empty()) return false;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!g.valid(path[k].v) || !std::isfinite(path[k].t)) return false;
    if (k > 0 && path[k].t < path[k - 1].t) return false;
  }
  return true;
}

// The segments of a path: moves and waits between waypoints, then the rest at the end.
std::vector<geometry::Motion> motions(const Graph& g, const TimedPath& path) {
  std::vector<geometry::Motion> out;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    out.push_back(geometry::Motion::move(g.position(path[k].v), g.position(path[k + 1].v),
                                         path[k].t, path[k + 1].t));
  const Waypoint& last = path.back();
  out.push_back(geometry::Motion::wait(g.position(last.v), last.t,
                                       std::numeric_limits<double>::infinity()));
  return out;
}

}  // namespace

std::vector<std::string> checkObstacles(const Scene& scene, const Graph& graph, const Plan& plan) {
  std::vector<geometry::Shape> shapes;
  for (const SceneAgent& a : scene.agents) shapes.push_back(a.shape);
  return checkObstacles(scene, graph, plan, shapes);
}

std::vector<std::string> checkObstacles(const Scene& scene, const Problem& problem, const Plan& plan) {
  std::vector<geometry::Shape> shapes;
  for (const Agent& a : problem.agents) shapes.push_back(geometry::agentShape(a, problem.g().dimension()));
  return checkObstacles(scene, problem.g(), plan, shapes);
}

void appendObstacleContacts(ValidationReport& report, const Scene& scene, const Problem& problem,
                            const Plan& plan) {
  for (std::string& e : checkObstacles(scene, problem, plan)) {
    report.errors.push_back(std::move(e));
    report.valid = false;
  }
}

ValidationReport validateInScene(const Scene& scene, const Problem& problem, const Plan& plan,
                                 const ValidateOptions& options) {
  ValidationReport report = validate(problem, plan, options);
  appendObstacleContacts(report, scene, problem, plan);
  return report;
}

std::vector<std::string> checkObstacles(const Scene& scene, const Graph& graph, const Plan& plan,
                                        const std::vector<geometry::Shape>& shapes) {
  std::vector<std::string> errors;
  const int n = std::min<int>(static_cast<int>(shapes.size()), static_cast<int>(plan.paths.size()));
  for (int i = 0; i < n; ++i) {
    const TimedPath& path = plan.paths[i];
    if (!simulable(graph, path)) continue;
    const SceneCollision collision(scene, shapes[i]);
    const std::string who = "agent " + std::to_string(i) + ": ";
    // Bounds: the shape's box moves linearly, so the waypoints decide.
    for (const Waypoint& w : path)
      if (!collision.insideBounds(graph.position(w.v))) {
        errors.push_back(who + "leaves the bounds at t = " + fmt(w.t));
        break;
      }
    const std::vector<geometry::Motion> segs = motions(graph, path);
    for (int o = 0; o < collision.numObstacles(); ++o) {
      std::optional<geometry::Interval> open;  // the contact being merged
      const auto flush = [&] {
        if (!open) return;
        errors.push_back(who + "touches obstacle " + std::to_string(o) + " (" +
                         scene.obstacles[o].type + ") at t in [" + fmt(open->enter) + ", " +
                         fmt(open->exit) + "]");
        open.reset();
      };
      for (const geometry::Motion& m : segs) {
        const auto in = m.t1 > m.t0 ? collision.obstacleOverlap(o, m) : std::nullopt;
        if (!in) {
          if (open && open->exit < m.t0) flush();
          continue;
        }
        if (open && in->enter <= open->exit + 1e-12) open->exit = std::max(open->exit, in->exit);
        else {
          flush();
          open = in;
        }
      }
      flush();
    }
  }
  return errors;
}

}  // namespace mapf::roadmaps
