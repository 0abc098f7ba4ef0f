#pragma once
// Random small continuous-time cases for the validators' property tests (fixed seeds): a
// graph (a lattice with diagonals, a random roadmap, in 2D or 3D, or a grid with obstacles),
// agents with bodies (sampled_geometry.hpp) and speeds, and a plan of random walks with waits;
// then, by `mode`, one corruption of the plan:
//   none     the plan as generated (walks kept apart, mostly, by the sampled check)
//   shadow   agent 0 repeats agent 1's path a little later (same speed)
//   headon   agent 0 runs agent 1's path backwards
//   onto     agent 0 goes on to a vertex agent 1 passes and rests there
//   delay    agent 0 waits a while at one of its waypoints (the rest shifted in time)
//   obstacle (grids) agent 0, made a disc of radius 0.55-0.8, goes on to rest beside a blocked
//            cell (or the map's border), which its disc then overlaps
//   teleport one waypoint of agent 0 moved to another vertex (times kept)
//   timing   one move of agent 0 made faster or slower (the rest shifted)
//   offgraph one waypoint of agent 0 names no vertex
// For the first six the problem's sources and targets are the corrupted plan's ends, so the
// plan keeps to the graph and only its collisions (and blocked cells) change; for the others
// they are the generated plan's, so the plan has path errors too.
#include <algorithm>
#include <functional>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>

#include "sampled_geometry.hpp"
#include "sampled_plan_check.hpp"

