#include <mapf/solvers/cbs_rectangle_reasoning.hpp>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

namespace mapf {

namespace {

int manhattan(Cell p, Cell q) { return std::abs(p.x - q.x) + std::abs(p.y - q.y); }
int sign(int v) { return (v > 0) - (v < 0); }

bool violates(const DiscretePath& p, const std::vector<Constraint>& barrier) {
  for (const Constraint& c : barrier)
    if (c.t < static_cast<int>(p.size()) && p[c.t] == c.to) return true;
  return false;
}

}  // namespace

ConflictPtr rectangleConflict(const Grid& grid, int a, const DiscretePath& pa, int b,
                              const DiscretePath& pb, int t) {
  if (pa.size() < 2 || pb.size() < 2) return nullptr;
  const Cell s[2] = {grid.cellOf(pa.front()), grid.cellOf(pb.front())};
  const Cell g[2] = {grid.cellOf(pa.back()), grid.cellOf(pb.back())};
  const int agent[2] = {a, b};
  if (static_cast<int>(pa.size()) - 1 != manhattan(s[0], g[0]) ||
      static_cast<int>(pb.size()) - 1 != manhattan(s[1], g[1]))
    return nullptr;
  // The common direction of travel per axis (both agents must agree, and both axes move).
  const int ax0 = sign(g[0].x - s[0].x), ax1 = sign(g[1].x - s[1].x);
  const int ay0 = sign(g[0].y - s[0].y), ay1 = sign(g[1].y - s[1].y);
  if (ax0 * ax1 < 0 || ay0 * ay1 < 0) return nullptr;
  const int dx = ax0 != 0 ? ax0 : ax1, dy = ay0 != 0 ? ay0 : ay1;
  if (dx == 0 || dy == 0) return nullptr;
  // "Advance" coordinates: u along x, w along y, both growing as the agents travel.
  auto u = [&](Cell c) { return dx * c.x; };
  auto w = [&](Cell c) { return dy * c.y; };
  const int rsU = std::max(u(s[0]), u(s[1])), rsW = std::max(w(s[0]), w(s[1]));
  const int rgU = std::min(u(g[0]), u(g[1])), rgW = std::min(w(g[0]), w(g[1]));
  if (rsU > rgU || rsW > rgW) return nullptr;
  // X enters across the width (starts on the near row), Y across the height (near column).
  int x = -1;
  if (w(s[0]) == rsW && u(s[1]) == rsU) x = 0;
  else if (w(s[1]) == rsW && u(s[0]) == rsU) x = 1;
  if (x < 0) return nullptr;
  const int y = 1 - x;
  std::vector<Constraint> barrierX, barrierY;
  for (int ww = rsW; ww <= rgW; ++ww) {  // far column u = rgU
    const Cell c{dx * rgU, dy * ww};
    const VertexId v = grid.vertexAt(c.x, c.y);
    if (v != kNoVertex) barrierX.push_back(Constraint::vertex(agent[x], v, manhattan(s[x], c)));
  }
  for (int uu = rsU; uu <= rgU; ++uu) {  // far row w = rgW
    const Cell c{dx * uu, dy * rgW};
    const VertexId v = grid.vertexAt(c.x, c.y);
    if (v != kNoVertex) barrierY.push_back(Constraint::vertex(agent[y], v, manhattan(s[y], c)));
  }
  const DiscretePath& px = x == 0 ? pa : pb;
  const DiscretePath& py = x == 0 ? pb : pa;
  return barrierConflict(a, b, t, px, std::move(barrierX), py, std::move(barrierY));
}

ConflictPtr barrierConflict(int a, int b, int t, const DiscretePath& px,
                            std::vector<Constraint> barrierX, const DiscretePath& py,
                            std::vector<Constraint> barrierY) {
  if (!violates(px, barrierX) || !violates(py, barrierY)) return nullptr;
  auto c = std::make_shared<Conflict>();
  c->kind = ConflictKind::Vertex;
  c->rectangle = true;
  c->t = t;
  c->agents = {a, b};
  c->branches = {std::move(barrierX), std::move(barrierY)};
  return c;
}

}  // namespace mapf
