#include <mapf/model/grid.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mapf {

int GridMap::numPassable() const {
  int n = 0;
  for (char b : blocked_) n += b ? 0 : 1;
  return n;
}

bool validNeighborhood(int neighborhood) {
  return neighborhood == 4 || neighborhood == 8 || neighborhood == 16 || neighborhood == 32;
}

std::vector<Cell> moveSet(int neighborhood) {
  if (!validNeighborhood(neighborhood))
    throw std::invalid_argument("neighborhood must be 4, 8, 16 or 32");
  // Primitive moves of each ring: k = 2 straight, k = 3 diagonal, k = 4 knight (1,2),
  // k = 5 (1,3) and (2,3). Each is taken in all its sign/axis variants.
  std::vector<Cell> primitives = {{1, 0}};
  if (neighborhood >= 8) primitives.push_back({1, 1});
  if (neighborhood >= 16) primitives.push_back({1, 2});
  if (neighborhood >= 32) {
    primitives.push_back({1, 3});
    primitives.push_back({2, 3});
  }
  std::vector<Cell> moves;
  for (Cell p : primitives) {
    for (int swap = 0; swap < 2; ++swap) {
      int a = swap ? p.y : p.x, b = swap ? p.x : p.y;
      for (int sa : {1, -1})
        for (int sb : {1, -1}) {
          Cell m{sa * a, sb * b};
          if (std::find(moves.begin(), moves.end(), m) == moves.end()) moves.push_back(m);
        }
    }
  }
  return moves;
}

namespace {

// Closed segment p0 -> p1 against the closed axis-aligned box [lo, hi] (Liang-Barsky).
bool segmentMeetsBox(double x0, double y0, double x1, double y1, double xlo, double ylo,
                     double xhi, double yhi) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  auto clip = [&](double p, double q) {  // p * t <= q
    if (p == 0) return q >= 0;
    double r = q / p;
    if (p < 0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  return clip(-dx, x0 - xlo) && clip(dx, xhi - x0) && clip(-dy, y0 - ylo) && clip(dy, yhi - y0) &&
         t0 <= t1;
}

}  // namespace

bool segmentClear(const GridMap& map, Cell a, Cell b) {
  if (map.blocked(a.x, a.y) || map.blocked(b.x, b.y)) return false;
  const int xlo = std::min(a.x, b.x) - 1, xhi = std::max(a.x, b.x) + 1;
  const int ylo = std::min(a.y, b.y) - 1, yhi = std::max(a.y, b.y) + 1;
  for (int y = ylo; y <= yhi; ++y)
    for (int x = xlo; x <= xhi; ++x) {
      if (!map.inside(x, y) || !map.blocked(x, y)) continue;
      if (segmentMeetsBox(a.x, a.y, b.x, b.y, x - 0.5, y - 0.5, x + 0.5, y + 0.5)) return false;
    }
  return true;
}

Grid::Grid(GridMap map, int neighborhood)
    : map_(std::move(map)), neighborhood_(neighborhood), graph_(2) {
  const std::vector<Cell> moves = moveSet(neighborhood);
  cellVertex_.assign(static_cast<size_t>(map_.width()) * map_.height(), kNoVertex);
  for (int y = 0; y < map_.height(); ++y)
    for (int x = 0; x < map_.width(); ++x)
      if (map_.passable(x, y)) {
        cellVertex_[y * map_.width() + x] = graph_.addVertex(Point{double(x), double(y), 0});
        vertexCell_.push_back({x, y});
      }
  for (VertexId v = 0; v < graph_.numVertices(); ++v) {
    const Cell c = vertexCell_[v];
    for (Cell m : moves) {
      const Cell d{c.x + m.x, c.y + m.y};
      if (!map_.inside(d.x, d.y) || map_.blocked(d.x, d.y)) continue;
      if (!segmentClear(map_, c, d)) continue;
      graph_.addEdge(v, vertexAt(d.x, d.y), std::sqrt(double(m.x * m.x + m.y * m.y)));
    }
  }
}

}  // namespace mapf
