#include <mapf/continuous/constraint_intervals.hpp>

#include <algorithm>

namespace mapf {

ConstraintIntervals::ConstraintIntervals(const AgentGraph& graph)
    : graph_(graph),
      ivFirst_(graph.numVertices(), -1),
      ivCount_(graph.numVertices(), 0),
      moveFirst_(graph.numVertices(), -1) {}

void ConstraintIntervals::set(const std::vector<VertexConstraint>& vertices,
                              const std::vector<MoveConstraint>& moves) {
  buildIntervals(vertices);
  buildMoveIndex(moves);
}

void ConstraintIntervals::buildIntervals(const std::vector<VertexConstraint>& cons) {
  for (VertexId v : touchedV_) {
    ivFirst_[v] = -1;
    ivCount_[v] = 0;
  }
  touchedV_.clear();
  ivs_.clear();
  if (cons.empty()) return;
  std::vector<VertexConstraint> sorted = cons;
  std::sort(sorted.begin(), sorted.end(), [](const VertexConstraint& a, const VertexConstraint& b) {
    return a.v != b.v ? a.v < b.v : a.t1 < b.t1;
  });
  for (size_t i = 0; i < sorted.size();) {
    const VertexId v = sorted[i].v;
    const int first = static_cast<int>(ivs_.size());
    ivFirst_[v] = first;
    touchedV_.push_back(v);
    double safeFrom = -kInf;  // start of the current safe interval
    for (; i < sorted.size() && sorted[i].v == v; ++i) {
      const VertexConstraint& c = sorted[i];
      if (!(c.t1 < c.t2)) continue;
      if (c.t1 >= safeFrom) {
        ivs_.push_back({std::max(safeFrom, 0.0), c.t1});
        safeFrom = c.t2;
      } else {
        safeFrom = std::max(safeFrom, c.t2);  // overlaps the previous forbidden interval
      }
    }
    ivs_.push_back({std::max(safeFrom, 0.0), kInf});
    // Drop intervals that end before time 0.
    int w = first;
    for (int k = first; k < static_cast<int>(ivs_.size()); ++k)
      if (ivs_[k].hi >= 0 && ivs_[k].lo <= ivs_[k].hi) ivs_[w++] = ivs_[k];
    ivs_.resize(w);
    ivCount_[v] = w - first;
  }
}

void ConstraintIntervals::buildMoveIndex(const std::vector<MoveConstraint>& cons) {
  for (const MoveConstraint& c : moves_) moveFirst_[c.from] = -1;
  moves_ = cons;
  std::sort(moves_.begin(), moves_.end(), [](const MoveConstraint& a, const MoveConstraint& b) {
    if (a.from != b.from) return a.from < b.from;
    if (a.to != b.to) return a.to < b.to;
    return a.t1 < b.t1;
  });
  for (int i = static_cast<int>(moves_.size()) - 1; i >= 0; --i) moveFirst_[moves_[i].from] = i;
}

const SafeInterval* ConstraintIntervals::safeIntervals(VertexId v, int& count) {
  static const SafeInterval kAlways{0, kInf};
  if (ivFirst_[v] < 0) {
    count = 1;
    return &kAlways;
  }
  count = ivCount_[v];
  return ivs_.data() + ivFirst_[v];
}

double ConstraintIntervals::earliestDeparture(VertexId from, int e, double t) {
  return earliestDepartureTo(from, graph_.to(e), t);
}

double ConstraintIntervals::earliestDepartureTo(VertexId from, VertexId to, double t) const {
  int i = moveFirst_[from];
  if (i < 0) return t;
  for (; i < static_cast<int>(moves_.size()) && moves_[i].from == from; ++i) {
    const MoveConstraint& c = moves_[i];
    if (c.to != to) continue;
    if (c.t1 <= t && t < c.t2) t = c.t2;  // sorted by t1: one pass suffices
  }
  return t;
}

}  // namespace mapf
