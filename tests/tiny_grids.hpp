#pragma once
// Hand-made grid problems for the solvers' tests, from rows of characters: '@' blocked,
// 'A'..'H' sources of agents 0..7, 'a'..'h' their targets, anything else free.
#include <memory>
#include <string>
#include <vector>

#include <mapf/model/problem.hpp>

namespace mapf::test {

inline Problem gridProblem(const std::vector<std::string>& rows, Rules rules = {}) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  GridMap map(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) map.setBlocked(x, y, rows[y][x] == '@');
  auto grid = std::make_shared<const Grid>(map, 4);
  std::vector<Agent> agents;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows[y][x];
      const bool source = c >= 'A' && c <= 'H', target = c >= 'a' && c <= 'h';
      if (!source && !target) continue;
      const int i = source ? c - 'A' : c - 'a';
      if (static_cast<int>(agents.size()) <= i) agents.resize(i + 1);
      (source ? agents[i].start : agents[i].goal) = grid->vertexAt(x, y);
    }
  return makeGridProblem(grid, agents, rules);
}

/// Overrides agent i's source and target with cells (for agents that share cells).
inline void setAgent(Problem& p, int i, int sx, int sy, int gx, int gy) {
  if (static_cast<int>(p.agents.size()) <= i) p.agents.resize(i + 1);
  p.agents[i].start = p.grid->vertexAt(sx, sy);
  p.agents[i].goal = p.grid->vertexAt(gx, gy);
}

inline Rules rulesOf(const std::string& forbid, AtTarget at = AtTarget::Stay,
                     Objective objective = Objective::SumOfCosts) {
  Rules r;
  r.forbidden = ConflictSet::parse(forbid);
  r.atTarget = at;
  r.objective = objective;
  return r;
}

}  // namespace mapf::test
