#include <mapf/solvers/cbs_corridor_reasoning.hpp>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include <mapf/search/distance_table.hpp>

namespace mapf {

namespace {

VertexId posAt(const DiscretePath& p, int t, bool stay) {
  if (t < 0) return kNoVertex;
  if (t < static_cast<int>(p.size())) return p[t];
  return stay ? p.back() : kNoVertex;
}

// Whether the path is at v at some time in [0, last].
bool visitsBy(const DiscretePath& p, VertexId v, int last, bool stay) {
  const int n = static_cast<int>(p.size());
  for (int t = 0; t <= last && t < n; ++t)
    if (p[t] == v) return true;
  return stay && last >= n && p.back() == v;
}

int indexIn(const std::vector<VertexId>& chain, VertexId v) {
  auto it = std::find(chain.begin(), chain.end(), v);
  return it == chain.end() ? -1 : static_cast<int>(it - chain.begin());
}

}  // namespace

CorridorReasoning::CorridorReasoning(const StepGraph& graph)
    : graph_(graph),
      inner_(graph.numVertices(), 0),
      stepsTo_(graph.numVertices()),
      table_(graph.numVertices()) {
  for (VertexId v = 0; v < graph.numVertices(); ++v) {
    if (graph.outEnd(v) - graph.outBegin(v) != 2 || graph.inEnd(v) - graph.inBegin(v) != 2)
      continue;
    const VertexId a = graph.outBegin(v)[0], b = graph.outBegin(v)[1];
    const VertexId c = graph.inBegin(v)[0], d = graph.inBegin(v)[1];
    inner_[v] = (a == c && b == d) || (a == d && b == c);
  }
}

std::vector<VertexId> CorridorReasoning::corridorThrough(VertexId v) const {
  if (!inner(v)) return {};
  // Walks from v through `first` to the first vertex that is not inner; false on a ring.
  auto walk = [&](VertexId first, std::vector<VertexId>& out) {
    VertexId prev = v, cur = first;
    out.push_back(cur);
    for (int steps = 0; inner(cur); ++steps) {
      const VertexId* nb = graph_.outBegin(cur);
      const VertexId next = nb[0] == prev ? nb[1] : nb[0];
      if (next == v || steps > graph_.numVertices()) return false;
      prev = cur;
      cur = next;
      out.push_back(cur);
    }
    return true;
  };
  std::vector<VertexId> left, right;
  if (!walk(graph_.outBegin(v)[0], left) || !walk(graph_.outBegin(v)[1], right)) return {};
  std::vector<VertexId> chain(left.rbegin(), left.rend());
  chain.push_back(v);
  chain.insert(chain.end(), right.begin(), right.end());
  if (chain.front() == chain.back()) return {};
  return chain;
}

const std::vector<int>& CorridorReasoning::stepsTo(VertexId target) {
  std::vector<int>& h = stepsTo_[target];
  if (h.empty()) h = stepsToTarget(graph_, target);
  return h;
}

int CorridorReasoning::earliestArrival(const ConstraintTable& table, VertexId start,
                                       VertexId target, int bound, SpaceTimeAStar& search,
                                       const Deadline& deadline) {
  PathQuery q;
  q.start = start;
  q.goal = target;
  q.stepsToGoal = &stepsTo(target);
  q.constraints = &table;
  q.atTarget = AtTarget::Disappear;  // arriving is enough: what happens after is not asked
  q.cost = StepCost::Time;
  q.maxArrival = bound;
  const PathResult r = search.findPath(q, deadline);
  return r.status == PathResult::Status::Found ? r.cost : -1;
}

bool CorridorReasoning::corridorSegment(const Conflict& conflict, const DiscretePath* path[2],
                                        bool stay, Segment& seg) const {
  const int t = conflict.t;
  // The inner vertex of the conflict and the time each agent is there.
  VertexId c = kNoVertex;
  int at[2] = {t, t};
  if (conflict.kind == ConflictKind::Vertex) {
    c = posAt(*path[0], t, stay);
  } else {
    const VertexId u = posAt(*path[0], t - 1, stay), v = posAt(*path[0], t, stay);
    if (v != kNoVertex && inner(v)) {
      c = v;
      at[1] = t - 1;
    } else {
      c = u;
      at[0] = t - 1;
    }
  }
  if (c == kNoVertex || !inner(c)) return false;
  const std::vector<VertexId> chain = corridorThrough(c);
  if (chain.empty()) return false;
  // Each agent's entry: walking back along its path from the conflict while inside, to a
  // corridor end or its start.
  int index[2];
  for (int i = 0; i < 2; ++i) {
    const DiscretePath& p = *path[i];
    int e = std::min(at[i], static_cast<int>(p.size()) - 1);
    while (e > 0 && inner(p[e])) --e;
    seg.entry[i] = p[e];
    index[i] = indexIn(chain, seg.entry[i]);
    if (index[i] < 0) return false;
  }
  seg.length = std::abs(index[0] - index[1]);
  if (seg.length < 2) return false;
  const int lo = std::min(index[0], index[1]), hi = std::max(index[0], index[1]);
  for (int i = 0; i < 2; ++i) {  // neither agent may start strictly inside the segment
    const int s = indexIn(chain, path[i]->front());
    if (s > lo && s < hi) return false;
  }
  for (int i = 0; i < 2; ++i) {  // the segment's vertex before agent i's exit
    const int exitIndex = index[1 - i];
    seg.beforeExit[i] = chain[exitIndex + (index[i] < exitIndex ? -1 : 1)];
  }
  return true;
}

bool CorridorReasoning::edgeSegment(const Conflict& conflict, const DiscretePath* path[2],
                                    bool stay, Segment& seg) const {
  const int t = conflict.t;
  auto pos = [&](int i, int time) { return posAt(*path[i], time, stay); };
  if (conflict.kind == ConflictKind::Swapping) {  // agent 0 moves u -> v, agent 1 v -> u
    seg.entry[0] = pos(0, t - 1);
    seg.entry[1] = pos(0, t);
  } else {
    // head-on through the conflict vertex v: one agent comes from w and the other goes on
    // to w; the segment is the edge (v, w)
    const VertexId v = pos(0, t);
    if (pos(0, t + 1) != v && pos(0, t + 1) == pos(1, t - 1)) {
      seg.entry[0] = v;
      seg.entry[1] = pos(0, t + 1);
    } else if (pos(1, t + 1) != v && pos(1, t + 1) == pos(0, t - 1)) {
      seg.entry[0] = pos(1, t + 1);
      seg.entry[1] = v;
    } else {
      return false;
    }
  }
  if (seg.entry[0] == kNoVertex || seg.entry[1] == kNoVertex || seg.entry[0] == seg.entry[1])
    return false;
  seg.length = 1;
  seg.beforeExit[0] = seg.entry[0];
  seg.beforeExit[1] = seg.entry[1];
  return true;
}

ConflictPtr CorridorReasoning::find(const Conflict& conflict, const DiscretePath& pa,
                                    const DiscretePath& pb, bool stay,
                                    const ConstraintsOf& constraintsOf, SpaceTimeAStar& search,
                                    const Deadline& deadline) {
  if (conflict.agents.size() != 2 || pa.empty() || pb.empty()) return nullptr;
  if (conflict.kind != ConflictKind::Vertex && conflict.kind != ConflictKind::Swapping)
    return nullptr;
  const DiscretePath* path[2] = {&pa, &pb};
  Segment seg;
  if (!corridorSegment(conflict, path, stay, seg) && !edgeSegment(conflict, path, stay, seg))
    return nullptr;
  return split(conflict, path, seg, stay, constraintsOf, search, deadline);
}

ConflictPtr CorridorReasoning::split(const Conflict& conflict, const DiscretePath* path[2],
                                     const Segment& seg, bool stay,
                                     const ConstraintsOf& constraintsOf, SpaceTimeAStar& search,
                                     const Deadline& deadline) {
  const int agent[2] = {conflict.agents[0], conflict.agents[1]};
  // Each agent leaves the segment at the other's entry: it must get there (cheap filter).
  for (int i = 0; i < 2; ++i)
    if (!visitsBy(*path[i], seg.entry[1 - i], kForever - 1, stay)) return nullptr;
  // Earliest arrivals at the exits, then without entering them from the segment.
  int earliest[2], range[2];
  for (int i = 0; i < 2; ++i) {
    constraintsOf(agent[i], table_);
    earliest[i] =
        earliestArrival(table_, path[i]->front(), seg.entry[1 - i], -1, search, deadline);
    if (earliest[i] < 0) return nullptr;
  }
  for (int i = 0; i < 2; ++i) {
    const VertexId exit = seg.entry[1 - i];
    constraintsOf(agent[i], table_);
    table_.addEdge(seg.beforeExit[i], exit, 0, kForever);
    const int cap = earliest[1 - i] + seg.length;  // the range never extends past it
    int around = earliestArrival(table_, path[i]->front(), exit, cap, search, deadline);
    if (deadline.expired()) return nullptr;
    if (around < 0) around = cap + 1;
    range[i] = std::min(around - 1, cap);
    if (!visitsBy(*path[i], exit, range[i], stay)) return nullptr;  // the split would not bite
  }
  auto out = std::make_shared<Conflict>(conflict);
  out->corridor = true;
  out->target = false;
  out->rectangle = false;
  out->branches = {{Constraint::range(agent[0], seg.entry[1], 0, range[0])},
                   {Constraint::range(agent[1], seg.entry[0], 0, range[1])}};
  return out;
}

}  // namespace mapf
