#include <mapf/continuous/goal_distances.hpp>

#include <algorithm>
#include <cmath>

#include <mapf/continuous/disc_motion.hpp>

namespace mapf {

GoalDistances::GoalDistances(const Graph& g, const AgentGraph& graph)
    : g_(g),
      graph_(graph),
      stamp_(graph.numVertices(), 0),
      dist_(graph.numVertices(), kInf),
      closed_(graph.numVertices(), 0) {
  ratio_ = kInf;
  for (VertexId v = 0; v < graph.numVertices(); ++v)
    for (int e = graph.begin(v); e < graph.end(v); ++e) {
      const double length = g.distance(v, graph.to(e));
      if (length > 0) ratio_ = std::min(ratio_, graph.weight(e) / length);
    }
  if (!(ratio_ < kInf) || !(ratio_ > 0)) ratio_ = 0;  // no usable scale: plain Dijkstra
}

double GoalDistances::toStart(VertexId v) const {
  return ratio_ > 0 ? ratio_ * g_.distance(v, start_) : 0;
}

void GoalDistances::reset(VertexId goal, VertexId start) {
  goal_ = goal;
  start_ = start;
  if (++cur_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    cur_ = 1;
  }
  open_.clear();
  expanded_ = 0;
  if (goal < 0 || goal >= graph_.numVertices() || !graph_.usable(goal)) return;
  stamp_[goal] = cur_;
  dist_[goal] = 0;
  closed_[goal] = 0;
  open_.push_back({toStart(goal), 0, goal});
}

double GoalDistances::resume(VertexId v) {
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end());
    const Item it = open_.back();
    open_.pop_back();
    const VertexId u = it.v;
    if (closed_[u] || it.g > dist_[u]) continue;
    closed_[u] = 1;
    ++expanded_;
    for (int r = graph_.rbegin(u); r < graph_.rend(u); ++r) {
      const VertexId p = graph_.from(r);
      const double d = it.g + graph_.rweight(r);
      if (stamp_[p] != cur_) {
        stamp_[p] = cur_;
        closed_[p] = 0;
        dist_[p] = kInf;
      }
      if (closed_[p] || !(d < dist_[p])) continue;
      dist_[p] = d;
      open_.push_back({d + toStart(p), d, p});
      std::push_heap(open_.begin(), open_.end());
    }
    if (u == v) return dist_[v];
  }
  return stamp_[v] == cur_ && closed_[v] ? dist_[v] : kInf;
}

}  // namespace mapf
