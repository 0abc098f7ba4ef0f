#include <mapf/continuous/conflict_avoidance.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

namespace {
Vector3 at(const Graph& g, VertexId v) {
  const Point& p = g.position(v);
  return {p.x, p.y, p.z};
}
}  // namespace

ConflictAvoidance::ConflictAvoidance(const Graph& g, const PairGeometry& geometry, int numAgents)
    : g_(g), geometry_(geometry), paths_(numAgents, nullptr), cellsOfAgent_(numAgents),
      seen_(numAgents, 0) {
  for (int a = 0; a < numAgents; ++a) {
    maxReach_ = std::max(maxReach_, geometry.reach(a));
    for (int b = a + 1; b < numAgents && slack_ == 0; ++b)
      slack_ = std::max(slack_, geometry.headway(a, b));
  }
  // Cells about as wide as the mean vertex spacing (and at least one body across), so that
  // a move meets a few cells and a cell holds a few vertices.
  double lo[2] = {kInf, kInf}, hi[2] = {-kInf, -kInf};
  for (VertexId v = 0; v < g.numVertices(); ++v) {
    const Point& p = g.position(v);
    lo[0] = std::min(lo[0], p.x), hi[0] = std::max(hi[0], p.x);
    lo[1] = std::min(lo[1], p.y), hi[1] = std::max(hi[1], p.y);
  }
  double spacing = 1;
  if (g.numVertices() > 1) {
    const double area = std::max(hi[0] - lo[0], 1e-9) * std::max(hi[1] - lo[1], 1e-9);
    spacing = std::sqrt(area / g.numVertices());
  }
  cellSize_ = std::max({spacing, 2 * maxReach_, 1e-6});
}

void ConflictAvoidance::cellsOf(const Point& a, const Point& b, double grow,
                                std::vector<CellKey>& out) const {
  out.clear();
  const auto cell = [&](double x) { return static_cast<long long>(std::floor(x / cellSize_)); };
  const long long x0 = cell(std::min(a.x, b.x) - grow), x1 = cell(std::max(a.x, b.x) + grow);
  const long long y0 = cell(std::min(a.y, b.y) - grow), y1 = cell(std::max(a.y, b.y) + grow);
  for (long long x = x0; x <= x1; ++x)
    for (long long y = y0; y <= y1; ++y) out.push_back(static_cast<CellKey>((static_cast<unsigned long long>(x) << 32) ^
                                         (static_cast<unsigned long long>(y) & 0xffffffffULL)));
}

void ConflictAvoidance::setPath(int agent, const TimedPath* path) {
  if (paths_[agent] == path) return;
  for (CellKey k : cellsOfAgent_[agent]) {
    auto it = cells_.find(k);
    if (it == cells_.end()) continue;
    auto& list = it->second;
    list.erase(std::remove_if(list.begin(), list.end(),
                              [agent](const Entry& e) { return e.agent == agent; }),
               list.end());
  }
  cellsOfAgent_[agent].clear();
  paths_[agent] = path;
  if (!path) return;
  const double grow = geometry_.reach(agent);
  std::vector<CellKey> keys;
  for (size_t k = 0; k < path->size(); ++k) {
    const Waypoint& p = (*path)[k];
    const bool last = k + 1 >= path->size();
    const Entry e{agent, p.v, last ? p.v : (*path)[k + 1].v, p.t, last ? kInf : (*path)[k + 1].t};
    if (!(e.t1 > e.t0)) continue;  // repeated waypoints carry no time
    cellsOf(g_.position(e.from), g_.position(e.to), grow, keys);
    for (CellKey key : keys) {
      auto& list = cells_[key];
      cellsOfAgent_[agent].push_back(key);
      list.push_back(e);
    }
  }
  std::sort(cellsOfAgent_[agent].begin(), cellsOfAgent_[agent].end());
  cellsOfAgent_[agent].erase(std::unique(cellsOfAgent_[agent].begin(), cellsOfAgent_[agent].end()),
                             cellsOfAgent_[agent].end());
}

int ConflictAvoidance::count(int agent, VertexId u, VertexId v, double t0, double t1) const {
  return count(agent, u == v ? DiscMotion::wait(at(g_, u), t0, t1, 0)
                             : DiscMotion{at(g_, u), at(g_, v), t0, t1, 0});
}

void ConflictAvoidance::occupied(int agent, VertexId v, std::vector<TimeInterval>& out) const {
  out.clear();
  const Point& p = g_.position(v);
  cellsOf(p, p, geometry_.reach(agent) + maxReach_, scratch_);
  const DiscMotion rest = DiscMotion::wait(at(g_, v), 0, kInf, 0);
  for (CellKey key : scratch_) {
    auto it = cells_.find(key);
    if (it == cells_.end()) continue;
    for (const Entry& e : it->second) {
      if (e.agent == agent) continue;
      const DiscMotion other = e.from == e.to ? DiscMotion::wait(at(g_, e.from), e.t0, e.t1, 0)
                                              : DiscMotion{at(g_, e.from), at(g_, e.to), e.t0, e.t1, 0};
      const TimeInterval c = geometry_.collisionInterval(agent, rest, e.agent, other);
      if (!c.empty()) out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.lo < b.lo; });
  size_t n = 0;  // merge overlapping intervals (a segment may be listed in several cells)
  for (const TimeInterval& c : out) {
    if (n > 0 && c.lo <= out[n - 1].hi)
      out[n - 1].hi = std::max(out[n - 1].hi, c.hi);
    else
      out[n++] = c;
  }
  out.resize(n);
}

int ConflictAvoidance::count(int agent, const DiscMotion& motion) const {
  if (++query_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    query_ = 1;
  }
  const Point a{motion.from.x, motion.from.y, motion.from.z};
  const Point b{motion.to.x, motion.to.y, motion.to.z};
  cellsOf(a, b, geometry_.reach(agent) + maxReach_, scratch_);
  int n = 0;
  for (CellKey key : scratch_) {
    auto it = cells_.find(key);
    if (it == cells_.end()) continue;
    for (const Entry& e : it->second) {
      if (e.agent == agent || seen_[e.agent] == query_) continue;
      if (e.t1 + slack_ < motion.t0 || motion.t1 + slack_ < e.t0) continue;
      const DiscMotion other = e.from == e.to ? DiscMotion::wait(at(g_, e.from), e.t0, e.t1, 0)
                                              : DiscMotion{at(g_, e.from), at(g_, e.to), e.t0, e.t1, 0};
      if (geometry_.collisionInterval(agent, motion, e.agent, other).empty()) continue;
      seen_[e.agent] = query_;
      ++n;
    }
  }
  return n;
}

}  // namespace mapf
