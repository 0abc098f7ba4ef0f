#pragma once
// Small random grid and roadmap instances for the solvers' differential tests (fixed seeds).
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include <mapf/model/problem.hpp>

namespace mapf::test {

/// A width x height grid (4, 8, 16 or 32 neighbours) with `obstacles` random blocked cells and
/// `agents` agents with distinct random sources and distinct random targets among the free
/// cells.
inline Problem randomGridProblem(std::mt19937& rng, int width, int height, int obstacles,
                                 int agents, Rules rules, int neighborhood = 4) {
  GridMap map(width, height);
  std::vector<int> cells(width * height);
  for (int k = 0; k < width * height; ++k) cells[k] = k;
  std::shuffle(cells.begin(), cells.end(), rng);
  for (int k = 0; k < obstacles; ++k) map.setBlocked(cells[k] % width, cells[k] / width, true);
  auto grid = std::make_shared<const Grid>(map, neighborhood);
  const int free = grid->graph().numVertices();
  std::vector<VertexId> starts(free), goals(free);
  for (int v = 0; v < free; ++v) starts[v] = goals[v] = v;
  std::shuffle(starts.begin(), starts.end(), rng);
  std::shuffle(goals.begin(), goals.end(), rng);
  std::vector<Agent> list;
  for (int i = 0; i < agents && i < free; ++i) {
    Agent a;
    a.start = starts[i];
    a.goal = goals[i];
    list.push_back(a);
  }
  return makeGridProblem(grid, list, rules);
}

/// A roadmap of `vertices` random points in [0, size]^2 (and z in [0, size] when `dimension`
/// is 3): a random spanning tree plus `extraEdges` random edges, each both ways (or, with
/// probability `oneWay`, one way only), weighted by their lengths; `agents` agents with
/// distinct random sources and distinct random targets.
inline Problem randomRoadmapProblem(std::mt19937& rng, int vertices, int extraEdges, int agents,
                                    Rules rules, int dimension = 2, double size = 4,
                                    double oneWay = 0) {
  auto g = std::make_shared<Graph>(dimension);
  std::uniform_real_distribution<double> coord(0, size), coin(0, 1);
  for (int v = 0; v < vertices; ++v)
    g->addVertex(Point{coord(rng), coord(rng), dimension == 3 ? coord(rng) : 0});
  auto connect = [&](VertexId u, VertexId v) {
    if (u == v) return;
    const bool forward = coin(rng) >= oneWay / 2, backward = coin(rng) >= oneWay / 2;
    if (forward || !backward) g->addEdge(u, v);
    if (backward || !forward) g->addEdge(v, u);
  };
  for (VertexId v = 1; v < vertices; ++v) connect(v, VertexId(rng() % v));
  for (int k = 0; k < extraEdges; ++k)
    connect(VertexId(rng() % vertices), VertexId(rng() % vertices));
  std::vector<VertexId> starts(vertices), goals(vertices);
  for (int v = 0; v < vertices; ++v) starts[v] = goals[v] = v;
  std::shuffle(starts.begin(), starts.end(), rng);
  std::shuffle(goals.begin(), goals.end(), rng);
  std::vector<Agent> list;
  for (int i = 0; i < agents && i < vertices; ++i) {
    Agent a;
    a.start = starts[i];
    a.goal = goals[i];
    list.push_back(a);
  }
  return makeGraphProblem(g, list, rules);
}

/// Every forbidden-conflict set closed under the paper's dominance relations (12 sets).
inline std::vector<ConflictSet> allClosedConflictSets() {
  std::vector<std::vector<ConflictKind>> vertexPart = {
      {}, {ConflictKind::Edge}, {ConflictKind::Vertex}};
  std::vector<std::vector<ConflictKind>> movePart = {
      {}, {ConflictKind::Swapping}, {ConflictKind::Cycle}, {ConflictKind::Following}};
  std::vector<ConflictSet> out;
  for (const auto& a : vertexPart)
    for (const auto& b : movePart) {
      std::vector<ConflictKind> k = a;
      k.insert(k.end(), b.begin(), b.end());
      out.push_back(ConflictSet::of(k));
    }
  return out;
}

}  // namespace mapf::test