namespace mapf::test {

inline const std::vector<std::string>& corruptionModes() {
  static const std::vector<std::string> modes = {
      "none", "shadow", "headon", "onto", "delay", "obstacle", "teleport", "timing", "offgraph"};
  return modes;
}

struct ContinuousCase {
  Problem problem;
  Plan plan;
  std::vector<Body> bodies;
  std::string graphKind;
};

namespace cases_detail {

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int integer(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
// A number of the shape texts (k / 100).
inline double hundredths(std::mt19937& rng, double lo, double hi) {
  return std::round(uniform(rng, lo, hi) * 100) / 100;
}

// {0, 1, 2}^dimension, every two points at Chebyshev distance 1 joined both ways: diagonals
// cross in the faces (and through the cubes in 3D), so point agents meet off the vertices.
inline std::shared_ptr<Graph> lattice(int dimension) {
  auto g = std::make_shared<Graph>(dimension);
  const int n = dimension == 3 ? 27 : 9;
  for (int k = 0; k < n; ++k) g->addVertex(Point{double(k % 3), double(k / 3 % 3), double(k / 9)});
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v) {
      const Point a = g->position(u), b = g->position(v);
      const double far = std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
      if (far == 1) g->addEdge(u, v);
    }
  return g;
}

// Seven random points in [0, 5]^dimension, every two joined both ways.
inline std::shared_ptr<Graph> roadmap(std::mt19937& rng, int dimension) {
  auto g = std::make_shared<Graph>(dimension);
  for (int k = 0; k < 7; ++k)
    g->addVertex(
        Point{uniform(rng, 0, 5), uniform(rng, 0, 5), dimension == 3 ? uniform(rng, 0, 5) : 0});
  for (int u = 0; u < 7; ++u)
    for (int v = 0; v < 7; ++v)
      if (u != v) g->addEdge(u, v);
  return g;
}

inline std::shared_ptr<const Grid> grid(std::mt19937& rng) {
  GridMap map(7, 6);
  for (int k = 0; k < 7; ++k) map.setBlocked(integer(rng, 0, 6), integer(rng, 0, 5), true);
  return std::make_shared<const Grid>(map, 8 << integer(rng, 0, 2));  // 8, 16 or 32
}

// A random walk of 1-5 moves from a random vertex, with waits, timed at `speed`.
inline TimedPath randomWalk(std::mt19937& rng, const Graph& g, double speed) {
  VertexId v = integer(rng, 0, g.numVertices() - 1);
  while (g.neighbors(v).empty()) v = integer(rng, 0, g.numVertices() - 1);
  TimedPath path{{0, v}};
  for (int moves = integer(rng, 1, 5); moves > 0; --moves) {
    if (integer(rng, 0, 3) == 0) path.push_back({path.back().t + hundredths(rng, 0.1, 1.5), v});
    const auto& out = g.neighbors(v);
    if (out.empty()) break;
    const Edge e = out[integer(rng, 0, int(out.size()) - 1)];
    path.push_back({path.back().t + e.weight / speed, e.to});
    v = e.to;
  }
  return path;
}

// The path's waypoints after k shifted by dt.
inline void shiftAfter(TimedPath& path, size_t k, double dt) {
  for (size_t m = k + 1; m < path.size(); ++m) path[m].t += dt;
}

// Agent 0 goes on from its last vertex to `to` along fewest edges, timed at `speed`.
inline void extendTo(TimedPath& path, const Graph& g, VertexId to, double speed) {
  std::vector<VertexId> parent(g.numVertices(), kNoVertex);
  std::queue<VertexId> open;
  const VertexId from = path.back().v;
  parent[from] = from;
  open.push(from);
  while (!open.empty()) {
    const VertexId u = open.front();
    open.pop();
    for (const Edge& e : g.neighbors(u))
      if (parent[e.to] == kNoVertex) parent[e.to] = u, open.push(e.to);
  }
  if (parent[to] == kNoVertex) return;
  std::vector<VertexId> chain;
  for (VertexId v = to; v != from; v = parent[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  for (VertexId v : chain)
    path.push_back({path.back().t + *g.edgeWeight(path.back().v, v) / speed, v});
}

inline void corrupt(std::mt19937& rng, const std::string& mode, ContinuousCase& c) {
  Plan& plan = c.plan;
  TimedPath& p0 = plan.paths[0];
  const TimedPath& p1 = plan.paths[1];
  const Graph& g = c.problem.g();
  Agent& a0 = c.problem.agents[0];
  const double later = hundredths(rng, 0.05, 2);
  if (mode == "shadow") {
    a0.speed = c.problem.agents[1].speed;
    p0 = {{0, p1.front().v}};
    for (const Waypoint& w : p1) p0.push_back({w.t + later, w.v});
  } else if (mode == "headon") {
    a0.speed = c.problem.agents[1].speed;
    const double end = p1.back().t;
    p0 = {{0, p1.back().v}};
    for (auto w = p1.rbegin(); w != p1.rend(); ++w) p0.push_back({end - w->t + later, w->v});
  } else if (mode == "onto") {
    extendTo(p0, g, p1[integer(rng, 0, int(p1.size()) - 1)].v, a0.speed);
  } else if (mode == "delay") {
    const size_t k = integer(rng, 0, int(p0.size()) - 1);
    p0.insert(p0.begin() + k + 1, Waypoint{p0[k].t + later, p0[k].v});
    shiftAfter(p0, k + 1, later);
  } else if (mode == "obstacle" && c.problem.onGrid()) {
    const double r = hundredths(rng, 0.55, 0.8);
    c.bodies[0] = roundBody(r, 2, false);
    a0.shape.clear();
    a0.radius = r;
    const Grid& grid = *c.problem.grid;
    std::vector<VertexId> beside;  // vertices with a blocked (or outside) 4-neighbour cell
    for (VertexId v = 0; v < g.numVertices(); ++v) {
      const Cell cell = grid.cellOf(v);
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (grid.map().blocked(cell.x + dx, cell.y + dy)) {
          beside.push_back(v);
          break;
        }
    }
    extendTo(p0, g, beside[integer(rng, 0, int(beside.size()) - 1)], a0.speed);
    p0.push_back({p0.back().t + 1, p0.back().v});
  } else if (mode == "teleport") {
    const size_t k = integer(rng, 1, std::max(1, int(p0.size()) - 1));
    if (k >= p0.size()) p0.push_back({p0.back().t + 1, p0.back().v});
    VertexId v = integer(rng, 0, g.numVertices() - 1);
    if (v == p0[k].v) v = (v + 1) % g.numVertices();
    p0[k].v = v;
  } else if (mode == "timing") {
    for (size_t k = 1; k < p0.size(); ++k)
      if (p0[k].v != p0[k - 1].v) {
        const double dt = p0[k].t - p0[k - 1].t;
        const double f = integer(rng, 0, 1) ? uniform(rng, 0.5, 0.9) : uniform(rng, 1.1, 2);
        shiftAfter(p0, k - 1, dt * (f - 1));
        break;
      }
  } else if (mode == "offgraph") {
    p0[integer(rng, 0, int(p0.size()) - 1)].v =
        integer(rng, 0, 1) ? kNoVertex : g.numVertices() + 3;
  }
}

}  // namespace cases_detail

/// Which graphs: "lattice2", "lattice3", "roadmap2", "roadmap3", "grid".
inline const std::vector<std::string>& continuousGraphKinds() {
  static const std::vector<std::string> kinds = {"lattice2", "lattice3", "roadmap2", "roadmap3",
                                                 "grid"};
  return kinds;
}

/// A random case (see the top of this file). `makeBody(rng, dimension, i)` gives agent i's
/// body (its spec, when not empty, becomes Agent::shape and its bounding radius the radius;
/// else the body's radius is the agent's radius).
inline ContinuousCase randomContinuousCase(
    unsigned seed, const std::string& graphKind, const std::string& mode, bool stay,
    const std::function<Body(std::mt19937&, int, int)>& makeBody,
    const std::function<double(const Body&)>& boundingRadius) {
  using namespace cases_detail;
  std::mt19937 rng(seed);
  ContinuousCase c;
  c.graphKind = graphKind;
  Rules rules;
  rules.atTarget = stay ? AtTarget::Stay : AtTarget::Disappear;
  if (graphKind == "grid") {
    c.problem = makeGridProblem(grid(rng), {}, rules);
  } else {
    const int dim = graphKind.back() == '3' ? 3 : 2;
    c.problem = makeGraphProblem(graphKind[0] == 'l' ? lattice(dim) : roadmap(rng, dim), {}, rules);
  }
  const Graph& g = c.problem.g();
  const int n = integer(rng, 3, 4);
  for (int i = 0; i < n; ++i) {
    Agent a;
    a.speed = integer(rng, 0, 2) ? 1 : hundredths(rng, 0.5, 2);
    const Body body = makeBody(rng, g.dimension(), i);
    a.shape = body.spec;
    a.radius = body.spec.empty() ? body.radius : boundingRadius(body);
    // Walks kept apart from the earlier ones by a coarse sampled check, when that is found.
    TimedPath path;
    for (int attempt = 0; attempt < 12; ++attempt) {
      path = randomWalk(rng, g, a.speed);
      const Track mine = trackOf(g, path, stay);
      bool apart = true;
      for (int j = 0; j < i && apart; ++j)
        apart = pairVerdict(body, mine, c.bodies[j], trackOf(g, c.plan.paths[j], stay), 0.01) ==
                Verdict::Free;
      if (apart) break;
    }
    a.start = path.front().v;
    a.goal = path.back().v;
    c.problem.agents.push_back(a);
    c.bodies.push_back(body);
    c.plan.paths.push_back(path);
  }
  corrupt(rng, mode, c);
  const bool keepsToTheGraph = mode == "none" || mode == "shadow" || mode == "headon" ||
                               mode == "onto" || mode == "delay" || mode == "obstacle";
  if (keepsToTheGraph)
    for (int i = 0; i < n; ++i) {
      c.problem.agents[i].start = c.plan.paths[i].front().v;
      c.problem.agents[i].goal = c.plan.paths[i].back().v;
    }
  return c;
}

}  // namespace mapf::test
