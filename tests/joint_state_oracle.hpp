#pragma once
// The tests' own brute-force optimum of a discrete MAPF problem of point agents: Dijkstra over
// joint states (every agent's vertex and whether its path has ended), each joint step checked
// against the forbidden conflicts by a plain loop over the agents. Written for the tests: it
// shares no code with lib/solvers (joint-astar included) or lib/validate, so that every
// optimal solver, joint-astar too, is compared with an implementation of its own.
//
// Model (that of the validator, discrete_validator.hpp): agent i's path ends at a step T at
// its target; it is at its target from then on (stay-at-target) or present at T and gone
// after (disappear-at-target). Its cost is T; waiting at the target and finishing later is a
// different choice in the search. A plan whose agents finish at their first arrival of the
// trailing run is never worse (an agent that is present longer only forbids more), so the
// least cost found is the paper's optimum under each objective: sum of costs (each step costs
// the agents whose paths go on), makespan (each step costs 1) and fuel (each move costs 1).
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include <mapf/model/problem.hpp>

namespace mapf::test {

struct BruteForceResult {
  enum Status { Solved, Infeasible, TooLarge } status = TooLarge;
  long long cost = 0;    ///< the optimum, when Solved
  long long states = 0;  ///< joint states stored
};

namespace joint_detail {

// Agent status in a joint state: its path goes on; its path ended at this step (present now,
// gone after, under disappear-at-target; at its target for ever under stay-at-target); gone.
enum Status : std::uint8_t { Active = 0, Ended = 1, Gone = 2 };

// Whether the step from positions u (step t) to v (step t + 1) has a forbidden conflict;
// -1 is an absent agent.
inline bool forbiddenStep(const std::vector<int>& u, const std::vector<int>& v,
                          const ConflictSet& f) {
  const int n = int(u.size());
  auto moved = [&](int i) { return u[i] != -1 && v[i] != -1 && u[i] != v[i]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      if (f.forbids(ConflictKind::Vertex) && v[i] != -1 && v[i] == v[j]) return true;
      if (f.forbids(ConflictKind::Edge) && moved(i) && moved(j) && u[i] == u[j] && v[i] == v[j])
        return true;
      if (f.forbids(ConflictKind::Following) && moved(i) && u[j] != -1 && v[i] == u[j]) return true;
      if (f.forbids(ConflictKind::Swapping) && moved(i) && moved(j) && u[i] == v[j] && v[i] == u[j])
        return true;
    }
  if (f.forbids(ConflictKind::Cycle)) {
    // i -> j when i moves into the vertex j left. A cycle of this digraph walks a closed
    // walk of moves: a rotation (a cycle conflict) or a swap (forbidden with cycles too).
    bool reach[8][8] = {};
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) reach[i][j] = i != j && moved(i) && moved(j) && v[i] == u[j];
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) reach[i][j] = reach[i][j] || (reach[i][k] && reach[k][j]);
    for (int i = 0; i < n; ++i)
      if (reach[i][i]) return true;
  }
  return false;
}

}  // namespace joint_detail

