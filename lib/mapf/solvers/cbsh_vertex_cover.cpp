#include <mapf/solvers/cbsh_vertex_cover.hpp>

#include <algorithm>
#include <functional>
#include <tuple>

namespace mapf {

namespace {

// A lower bound: the weights of disjoint edges, heaviest first (each needs its own cover).
int matchingBound(const std::vector<int>& nodes, const std::vector<std::vector<int>>& w) {
  std::vector<std::tuple<int, int, int>> es;
  for (size_t i = 0; i < nodes.size(); ++i)
    for (size_t j = i + 1; j < nodes.size(); ++j)
      if (w[i][j] > 0) es.emplace_back(w[i][j], static_cast<int>(i), static_cast<int>(j));
  std::sort(es.rbegin(), es.rend());
  std::vector<char> used(nodes.size(), 0);
  int sum = 0;
  for (auto [wt, i, j] : es)
    if (!used[i] && !used[j]) {
      used[i] = used[j] = 1;
      sum += wt;
    }
  return sum;
}

// Exact cover of one component (local indices), or -1 when over budget. `closing[i]`: the
// triples whose highest local index is i, as the other two indices.
int componentCover(const std::vector<std::vector<int>>& w,
                   const std::vector<std::vector<std::pair<int, int>>>& closing, long long budget) {
  const int n = static_cast<int>(w.size());
  std::vector<int> maxW(n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) maxW[i] = std::max(maxW[i], w[i][j]);
  for (int i = 0; i < n; ++i)  // x_i = 1 on a triple's members covers it
    for (auto [j, k] : closing[i]) maxW[i] = maxW[j] = maxW[k] = std::max({maxW[i], maxW[j], maxW[k], 1});
  std::vector<int> x(n, 0);
  int best = 0;
  for (int i = 0; i < n; ++i) best += maxW[i];  // x = maxW is a cover
  long long steps = 0;
  std::function<bool(int, int)> assign = [&](int i, int sum) {
    if (++steps > budget) return false;
    if (sum >= best) return true;
    if (i == n) {
      best = sum;
      return true;
    }
    int low = 0;  // what the earlier neighbours still need from i
    for (int j = 0; j < i; ++j)
      if (w[i][j] > 0) low = std::max(low, w[i][j] - x[j]);
    for (auto [j, k] : closing[i]) low = std::max(low, 1 - x[j] - x[k]);
    for (int v = low; v <= maxW[i]; ++v) {
      x[i] = v;
      if (!assign(i + 1, sum + v)) return false;
    }
    return true;
  };
  return assign(0, 0) ? best : -1;
}

}  // namespace

int minWeightedVertexCover(int numNodes, const std::vector<WeightedEdge>& edges, long long budget,
                           const std::vector<TripleEdge>& triples) {
  std::vector<std::vector<std::pair<int, int>>> adj(numNodes);
  for (const WeightedEdge& e : edges) {
    adj[e.a].push_back({e.b, e.weight});
    adj[e.b].push_back({e.a, e.weight});
  }
  // A triple joins its nodes' components (weight-0 adjacency: no pairwise need).
  for (const TripleEdge& e : triples) {
    adj[e.a].push_back({e.b, 0});
    adj[e.b].push_back({e.c, 0});
    adj[e.c].push_back({e.a, 0});
  }
  std::vector<int> comp(numNodes, -1);
  int total = 0;
  for (int s = 0; s < numNodes; ++s) {
    if (comp[s] != -1 || adj[s].empty()) continue;
    std::vector<int> nodes{s};
    comp[s] = s;
    for (size_t k = 0; k < nodes.size(); ++k)
      for (auto [u, wt] : adj[nodes[k]])
        if (comp[u] == -1) {
          comp[u] = s;
          nodes.push_back(u);
        }
    // most-connected first: tighter lower bounds early in the branch and bound
    std::sort(nodes.begin(), nodes.end(),
              [&](int a, int b) { return adj[a].size() > adj[b].size(); });
    std::vector<int> local(numNodes, -1);
    for (size_t k = 0; k < nodes.size(); ++k) local[nodes[k]] = static_cast<int>(k);
    std::vector<std::vector<int>> w(nodes.size(), std::vector<int>(nodes.size(), 0));
    for (int v : nodes)
      for (auto [u, wt] : adj[v])
        w[local[v]][local[u]] = std::max(w[local[v]][local[u]], wt);
    std::vector<std::vector<std::pair<int, int>>> closing(nodes.size());
    for (const TripleEdge& e : triples) {
      if (comp[e.a] != s) continue;
      int l[3] = {local[e.a], local[e.b], local[e.c]};
      std::sort(l, l + 3);
      closing[l[2]].push_back({l[0], l[1]});
    }
    const int exact = componentCover(w, closing, budget);
    total += exact >= 0 ? exact : matchingBound(nodes, w);
  }
  return total;
}

}  // namespace mapf
