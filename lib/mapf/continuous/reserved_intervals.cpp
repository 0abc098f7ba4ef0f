#include <mapf/continuous/reserved_intervals.hpp>

#include <algorithm>

namespace mapf {

namespace {
Vector3 vec(const Point& p) { return {p.x, p.y, p.z}; }
}  // namespace

void mergeIntervals(std::vector<TimeInterval>& ivs) {
  std::sort(ivs.begin(), ivs.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.lo < b.lo; });
  size_t w = 0;
  for (const TimeInterval& iv : ivs) {
    if (iv.empty()) continue;
    if (w > 0 && iv.lo <= ivs[w - 1].hi) {
      ivs[w - 1].hi = std::max(ivs[w - 1].hi, iv.hi);
    } else {
      ivs[w++] = iv;
    }
  }
  ivs.resize(w);
}

ReservedIntervals::ReservedIntervals(const ReservationTable& table, const Graph& g,
                                     const AgentGraph& graph, const PairGeometry& geometry,
                                     double speed)
    : table_(table),
      g_(g),
      graph_(graph),
      geometry_(geometry),
      speed_(speed),
      vertices_(graph.numVertices()),
      edges_(graph.numVertices() > 0 ? graph.end(graph.numVertices() - 1) : 0),
      tableEdge_(edges_.size(), -1) {
  for (VertexId v = 0; v < graph.numVertices(); ++v)
    for (int e = graph.begin(v); e < graph.end(v); ++e) tableEdge_[e] = table.edgeOf(v, graph.to(e));
}

void ReservedIntervals::invalidate(ReservationTable& table, const std::vector<int>& ids) {
  if (graphEdges_.empty()) {
    int edges = 0;
    for (int t : tableEdge_) edges = std::max(edges, t + 1);
    graphEdges_.assign(edges, {-1, -1});
    for (int e = 0; e < static_cast<int>(tableEdge_.size()); ++e)
      if (tableEdge_[e] >= 0) {
        auto& [first, second] = graphEdges_[tableEdge_[e]];
        (first < 0 ? first : second) = e;
      }
  }
  auto forget = [this](auto& entry) {
    intervals_ -= entry.unsafe.size();
    entry = {};
  };
  for (int id : ids)
    table.forElements(
        id, [&](VertexId v) { forget(vertices_[v]); },
        [&](int t) {
          if (t >= static_cast<int>(graphEdges_.size())) return;
          if (graphEdges_[t].first >= 0) forget(edges_[graphEdges_[t].first]);
          if (graphEdges_[t].second >= 0) forget(edges_[graphEdges_[t].second]);
        });
}

void ReservedIntervals::update(VertexId v, VertexEntry& entry) {
  if (entry.version == table_.numSegments()) return;
  entry.version = table_.numSegments();
  const std::vector<int>& near = table_.nearVertex(v);
  const int size = static_cast<int>(near.size());
  if (entry.seen == size && !entry.safe.empty()) return;
  const Vector3 at = vec(g_.position(v));
  const size_t before = entry.unsafe.size();
  for (int k = entry.seen; k < size; ++k) {
    if (!table_.live(near[k])) continue;
    const ReservedSegment& s = table_.segment(near[k]);
    const TimeInterval iv = geometry_.presenceOverlap(s.agent, s.motion, agent_, at);
    if (!iv.empty()) entry.unsafe.push_back(iv);
  }
  entry.seen = size;
  mergeIntervals(entry.unsafe);
  intervals_ += entry.unsafe.size() - before;
  // The safe intervals: the closed gaps between the unsafe ones, within [0, inf).
  entry.safe.clear();
  double from = 0;
  for (const TimeInterval& u : entry.unsafe) {
    if (u.hi <= 0) continue;
    if (u.lo >= from) entry.safe.push_back({from, u.lo});
    from = std::max(from, u.hi);
  }
  if (from < kInf) entry.safe.push_back({from, kInf});
}

const SafeInterval* ReservedIntervals::safeIntervals(VertexId v, int& count) {
  VertexEntry& entry = vertices_[v];
  update(v, entry);
  count = static_cast<int>(entry.safe.size());
  return entry.safe.data();
}

void ReservedIntervals::update(VertexId from, int e, EdgeEntry& entry) {
  if (entry.version == table_.numSegments()) return;
  entry.version = table_.numSegments();
  const int edge = tableEdge_[e];
  if (edge < 0) return;
  const std::vector<int>& near = table_.nearEdge(edge);
  const int size = static_cast<int>(near.size());
  if (entry.seen == size) return;
  const double duration = graph_.weight(e) / speed_;
  const DiscMotion move = DiscMotion::move(vec(g_.position(from)), vec(g_.position(graph_.to(e))),
                                           0, duration, 0);
  const size_t before = entry.unsafe.size();
  for (int k = entry.seen; k < size; ++k) {
    if (!table_.live(near[k])) continue;
    const ReservedSegment& s = table_.segment(near[k]);
    const TimeInterval iv = geometry_.unsafeStarts(agent_, move, s.agent, s.motion);
    if (!iv.empty()) entry.unsafe.push_back(iv);
  }
  entry.seen = size;
  mergeIntervals(entry.unsafe);
  intervals_ += entry.unsafe.size() - before;
}

double ReservedIntervals::earliestDeparture(VertexId from, int e, double t) {
  EdgeEntry& entry = edges_[e];
  update(from, e, entry);
  const std::vector<TimeInterval>& u = entry.unsafe;
  if (u.empty()) return t;
  // The first unsafe interval that ends after t; t is inside it when it began before t.
  auto it = std::upper_bound(u.begin(), u.end(), t,
                             [](double x, const TimeInterval& iv) { return x < iv.hi; });
  if (it != u.end() && it->lo < t) return it->hi;
  return t;
}

size_t ReservedIntervals::bytes() const {
  return vertices_.size() * sizeof(VertexEntry) + edges_.size() * sizeof(EdgeEntry) +
         tableEdge_.size() * sizeof(int) + intervals_ * 2 * sizeof(TimeInterval);
}

}  // namespace mapf