/// The optimum of `problem` (point agents) under its rules, or Infeasible, or TooLarge when
/// more than `maxStates` joint states would be stored, more than 6 agents or 256 vertices (a
/// joint state is packed in 64 bits).
inline BruteForceResult bruteForceOptimum(const Problem& problem, long long maxStates) {
  using namespace joint_detail;
  const int n = problem.numAgents();
  const Graph& g = problem.g();
  const Rules& rules = problem.rules;
  const bool stay = rules.atTarget == AtTarget::Stay;
  BruteForceResult out;
  if (n > 6 || g.numVertices() > 256) return out;
  // A state: per agent (vertex, status), packed 8 + 2 bits.
  using Key = std::uint64_t;
  auto pack = [&](const std::vector<int>& pos, const std::vector<int>& st) {
    Key k = 0;
    for (int i = 0; i < n; ++i) k = (k << 10) | (Key(pos[i]) << 2) | Key(st[i]);
    return k;
  };
  auto unpack = [&](Key k, std::vector<int>& pos, std::vector<int>& st) {
    for (int i = n - 1; i >= 0; --i) {
      st[i] = int(k & 3);
      pos[i] = int((k >> 2) & 255);
      k >>= 10;
    }
  };
  // Where each agent is at the state's step (-1: absent).
  auto presentAt = [&](const std::vector<int>& pos, const std::vector<int>& st) {
    std::vector<int> at(n);
    for (int i = 0; i < n; ++i) at[i] = st[i] == Gone ? -1 : pos[i];
    return at;
  };

  std::unordered_map<Key, long long> best;
  using Item = std::pair<long long, Key>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  std::vector<int> pos(n), st(n);
  for (int i = 0; i < n; ++i) pos[i] = problem.agents[i].start;
  const std::vector<int> none(n, -1);
  if (forbiddenStep(none, pos, rules.forbidden)) {  // vertex conflicts at step 0
    out.status = BruteForceResult::Infeasible;
    return out;
  }
  // At step 0 an agent at its target may already have ended.
  for (unsigned ended = 0; ended < (1u << n); ++ended) {
    bool ok = true;
    for (int i = 0; i < n; ++i) {
      st[i] = (ended >> i) & 1 ? Ended : Active;
      ok = ok && (st[i] == Active || pos[i] == problem.agents[i].goal);
    }
    if (ok && best.emplace(pack(pos, st), 0).second) open.push({0, pack(pos, st)});
  }

  std::vector<int> nextPos(n), nextSt(n), choice(n);
  std::vector<std::vector<int>> options(n);
  while (!open.empty()) {
    const auto [cost, key] = open.top();
    open.pop();
    if (best[key] < cost) continue;
    unpack(key, pos, st);
    bool done = true;
    for (int i = 0; i < n; ++i) done = done && st[i] != Active;
    if (done) {
      out.status = BruteForceResult::Solved;
      out.cost = cost;
      out.states = static_cast<long long>(best.size());
      return out;
    }
    const std::vector<int> before = presentAt(pos, st);
    // Each active agent waits or moves, then (at its target) goes on or ends; an ended agent
    // stays at its target (stay) or is gone (disappear).
    for (int i = 0; i < n; ++i) {
      options[i].clear();
      if (st[i] != Active) continue;
      options[i].push_back(pos[i]);
      for (const Edge& e : g.neighbors(pos[i])) options[i].push_back(e.to);
    }
    // An odometer over (option, ends-here) of every active agent.
    std::fill(choice.begin(), choice.end(), 0);
    while (true) {
      bool ok = true;
      long long stepCost = 0;
      for (int i = 0; i < n && ok; ++i) {
        if (st[i] != Active) {
          nextPos[i] = pos[i];
          nextSt[i] = stay ? Ended : Gone;
          continue;
        }
        nextPos[i] = options[i][choice[i] / 2];
        const bool ends = choice[i] % 2;
        ok = !ends || nextPos[i] == problem.agents[i].goal;
        nextSt[i] = ends ? Ended : Active;
        if (rules.objective == Objective::SumOfCosts) stepCost += 1;
        if (rules.objective == Objective::SumOfFuel) stepCost += nextPos[i] != pos[i];
      }
      if (rules.objective == Objective::Makespan) stepCost = 1;
      if (ok && !forbiddenStep(before, presentAt(nextPos, nextSt), rules.forbidden)) {
        const Key k = pack(nextPos, nextSt);
        auto it = best.find(k);
        if (it == best.end() || it->second > cost + stepCost) {
          best[k] = cost + stepCost;
          open.push({cost + stepCost, k});
          if (static_cast<long long>(best.size()) > maxStates) {
            out.status = BruteForceResult::TooLarge;
            out.states = static_cast<long long>(best.size());
            return out;
          }
        }
      }
      int k = 0;
      while (k < n && (st[k] != Active || ++choice[k] == 2 * int(options[k].size()))) {
        choice[k] = 0;
        ++k;
      }
      if (k == n) break;
    }
  }
  out.status = BruteForceResult::Infeasible;
  out.states = static_cast<long long>(best.size());
  return out;
}

}  // namespace mapf::test
