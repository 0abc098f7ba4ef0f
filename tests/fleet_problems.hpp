#pragma once
// Problems the continuous-time fleet tests (sipp-pp, sipp-lns, the soft SIPP) build: the first
// agents of a bundled MovingAI scenario as discs, and small hand-made roadmaps.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io_test_util.hpp"
#include <mapf/io/grid_problem.hpp>
#include <mapf/model/problem.hpp>

namespace mapf::testing {

/// The first `agents` agents of a bundled scenario on a 2^k-neighbour grid, discs of radius r.
inline Problem movingAi(const std::string& map, const std::string& scen, int agents, int k,
                        double r) {
  Problem p = loadGridProblem(benchmarkData("movingai/maps/" + map),
                              benchmarkData("movingai/scen-random/" + scen), agents, k);
  for (Agent& a : p.agents) a.radius = r;
  return p;
}

/// A 2D roadmap from points and undirected edges (Euclidean weights).
inline Problem roadmap(const std::vector<Point>& points,
                       const std::vector<std::pair<int, int>>& edges, std::vector<Agent> agents) {
  auto g = std::make_shared<Graph>(2);
  for (const Point& q : points) g->addVertex(q);
  for (auto [a, b] : edges) {
    g->addEdge(a, b);
    g->addEdge(b, a);
  }
  return makeGraphProblem(g, std::move(agents));
}

}  // namespace mapf::testing
