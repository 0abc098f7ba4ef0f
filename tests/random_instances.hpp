#pragma once
// Small random grid instances for the solvers' differential tests (fixed seeds).
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include <mapf/model/problem.hpp>

namespace mapf::test {

/// A width x height 4-neighbour grid with `obstacles` random blocked cells and `agents`
/// agents with distinct random sources and distinct random targets among the free cells.
inline Problem randomGridProblem(std::mt19937& rng, int width, int height, int obstacles,
                                 int agents, Rules rules) {
  GridMap map(width, height);
  std::vector<int> cells(width * height);
  for (int k = 0; k < width * height; ++k) cells[k] = k;
  std::shuffle(cells.begin(), cells.end(), rng);
  for (int k = 0; k < obstacles; ++k) map.setBlocked(cells[k] % width, cells[k] / width, true);
  auto grid = std::make_shared<const Grid>(map, 4);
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
