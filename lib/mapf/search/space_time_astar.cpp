#include <mapf/search/space_time_astar.hpp>

#include <algorithm>

#include <mapf/search/distance_table.hpp>

namespace mapf {

namespace {

// Heap order: smallest key first (std heap functions keep the largest on top).
struct KeyGreater {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    return a.key > b.key;
  }
};

// f in the top 24 bits, conflicts in the next 16, the tie-break in the low 24.
uint64_t packKey(int f, int conflicts, int tie) {
  const uint64_t c = static_cast<uint64_t>(std::min(conflicts, 0xFFFF));
  const uint64_t k = static_cast<uint64_t>(std::clamp(tie, 0, 0xFFFFFF));
  return (static_cast<uint64_t>(f) << 40) | (c << 24) | k;
}

// Bounded mode: conflicts in the top 24 bits, f in the next 20, the tie-break in the low 20.
uint64_t packBoundedKey(int f, int conflicts, int tie) {
  const uint64_t c = static_cast<uint64_t>(std::min(conflicts, 0xFFFFFF));
  const uint64_t fb = static_cast<uint64_t>(std::min(f, 0xFFFFF));
  const uint64_t k = static_cast<uint64_t>(std::clamp(tie, 0, 0xFFFFF));
  return (c << 40) | (fb << 20) | k;
}

}  // namespace

// The dense table's size limit in entries (8 bytes each).
constexpr size_t kDenseEntries = size_t{1} << 22;

void SpaceTimeAStar::chooseTable(int layers) {
  const size_t n = static_cast<size_t>(layers) * graph_.numVertices();
  dense_ = n <= kDenseEntries;
  if (!dense_) return;
  if (denseNode_.size() < n) {
    denseNode_.resize(n, -1);
    denseStamp_.resize(n, 0);
  }
  if (++stamp_ == 0) {  // wrapped around: every entry is stale again
    std::fill(denseStamp_.begin(), denseStamp_.end(), 0);
    stamp_ = 1;
  }
}

int& SpaceTimeAStar::sparseBestAt(VertexId v, int layer) {
  std::vector<Visit>& list = visits_[v];
  for (auto it = list.rbegin(); it != list.rend(); ++it)
    if (it->layer == layer) return it->node;
  if (list.empty()) touched_.push_back(v);
  list.push_back({layer, -1});
  return list.back().node;
}

void SpaceTimeAStar::reset() {
  for (VertexId v : touched_) visits_[v].clear();
  touched_.clear();
  nodes_.clear();
  open_.clear();
  if (static_cast<int>(visits_.size()) != graph_.numVertices())
    visits_.assign(graph_.numVertices(), {});
}

PathResult SpaceTimeAStar::findPath(const PathQuery& q, const Deadline& deadline) {
  reset();
  PathResult result;
  const ConstraintTable& ct = *q.constraints;
  const std::vector<int>& h = *q.stepsToGoal;
  const bool stay = q.atTarget == AtTarget::Stay;
  const bool timeCost = q.cost == StepCost::Time;
  // Under stay-at-target the agent may finish only after the last block of its target.
  // Unfinished constraints (target reasoning) also delay finishing, without blocking the goal.
  // An At constraint elsewhere than the goal also keeps the agent from finishing before it.
  int requiredAway = -1;
  for (int t = ct.lastRequired(); t >= 0 && requiredAway < 0; --t)
    if (ct.requiredAt(t) != kNoVertex && ct.requiredAt(t) != q.goal) requiredAway = t;
  const int goalBlockedUntil =
      stay ? std::max({ct.lastVertexBlock(q.goal), ct.lastWaitBlock(q.goal),
                                ct.unfinishedUntil(), requiredAway})
           : -1;
  if (goalBlockedUntil == kForever || h[q.start] >= kUnreachable || ct.vertexBlocked(q.start, 0))
    return result;
  // Times after the horizon are all alike: merged into the layer `mergedLayer`.
  const bool bounded = timeCost && q.maxArrival >= 0;
  const int mergedLayer = std::max({ct.horizon(), goalBlockedUntil, bounded ? q.maxArrival : -1}) + 1;
  const int tieSpan = bounded ? 0xFFFFF : 0xFFFFFF;
  chooseTable(mergedLayer + 1);

  auto heuristic = [&](VertexId v, int t) {
    int d = h[v];
    // Under stay-at-target with time cost, the agent cannot finish before goalBlockedUntil+1.
    if (timeCost) d = std::max(d, goalBlockedUntil + 1 - t);
    return d;
  };
  // Ties between equal f and conflicts: deeper first (time cost), earlier first (fuel cost).
  auto tieBreak = [&](const Node& n) { return timeCost ? tieSpan - n.g : n.t; };
  auto pushNode = [&](const Node& n) {
    nodes_.push_back(n);
    const int id = static_cast<int>(nodes_.size()) - 1;
    open_.push_back({bounded ? packBoundedKey(n.f, n.conflicts, tieBreak(n))
                             : packKey(n.f, n.conflicts, tieBreak(n)),
                     id});
    std::push_heap(open_.begin(), open_.end(), KeyGreater{});
    return id;
  };

  const int startConflicts = q.avoid ? q.avoid->count(q.start, 0, q.self) : 0;
  bestAt(q.start, 0) = pushNode({q.start, 0, 0, heuristic(q.start, 0), startConflicts, -1});

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), KeyGreater{});
    const int id = open_.back().node;
    open_.pop_back();
    const Node cur = nodes_[id];
    if (bestAt(cur.v, std::min(cur.t, mergedLayer)) != id) continue;  // superseded
    if ((++result.expanded & 255) == 0 && deadline.expired()) {
      result.status = PathResult::Status::Timeout;
      return result;
    }
    if (q.expansionBudget >= 0 && result.expanded > q.expansionBudget) {
      result.status = PathResult::Status::GaveUp;
      return result;
    }
    if (cur.v == q.goal && cur.t > goalBlockedUntil) {
      result.status = PathResult::Status::Found;
      result.cost = cur.g;
      result.path.assign(cur.t + 1, kNoVertex);
      for (int n = id; n != -1; n = nodes_[n].parent) result.path[nodes_[n].t] = nodes_[n].v;
      return result;
    }
    const int t2 = cur.t + 1;
    const int layer2 = std::min(t2, mergedLayer);
    auto relax = [&](VertexId w) {
      if (h[w] >= kUnreachable || ct.actionBlocked(cur.v, w, t2)) return;
      const int g2 = cur.g + ((timeCost || w != cur.v) ? 1 : 0);
      const int f2 = g2 + heuristic(w, t2);
      if (bounded && f2 > q.maxArrival) return;
      int conflicts2 = cur.conflicts;
      if (q.avoid) {
        conflicts2 += q.avoid->count(w, t2, q.self);
        if (q.avoidFollowing && w != cur.v) conflicts2 += q.avoid->count(w, cur.t, q.self);
        else if (q.avoidSwaps && w != cur.v) conflicts2 += q.avoid->swaps(cur.v, w, t2, q.self);
      }
      int& slot = bestAt(w, layer2);  // stays valid: pushNode touches only nodes_ and open_
      if (slot != -1) {
        const Node& old = nodes_[slot];
        if (old.g < g2 || (old.g == g2 && old.conflicts <= conflicts2)) return;
      }
      slot = pushNode({w, t2, g2, f2, conflicts2, id});
    };
    relax(cur.v);  // wait
    for (const VertexId* w = graph_.outBegin(cur.v); w != graph_.outEnd(cur.v); ++w) relax(*w);
  }
  return result;
}

}  // namespace mapf
