#include <mapf/search/conflict_avoidance_table.hpp>

namespace mapf {

void ConflictAvoidanceTable::reset(int numVertices) {
  if (static_cast<int>(visits_.size()) != numVertices) {
    visits_.assign(numVertices, {});
    touched_.clear();
    return;
  }
  for (VertexId v : touched_) visits_[v].clear();
  touched_.clear();
}

void ConflictAvoidanceTable::addPath(int agent, const DiscretePath& path, bool staysAtEnd) {
  const int n = static_cast<int>(path.size());
  for (int t = 0; t < n; ++t) addVisit(agent, path[t], t, staysAtEnd && t == n - 1);
}

void ConflictAvoidanceTable::removePath(int agent, const DiscretePath& path) {
  const int n = static_cast<int>(path.size());
  for (int t = 0; t < n; ++t) removeVisit(agent, path[t], t);
}

void ConflictAvoidanceTable::addVisit(int agent, VertexId v, int t, bool forever) {
  std::vector<Visit>& list = visits_[v];
  if (list.empty()) touched_.push_back(v);
  list.push_back({forever ? -t - 1 : t, agent});
}

void ConflictAvoidanceTable::removeVisit(int agent, VertexId v, int t) {
  std::vector<Visit>& list = visits_[v];
  for (size_t k = 0; k < list.size(); ++k) {
    if (list[k].agent != agent || (list[k].t != t && list[k].t != -t - 1)) continue;
    list[k] = list.back();
    list.pop_back();
    return;
  }
}

}  // namespace mapf
