#include <mapf/continuous/agent_graph.hpp>

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

#include <mapf/continuous/disc_motion.hpp>

namespace mapf {

double pointCellDistance(double px, double py, int cx, int cy) {
  const double dx = std::max({cx - 0.5 - px, 0.0, px - (cx + 0.5)});
  const double dy = std::max({cy - 0.5 - py, 0.0, py - (cy + 0.5)});
  return std::sqrt(dx * dx + dy * dy);
}

namespace {

double pointSegmentDistance(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = x0 + t * dx - px, ey = y0 + t * dy - py;
  return std::sqrt(ex * ex + ey * ey);
}

// Closed segment against the closed box [xlo, xhi] x [ylo, yhi] (Liang-Barsky clipping).
bool segmentMeetsBox(double x0, double y0, double x1, double y1, double xlo, double ylo,
                     double xhi, double yhi) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  auto clip = [&](double p, double q) {  // p * t <= q
    if (p == 0) return q >= 0;
    const double r = q / p;
    if (p < 0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  return clip(-dx, x0 - xlo) && clip(dx, xhi - x0) && clip(-dy, y0 - ylo) &&
         clip(dy, yhi - y0) && t0 <= t1;
}

}  // namespace

double segmentCellDistance(double x0, double y0, double x1, double y1, int cx, int cy) {
  const double xlo = cx - 0.5, xhi = cx + 0.5, ylo = cy - 0.5, yhi = cy + 0.5;
  if (segmentMeetsBox(x0, y0, x1, y1, xlo, ylo, xhi, yhi)) return 0;
  // Disjoint convex sets: the closest pair has a vertex of one of them.
  double d = std::min(pointCellDistance(x0, y0, cx, cy), pointCellDistance(x1, y1, cx, cy));
  for (double x : {xlo, xhi})
    for (double y : {ylo, yhi}) d = std::min(d, pointSegmentDistance(x, y, x0, y0, x1, y1));
  return d;
}

namespace {

// Distance from the centre of cell c (on the map) to the nearest cell outside the map, which
// counts as blocked. A disc reaching farther is not clear; testing this first also keeps the
// cell scans below within the map, however large the radius.
double borderDistance(const GridMap& map, Cell c) {
  return std::min({c.x + 0.5, map.width() - 0.5 - c.x, c.y + 0.5, map.height() - 0.5 - c.y});
}

}  // namespace

bool discClear(const GridMap& map, Cell c, double r) {
  if (map.blocked(c.x, c.y)) return false;
  if (borderDistance(map, c) < r - kOverlapTolerance) return false;
  const int reach = static_cast<int>(std::ceil(r + 0.5));
  for (int y = c.y - reach; y <= c.y + reach; ++y)
    for (int x = c.x - reach; x <= c.x + reach; ++x)
      if (map.blocked(x, y) && pointCellDistance(c.x, c.y, x, y) < r - kOverlapTolerance)
        return false;
  return true;
}

bool sweptDiscClear(const GridMap& map, Cell a, Cell b, double r) {
  if (std::min(borderDistance(map, a), borderDistance(map, b)) < r - kOverlapTolerance)
    return false;
  const int reach = static_cast<int>(std::ceil(r + 0.5));
  const int xlo = std::min(a.x, b.x) - reach, xhi = std::max(a.x, b.x) + reach;
  const int ylo = std::min(a.y, b.y) - reach, yhi = std::max(a.y, b.y) + reach;
  for (int y = ylo; y <= yhi; ++y)
    for (int x = xlo; x <= xhi; ++x)
      if (map.blocked(x, y) &&
          segmentCellDistance(a.x, a.y, b.x, b.y, x, y) < r - kOverlapTolerance)
        return false;
  return true;
}

AgentGraph::AgentGraph(const Problem& problem, double radius, const Deadline& deadline)
    : AgentGraph(
          problem,
          [&problem, radius](Cell a, Cell b) {
            if (!(radius > 0)) return true;
            const GridMap& map = problem.grid->map();
            return a == b ? discClear(map, a, radius) : sweptDiscClear(map, a, b, radius);
          },
          radius, deadline) {}

AgentGraph::AgentGraph(const Problem& problem, const std::function<bool(Cell, Cell)>& clear,
                       double radius, const Deadline& deadline)
    : radius_(radius) {
  const Graph& g = problem.g();
  const int n = g.numVertices();
  const Grid* grid = problem.grid.get();
  vertexOk_.assign(n, 1);
  // A large footprint's clear() scans many cells: the deadline is checked every 64 vertices;
  // when it expires the graph is left without edges beyond (the caller reports the timeout).
  bool stopped = false;
  auto late = [&](VertexId v) {
    return stopped || (stopped = (v & 63) == 0 && deadline.expired());
  };
  if (grid)
    for (VertexId v = 0; v < n; ++v)
      vertexOk_[v] = !late(v) && clear(grid->cellOf(v), grid->cellOf(v));
  offset_.assign(n + 1, 0);
  std::vector<int> inDegree(n + 1, 0);
  for (VertexId v = 0; v < n; ++v) {
    if (vertexOk_[v] && !late(v))
      for (const Edge& e : g.neighbors(v)) {
        if (!vertexOk_[e.to]) continue;
        if (grid && !clear(grid->cellOf(v), grid->cellOf(e.to))) continue;
        to_.push_back(e.to);
        weight_.push_back(e.weight);
        ++inDegree[e.to + 1];
      }
    offset_[v + 1] = static_cast<int>(to_.size());
  }
  complete_ = !stopped;
  // Reverse CSR.
  for (int v = 0; v < n; ++v) inDegree[v + 1] += inDegree[v];
  rOffset_ = inDegree;
  rFrom_.assign(to_.size(), 0);
  rWeight_.assign(to_.size(), 0);
  std::vector<int> fill(rOffset_.begin(), rOffset_.end() - 1);
  for (VertexId v = 0; v < n; ++v)
    for (int e = offset_[v]; e < offset_[v + 1]; ++e) {
      const int slot = fill[to_[e]]++;
      rFrom_[slot] = v;
      rWeight_[slot] = weight_[e];
    }
}

std::vector<double> AgentGraph::distancesTo(VertexId goal) const {
  // (One Dijkstra search; callers building many check their deadline between them.)
  std::vector<double> dist(numVertices(), kInf);
  if (goal < 0 || goal >= numVertices() || !usable(goal)) return dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[goal] = 0;
  open.push({0, goal});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[v]) continue;
    for (int e = rOffset_[v]; e < rOffset_[v + 1]; ++e) {
      const int u = rFrom_[e];
      const double nd = d + rWeight_[e];
      if (nd < dist[u]) {
        dist[u] = nd;
        open.push({nd, u});
      }
    }
  }
  return dist;
}

}  // namespace mapf
