#pragma once
// Test-only checks of continuous plans that share no code with the solver's conflict code:
// positions are sampled densely in time and compared with the radii; point agents' times at
// the vertices and edges they share are compared with the headway.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/model/problem.hpp>

namespace mapf::testing {

struct SampledPos {
  double x, y;
};

inline SampledPos sampleAt(const Graph& g, const TimedPath& p, double t) {
  if (t <= p.front().t) return {g.position(p.front().v).x, g.position(p.front().v).y};
  for (size_t k = 0; k + 1 < p.size(); ++k)
    if (t <= p[k + 1].t) {
      const Point& a = g.position(p[k].v);
      const Point& b = g.position(p[k + 1].v);
      const double span = p[k + 1].t - p[k].t;
      const double u = span > 0 ? (t - p[k].t) / span : 1;
      return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
    }
  return {g.position(p.back().v).x, g.position(p.back().v).y};
}

/// Point agents: per vertex, the closed time intervals during which `path` is there (a pass is
/// an instant; the last one lasts for ever).
using Visit = std::pair<VertexId, std::pair<double, double>>;
inline std::vector<Visit> vertexVisits(const TimedPath& p) {
  std::vector<Visit> out;
  for (size_t k = 0; k < p.size(); ++k) {
    const double until = k + 1 == p.size()        ? std::numeric_limits<double>::infinity()
                         : p[k + 1].v == p[k].v ? p[k + 1].t
                                                : p[k].t;
    out.push_back({p[k].v, {p[k].t, until}});
  }
  return out;
}

/// Empty when two point agents keep the headway h (model/point_agents.hpp) at the vertices and
/// on shared edges (edges crossing in the plane are left to the validator): their times at one
/// vertex at least h - slack apart, and on one edge the time gap, affine along it, outside
/// (-h + slack, h - slack).
inline std::string pointHeadwayCheck(const TimedPath& a, const TimedPath& b, double h,
                                     double slack) {
  const double need = h - slack;
  for (const auto& [u, ta] : vertexVisits(a))
    for (const auto& [v, tb] : vertexVisits(b)) {
      if (u != v) continue;
      const double gap = std::max(ta.first, tb.first) - std::min(ta.second, tb.second);
      if (gap < need) return "closer than the headway at vertex " + std::to_string(u);
    }
  for (size_t x = 0; x + 1 < a.size(); ++x)
    for (size_t y = 0; y + 1 < b.size(); ++y) {
      const VertexId a0 = a[x].v, a1 = a[x + 1].v, b0 = b[y].v, b1 = b[y + 1].v;
      if (a0 == a1 || b0 == b1) continue;
      double g0, g1;  // gaps tB - tA at a0 and at a1
      if (a0 == b0 && a1 == b1) {
        g0 = b[y].t - a[x].t;
        g1 = b[y + 1].t - a[x + 1].t;
      } else if (a0 == b1 && a1 == b0) {
        g0 = b[y + 1].t - a[x].t;
        g1 = b[y].t - a[x + 1].t;
      } else {
        continue;
      }
      if (std::min(g0, g1) < need && std::max(g0, g1) > -need)
        return "closer than the headway on edge " + std::to_string(a0) + "-" + std::to_string(a1);
    }
  return "";
}

/// Empty when the plan is valid: paths start at the sources at t = 0, end at the targets,
/// every move is an edge taking weight / speed, no two discs overlap by more than `slack` at
/// any sample time (every `step`, until 1 after the last arrival), and two point agents keep
/// the headway `headway` (pointHeadwayCheck).
inline std::string densePlanCheck(const Problem& pr, const Plan& plan, double step = 1e-3,
                                  double slack = 1e-6, double headway = kPointHeadway) {
  std::ostringstream err;
  const Graph& g = pr.g();
  if (plan.paths.size() != pr.agents.size()) return "wrong number of paths";
  double horizon = 0;
  for (size_t a = 0; a < plan.paths.size(); ++a) {
    const TimedPath& p = plan.paths[a];
    const Agent& ag = pr.agents[a];
    if (p.empty() || p.front().v != ag.start || p.front().t != 0) err << "agent " << a << " bad start; ";
    if (p.empty() || p.back().v != ag.goal) err << "agent " << a << " bad end; ";
    for (size_t k = 0; k + 1 < p.size(); ++k) {
      const double dt = p[k + 1].t - p[k].t;
      if (dt < -1e-12) err << "agent " << a << " time goes back; ";
      if (p[k].v == p[k + 1].v) continue;
      auto w = g.edgeWeight(p[k].v, p[k + 1].v);
      if (!w) {
        err << "agent " << a << " uses a non-edge; ";
        continue;
      }
      if (std::fabs(dt - *w / ag.speed) > 1e-6) err << "agent " << a << " wrong duration; ";
    }
    if (!p.empty()) horizon = std::max(horizon, p.back().t);
  }
  horizon += 1;
  for (size_t a = 0; a < plan.paths.size(); ++a)
    for (size_t b = a + 1; b < plan.paths.size(); ++b) {
      if (pr.agents[a].radius == 0 && pr.agents[b].radius == 0) {
        const std::string e = pointHeadwayCheck(plan.paths[a], plan.paths[b], headway, slack);
        if (!e.empty()) err << "agents " << a << " and " << b << ": " << e << "; ";
        continue;
      }
      const double R = pr.agents[a].radius + pr.agents[b].radius - slack;
      for (double t = 0; t <= horizon; t += step) {
        const SampledPos pa = sampleAt(g, plan.paths[a], t), pb = sampleAt(g, plan.paths[b], t);
        if (std::hypot(pa.x - pb.x, pa.y - pb.y) < R) {
          err << "agents " << a << " and " << b << " overlap at t=" << t << "; ";
          break;
        }
      }
    }
  return err.str();
}

}  // namespace mapf::testing
