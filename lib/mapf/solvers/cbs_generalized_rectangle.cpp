#include <mapf/solvers/cbs_generalized_rectangle.hpp>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <optional>

#include <mapf/solvers/cbs_rectangle_reasoning.hpp>

namespace mapf {

namespace {

int manhattan(Cell p, Cell q) { return std::abs(p.x - q.x) + std::abs(p.y - q.y); }
int sign(int v) { return (v > 0) - (v < 0); }

/// The monotone piece of a path around time t: [entry, exit] cells.
struct Piece {
  Cell entry, exit;
};

Piece monotonePiece(const Grid& grid, const DiscretePath& p, int t) {
  const Cell v = grid.cellOf(p[t]);
  int first = t, last = t;
  while (first > 0 && manhattan(grid.cellOf(p[first - 1]), v) == t - first + 1) --first;
  while (last + 1 < static_cast<int>(p.size()) &&
         manhattan(v, grid.cellOf(p[last + 1])) == last + 1 - t)
    ++last;
  return {grid.cellOf(p[first]), grid.cellOf(p[last])};
}

/// The rectangle in advance coordinates u = dx * x, w = dy * y.
struct Rect {
  int dx, dy, nearU, nearW, farU, farW;
  int u(Cell c) const { return dx * c.x; }
  int w(Cell c) const { return dy * c.y; }
  Cell cell(int uu, int ww) const { return {dx * uu, dy * ww}; }
  bool inside(Cell c) const {
    return u(c) >= nearU && u(c) <= farU && w(c) >= nearW && w(c) <= farW;
  }
};

/// Condition (A) for one agent: the offset k with d = k + u + w on every free cell of R.
std::optional<int> affineOffset(const Grid& grid, const Rect& r, const std::vector<int>& d) {
  std::optional<int> k;
  for (int uu = r.nearU; uu <= r.farU; ++uu)
    for (int ww = r.nearW; ww <= r.farW; ++ww) {
      const Cell c = r.cell(uu, ww);
      const VertexId v = grid.vertexAt(c.x, c.y);
      if (v == kNoVertex) continue;
      if (d[v] >= kUnreachable) return std::nullopt;
      const int here = d[v] - uu - ww;
      if (k && *k != here) return std::nullopt;
      k = here;
    }
  return k;
}

/// Condition (B): shortest paths into R come only across the near column (acrossColumn) or
/// only across the near row, and a start inside R lies on that side.
bool entersOnlyAcross(const Grid& grid, const Rect& r, const std::vector<int>& d,
                      bool acrossColumn) {
  const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int uu = r.nearU; uu <= r.farU; ++uu)
    for (int ww = r.nearW; ww <= r.farW; ++ww) {
      const Cell c = r.cell(uu, ww);
      const VertexId v = grid.vertexAt(c.x, c.y);
      if (v == kNoVertex) continue;
      const bool onSide = acrossColumn ? uu == r.nearU : ww == r.nearW;
      if (d[v] == 0 && !onSide) return false;
      for (const auto& s : steps) {
        const Cell q{c.x + s[0], c.y + s[1]};
        if (r.inside(q)) continue;
        const VertexId qv = grid.vertexAt(q.x, q.y);
        if (qv == kNoVertex || d[qv] != d[v] - 1) continue;
        const bool across = acrossColumn ? r.u(q) == r.nearU - 1 : r.w(q) == r.nearW - 1;
        if (!across) return false;
      }
    }
  return true;
}

}  // namespace

ConflictPtr generalizedRectangleConflict(const Grid& grid, int a, const DiscretePath& pa,
                                         const std::vector<int>& fromStartA, int b,
                                         const DiscretePath& pb,
                                         const std::vector<int>& fromStartB, int t) {
  if (t >= static_cast<int>(pa.size()) || t >= static_cast<int>(pb.size())) return nullptr;
  const Piece piece[2] = {monotonePiece(grid, pa, t), monotonePiece(grid, pb, t)};
  const int ax0 = sign(piece[0].exit.x - piece[0].entry.x);
  const int ax1 = sign(piece[1].exit.x - piece[1].entry.x);
  const int ay0 = sign(piece[0].exit.y - piece[0].entry.y);
  const int ay1 = sign(piece[1].exit.y - piece[1].entry.y);
  if (ax0 * ax1 < 0 || ay0 * ay1 < 0) return nullptr;
  const int dx = ax0 != 0 ? ax0 : ax1, dy = ay0 != 0 ? ay0 : ay1;
  if (dx == 0 || dy == 0) return nullptr;
  Rect r{dx, dy, 0, 0, 0, 0};
  r.nearU = std::max(r.u(piece[0].entry), r.u(piece[1].entry));
  r.nearW = std::max(r.w(piece[0].entry), r.w(piece[1].entry));
  r.farU = std::min(r.u(piece[0].exit), r.u(piece[1].exit));
  r.farW = std::min(r.w(piece[0].exit), r.w(piece[1].exit));
  if (r.nearU > r.farU || r.nearW > r.farW) return nullptr;
  const std::optional<int> k = affineOffset(grid, r, fromStartA);
  if (!k || affineOffset(grid, r, fromStartB) != k) return nullptr;
  const int agent[2] = {a, b};
  const DiscretePath* path[2] = {&pa, &pb};
  const std::vector<int>* dist[2] = {&fromStartA, &fromStartB};
  for (int x = 0; x < 2; ++x) {  // x crosses the columns, y the rows
    const int y = 1 - x;
    if (!entersOnlyAcross(grid, r, *dist[x], true) || !entersOnlyAcross(grid, r, *dist[y], false))
      continue;
    std::vector<Constraint> barrierX, barrierY;
    for (int ww = r.nearW; ww <= r.farW; ++ww) {
      const Cell c = r.cell(r.farU, ww);
      const VertexId v = grid.vertexAt(c.x, c.y);
      if (v != kNoVertex) barrierX.push_back(Constraint::vertex(agent[x], v, *k + r.farU + ww));
    }
    for (int uu = r.nearU; uu <= r.farU; ++uu) {
      const Cell c = r.cell(uu, r.farW);
      const VertexId v = grid.vertexAt(c.x, c.y);
      if (v != kNoVertex) barrierY.push_back(Constraint::vertex(agent[y], v, *k + uu + r.farW));
    }
    if (ConflictPtr c = barrierConflict(a, b, t, *path[x], std::move(barrierX), *path[y],
                                        std::move(barrierY)))
      return c;
  }
  return nullptr;
}

}  // namespace mapf
