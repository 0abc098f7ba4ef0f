#include <mapf/validate/rotation_cycles.hpp>

#include <algorithm>
#include <deque>

namespace mapf {

namespace {

// The moves as a graph on the vertices agents leave, indexed 0..n-1 in increasing vertex id.
struct MoveGraph {
  std::vector<VertexId> vertex;           // node -> vertex id
  std::vector<std::vector<int>> out, in;  // node -> successor / predecessor nodes
};

MoveGraph buildMoveGraph(std::vector<std::pair<VertexId, VertexId>> moves) {
  std::sort(moves.begin(), moves.end());
  moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
  MoveGraph g;
  for (const auto& m : moves)
    if (g.vertex.empty() || g.vertex.back() != m.first) g.vertex.push_back(m.first);
  g.out.resize(g.vertex.size());
  g.in.resize(g.vertex.size());
  auto node = [&](VertexId v) {
    auto it = std::lower_bound(g.vertex.begin(), g.vertex.end(), v);
    return it != g.vertex.end() && *it == v ? int(it - g.vertex.begin()) : -1;
  };
  for (const auto& m : moves) {
    const int a = node(m.first), b = node(m.second);
    if (b < 0) continue;  // nobody leaves m.second, so this move closes no cycle
    g.out[a].push_back(b);
    g.in[b].push_back(a);
  }
  return g;
}

// Removes, one after the other, nodes without a live successor or predecessor: no cycle
// passes through them. Returns which nodes are left; `outDeg`/`inDeg` count live neighbours.
std::vector<bool> peel(const MoveGraph& g, std::vector<int>& outDeg, std::vector<int>& inDeg) {
  const int n = int(g.vertex.size());
  std::vector<bool> live(n, true);
  std::deque<int> dead;
  for (int a = 0; a < n; ++a) {
    outDeg[a] = int(g.out[a].size());
    inDeg[a] = int(g.in[a].size());
    if (outDeg[a] == 0 || inDeg[a] == 0) {
      live[a] = false;
      dead.push_back(a);
    }
  }
  auto lower = [&](int b, int& deg) {
    if (live[b] && --deg == 0) {
      live[b] = false;
      dead.push_back(b);
    }
  };
  while (!dead.empty()) {
    const int a = dead.front();
    dead.pop_front();
    for (int b : g.out[a]) lower(b, inDeg[b]);
    for (int b : g.in[a]) lower(b, outDeg[b]);
  }
  return live;
}

int liveSuccessor(const MoveGraph& g, const std::vector<bool>& live, int a) {
  for (int b : g.out[a])
    if (live[b]) return b;
  return -1;
}

}  // namespace

RotationSearch findRotations(std::vector<std::pair<VertexId, VertexId>> moves, long long budget) {
  const MoveGraph g = buildMoveGraph(std::move(moves));
  const int n = int(g.vertex.size());
  std::vector<int> outDeg(n), inDeg(n);
  const std::vector<bool> live = peel(g, outDeg, inDeg);

  // Isolated cycles: every node on them has one live move out and one in. Walk each once.
  enum State { Unseen, Done, Shared };
  std::vector<State> state(n, Unseen);
  std::vector<std::vector<int>> found;
  for (int s = 0; s < n; ++s) {
    if (!live[s] || state[s] != Unseen) continue;
    std::vector<int> walk;
    int a = s;
    while (a >= 0 && state[a] == Unseen && outDeg[a] == 1 && inDeg[a] == 1) {
      state[a] = Done;
      walk.push_back(a);
      a = liveSuccessor(g, live, a);
    }
    if (a == s) {
      if (walk.size() >= 3) found.push_back(walk);
    } else {  // the walk ran into a vertex with several moves: leave it to the search below
      for (int b : walk) state[b] = Shared;
      if (a >= 0 && state[a] == Unseen) state[a] = Shared;
    }
  }
  for (int a = 0; a < n; ++a)
    if (live[a] && state[a] == Unseen) state[a] = Shared;

  // Shared part: every simple cycle, found once from its smallest node s by a depth-first
  // search through larger shared nodes.
  RotationSearch result;
  std::vector<bool> onPath(n, false);
  for (int s = 0; s < n && result.complete; ++s) {
    if (state[s] != Shared) continue;
    std::vector<int> path{s};
    std::vector<size_t> nextEdge{0};
    onPath[s] = true;
    while (!path.empty()) {
      if (--budget < 0) {
        result.complete = false;
        break;
      }
      const int a = path.back();
      if (nextEdge.back() == g.out[a].size()) {
        onPath[a] = false;
        path.pop_back();
        nextEdge.pop_back();
        continue;
      }
      const int b = g.out[a][nextEdge.back()++];
      if (b == s && path.size() >= 3) found.push_back(path);
      if (b > s && state[b] == Shared && !onPath[b]) {
        onPath[b] = true;
        path.push_back(b);
        nextEdge.push_back(0);
      }
    }
    for (int a : path) onPath[a] = false;
  }

  // Isolated walks start wherever the scan met them; rotate each to its smallest node.
  for (std::vector<int>& c : found) {
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    std::vector<VertexId> cycle;
    for (int a : c) cycle.push_back(g.vertex[a]);
    result.cycles.push_back(std::move(cycle));
  }
  std::sort(result.cycles.begin(), result.cycles.end());
  return result;
}

}  // namespace mapf
