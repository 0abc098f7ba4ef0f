#pragma once
// Test-only checks of continuous plans that share no code with the solver's conflict code:
// positions are sampled densely in time and compared with the radii.
#include <cmath>
#include <sstream>
#include <string>

#include <mapf/model/plan.hpp>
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

/// Empty when the plan is valid: paths start at the sources at t = 0, end at the targets,
/// every move is an edge taking weight / speed, and no two discs overlap by more than
/// `slack` at any sample time (every `step`, until 1 after the last arrival).
inline std::string densePlanCheck(const Problem& pr, const Plan& plan, double step = 1e-3,
                                  double slack = 1e-6) {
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
