#include <mapf/search/distance_table.hpp>

namespace mapf {

std::vector<int> stepsToTarget(const StepGraph& g, VertexId target) {
  std::vector<int> dist(g.numVertices(), kUnreachable);
  std::vector<VertexId> queue;
  queue.reserve(g.numVertices());
  dist[target] = 0;
  queue.push_back(target);
  for (size_t head = 0; head < queue.size(); ++head) {
    const VertexId v = queue[head];
    for (const VertexId* u = g.inBegin(v); u != g.inEnd(v); ++u) {
      if (dist[*u] != kUnreachable) continue;
      dist[*u] = dist[v] + 1;
      queue.push_back(*u);
    }
  }
  return dist;
}

DistanceTable::DistanceTable(const StepGraph& g, const std::vector<VertexId>& targets,
                             const Deadline& deadline) {
  tables_.reserve(targets.size());
  for (VertexId t : targets) {
    if (deadline.expired()) return;  // one search per table: checked before each
    tables_.push_back(stepsToTarget(g, t));
  }
  complete_ = true;
}

}  // namespace mapf
