#include <mapf/search/mdd.hpp>

#include <algorithm>

namespace mapf {

bool Mdd::contains(int t, VertexId v) const {
  if (t < 0 || levels.empty()) return false;
  if (t > depth()) return atTarget == AtTarget::Stay && v == goal;
  return std::binary_search(levels[t].begin(), levels[t].end(), v);
}

VertexId Mdd::singleton(int t) const {
  if (t < 0 || levels.empty()) return kNoVertex;
  if (t > depth()) return atTarget == AtTarget::Stay ? goal : kNoVertex;
  return levels[t].size() == 1 ? levels[t][0] : kNoVertex;
}

namespace {

// Per-vertex scratch marks for buildMdd (reused across calls: no clearing, no allocation):
// mark[v] == stamp when v is in the current set, index[v] its position there.
struct VertexMarks {
  std::vector<unsigned> mark;
  std::vector<int> index;
  unsigned stamp = 0;
  void fresh(int numVertices) {
    if (static_cast<int>(mark.size()) != numVertices) {
      mark.assign(numVertices, 0);
      index.assign(numVertices, -1);
      stamp = 0;
    }
    if (++stamp == 0) {
      std::fill(mark.begin(), mark.end(), 0);
      stamp = 1;
    }
  }
  bool has(VertexId v) const { return mark[v] == stamp; }
  void put(VertexId v, int i) {
    mark[v] = stamp;
    index[v] = i;
  }
};

VertexMarks& scratchMarks() {
  thread_local VertexMarks marks;  // one per thread: solvers may run in parallel
  return marks;
}

}  // namespace

Mdd buildMdd(const StepGraph& g, VertexId start, VertexId goal, int cost,
             const std::vector<int>& h, const ConstraintTable& ct, AtTarget atTarget) {
  Mdd mdd;
  mdd.goal = goal;
  mdd.atTarget = atTarget;
  if (cost < 0 || h[start] > cost || ct.vertexBlocked(start, 0)) return mdd;
  // Under stay-at-target the agent must be able to stay at its target from `cost` on.
  if (atTarget == AtTarget::Stay &&
      (ct.lastVertexBlock(goal) >= cost || ct.unfinishedUntil() >= cost))
    return mdd;
  for (int t = cost + 1; t <= ct.lastRequired(); ++t)  // required elsewhere after finishing
    if (ct.requiredAt(t) != kNoVertex && (atTarget != AtTarget::Stay || ct.requiredAt(t) != goal))
      return mdd;
  const bool disappear = atTarget == AtTarget::Disappear;
  std::vector<std::vector<VertexId>> levels(cost + 1);
  levels[0] = {start};
  if (disappear && start == goal && cost > 0) return mdd;
  VertexMarks& marks = scratchMarks();
  // Forward: vertices reachable at t that can still reach the goal by `cost`.
  for (int t = 1; t <= cost; ++t) {
    std::vector<VertexId>& next = levels[t];
    marks.fresh(g.numVertices());
    for (VertexId u : levels[t - 1]) {
      auto consider = [&](VertexId w) {
        if (h[w] > cost - t || marks.has(w)) return;
        if (disappear && w == goal && t < cost) return;
        if (t == cost && w != goal) return;
        if (ct.actionBlocked(u, w, t)) return;
        marks.put(w, 0);
        next.push_back(w);
      };
      consider(u);
      for (const VertexId* w = g.outBegin(u); w != g.outEnd(u); ++w) consider(*w);
    }
    std::sort(next.begin(), next.end());
    if (next.empty()) return mdd;
  }
  // Backward: keep the vertices with a successor kept at the next level, and record the
  // successors' indices there.
  std::vector<std::vector<int>> offsets(cost), kids(cost);
  for (int t = cost - 1; t >= 0; --t) {
    const std::vector<VertexId>& below = levels[t + 1];
    marks.fresh(g.numVertices());
    for (size_t k = 0; k < below.size(); ++k) marks.put(below[k], static_cast<int>(k));
    std::vector<VertexId>& level = levels[t];
    std::vector<int>& off = offsets[t];
    std::vector<int>& kid = kids[t];
    size_t kept = 0;
    off.reserve(level.size() + 1);
    off.assign(1, 0);
    for (VertexId u : level) {
      auto add = [&](VertexId w) {
        if (marks.has(w) && !ct.actionBlocked(u, w, t + 1)) kid.push_back(marks.index[w]);
      };
      const size_t before = kid.size();
      add(u);
      for (const VertexId* w = g.outBegin(u); w != g.outEnd(u); ++w) add(*w);
      if (kid.size() == before) continue;  // no successor: dropped
      level[kept++] = u;
      off.push_back(static_cast<int>(kid.size()));
    }
    level.resize(kept);
    if (level.empty()) return mdd;
  }
  mdd.kidOffsets = std::move(offsets);
  mdd.kids = std::move(kids);
  mdd.levels = std::move(levels);
  return mdd;
}

bool mddAllPathsHit(const StepGraph& g, const Mdd& mdd, const std::vector<Constraint>& hits) {
  if (mdd.levels.empty()) return false;
  auto hit = [&](VertexId v, int t) {
    for (const Constraint& c : hits) {
      if (c.to != v) continue;
      if (c.kind == Constraint::Kind::Vertex && c.t == t) return true;
      if (c.kind == Constraint::Kind::Range && c.t0 <= t && t <= c.t) return true;
    }
    return false;
  };
  std::vector<VertexId> level, next;
  if (!hit(mdd.levels[0][0], 0)) level.push_back(mdd.levels[0][0]);
  for (int t = 1; t <= mdd.depth() && !level.empty(); ++t) {
    next.clear();
    for (VertexId u : level) {
      auto step = [&](VertexId w) {
        if (mdd.contains(t, w) && !hit(w, t)) next.push_back(w);
      };
      step(u);
      for (const VertexId* w = g.outBegin(u); w != g.outEnd(u); ++w) step(*w);
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    std::swap(level, next);
  }
  if (level.empty()) return true;
  // Under stay-at-target the agent then waits at its goal: later hits there count too.
  if (mdd.atTarget == AtTarget::Stay)
    for (const Constraint& c : hits)
      if ((c.kind == Constraint::Kind::Vertex || c.kind == Constraint::Kind::Range) &&
          c.t > mdd.depth() && c.to == mdd.goal)
        return true;
  return false;
}

std::vector<VertexId> mddSingletons(const Mdd& mdd) {
  std::vector<VertexId> out(mdd.levels.size(), kNoVertex);
  for (int t = 0; t <= mdd.depth(); ++t) out[t] = mdd.singleton(t);
  return out;
}

}  // namespace mapf
