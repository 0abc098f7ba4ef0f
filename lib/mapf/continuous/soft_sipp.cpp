#include <mapf/continuous/soft_sipp.hpp>

#include <algorithm>
#include <limits>

namespace mapf {

namespace {

Vector3 vec(const Point& p) { return {p.x, p.y, p.z}; }

struct HeapCmp {
  template <class T>
  bool operator()(const T& a, const T& b) const {
    // std heap is a max-heap: "less" = worse. Fewer collisions first, then lower f, then
    // larger g (nearer the target).
    if (a.c != b.c) return a.c > b.c;
    if (a.f != b.f) return a.f > b.f;
    return a.g < b.g;
  }
};

}  // namespace

CollisionTimeline collisionTimeline(std::vector<std::pair<int, TimeInterval>> unsafe, double from) {
  // An agent's intervals merged (overlapping or touching ones), then a sweep over the ends.
  std::sort(unsafe.begin(), unsafe.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.lo < b.second.lo;
  });
  std::vector<std::pair<double, int>> events;
  for (size_t k = 0; k < unsafe.size();) {
    const int agent = unsafe[k].first;
    TimeInterval run = unsafe[k].second;
    for (++k; k < unsafe.size() && unsafe[k].first == agent; ++k) {
      const TimeInterval& iv = unsafe[k].second;
      if (iv.lo <= run.hi) {
        run.hi = std::max(run.hi, iv.hi);
      } else {
        if (run.hi > from) events.push_back({std::max(run.lo, from), 1}), events.push_back({run.hi, -1});
        run = iv;
      }
    }
    if (run.hi > from) events.push_back({std::max(run.lo, from), 1}), events.push_back({run.hi, -1});
  }
  std::sort(events.begin(), events.end());
  CollisionTimeline t;
  t.start.push_back(from);
  t.count.push_back(0);
  int now = 0;
  for (size_t k = 0; k < events.size();) {
    const double at = events[k].first;
    for (; k < events.size() && events[k].first == at; ++k) now += events[k].second;
    if (at == kInf) break;  // (an interval without end)
    if (at == t.start.back()) {
      t.count.back() = now;
    } else {
      t.start.push_back(at);
      t.count.push_back(now);
    }
    // Neighbouring pieces with one count are one piece.
    if (t.pieces() > 1 && t.count[t.pieces() - 2] == now) {
      t.start.pop_back();
      t.count.pop_back();
    }
  }
  return t;
}

SoftSipp::SoftSipp(const ReservationTable& table, const Graph& g, const AgentGraph& graph,
                   const PairGeometry& geometry)
    : table_(table),
      g_(g),
      graph_(graph),
      geometry_(geometry),
      tableEdge_(graph.numVertices() > 0 ? graph.end(graph.numVertices() - 1) : 0, -1),
      vertexStamp_(graph.numVertices(), 0),
      edgeStamp_(tableEdge_.size(), 0),
      vertexTimelines_(graph.numVertices()),
      edgeTimelines_(tableEdge_.size()),
      labelStamp_(graph.numVertices(), 0),
      pieceLabels_(graph.numVertices()) {
  for (VertexId v = 0; v < graph.numVertices(); ++v)
    for (int e = graph.begin(v); e < graph.end(v); ++e) tableEdge_[e] = table.edgeOf(v, graph.to(e));
}

const CollisionTimeline& SoftSipp::vertexTimeline(VertexId v) {
  CollisionTimeline& t = vertexTimelines_[v];
  if (vertexStamp_[v] == stamp_) return t;
  vertexStamp_[v] = stamp_;
  const Vector3 at = vec(g_.position(v));
  std::vector<std::pair<int, TimeInterval>> unsafe;
  for (int id : table_.nearVertex(v)) {
    if (!table_.live(id)) continue;
    const ReservedSegment& s = table_.segment(id);
    if (s.agent == agent_) continue;
    const TimeInterval iv = geometry_.presenceOverlap(s.agent, s.motion, agent_, at);
    if (!iv.empty()) unsafe.push_back({s.agent, iv});
  }
  t = collisionTimeline(std::move(unsafe), 0);
  return t;
}

const CollisionTimeline& SoftSipp::edgeTimeline(VertexId from, int e) {
  CollisionTimeline& t = edgeTimelines_[e];
  if (edgeStamp_[e] == stamp_) return t;
  edgeStamp_[e] = stamp_;
  std::vector<std::pair<int, TimeInterval>> unsafe;
  if (tableEdge_[e] >= 0) {
    const DiscMotion move = DiscMotion::move(vec(g_.position(from)), vec(g_.position(graph_.to(e))),
                                             0, graph_.weight(e) / speed_, 0);
    for (int id : table_.nearEdge(tableEdge_[e])) {
      if (!table_.live(id)) continue;
      const ReservedSegment& s = table_.segment(id);
      if (s.agent == agent_) continue;
      const TimeInterval iv = geometry_.unsafeStarts(agent_, move, s.agent, s.motion);
      if (!iv.empty()) unsafe.push_back({s.agent, iv});
    }
  }
  t = collisionTimeline(std::move(unsafe), -kInf);
  return t;
}

void SoftSipp::push(VertexId v, int piece, long long c, double g, int parent, double depart,
                    bool wait) {
  const double h = (*dist_)(v);
  if (!(h < kInf)) return;
  if (labelStamp_[v] != stamp_) {
    labelStamp_[v] = stamp_;
    pieceLabels_[v].assign(vertexTimeline(v).pieces(), {});
  }
  std::vector<int>& list = pieceLabels_[v][piece];
  for (int id : list)
    if (labels_[id].c <= c && labels_[id].g <= g) return;
  // Labels the new one dominates are dropped.
  size_t kept = 0;
  for (int id : list) {
    if (c <= labels_[id].c && g <= labels_[id].g) {
      labels_[id].dead = true;
    } else {
      list[kept++] = id;
    }
  }
  list.resize(kept);
  const int id = static_cast<int>(labels_.size());
  labels_.push_back(Label{v, piece, c, g, parent, depart, wait, false});
  list.push_back(id);
  heap_.push_back({c, g + h / speed_, g, id, false});
  std::push_heap(heap_.begin(), heap_.end(), HeapCmp{});
}

TimedPath SoftSipp::reconstruct(int label) const {
  std::vector<int> chain;
  for (int l = label; l >= 0; l = labels_[l].parent)
    if (!labels_[l].wait) chain.push_back(l);
  std::reverse(chain.begin(), chain.end());
  TimedPath path;
  for (size_t k = 0; k < chain.size(); ++k) {
    const Label& l = labels_[chain[k]];
    if (k > 0 && l.depart > path.back().t) path.push_back({l.depart, path.back().v});
    path.push_back({l.g, l.v});
  }
  return path;
}

SoftSippResult SoftSipp::plan(int agent, VertexId start, VertexId goal, double speed,
                              GoalDistances& distToGoal, const Deadline& deadline) {
  SoftSippResult result;
  if (!graph_.usable(start) || !graph_.usable(goal) || !(distToGoal(start) < kInf)) return result;
  agent_ = agent;
  speed_ = speed;
  dist_ = &distToGoal;
  if (++stamp_ == 0) {  // (after 2^32 searches)
    std::fill(vertexStamp_.begin(), vertexStamp_.end(), 0);
    std::fill(edgeStamp_.begin(), edgeStamp_.end(), 0);
    std::fill(labelStamp_.begin(), labelStamp_.end(), 0);
    stamp_ = 1;
  }
  labels_.clear();
  heap_.clear();
  HeapCmp cmp;
  push(start, 0, vertexTimeline(start).count[0], 0.0, -1, 0.0, false);
  while (!heap_.empty()) {
    if ((result.expanded & 31) == 0 && deadline.expired()) {
      result.status = SippResult::Status::Timeout;
      return result;
    }
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const HeapItem item = heap_.back();
    heap_.pop_back();
    const Label l = labels_[item.label];
    if (item.terminal) {
      result.status = SippResult::Status::Found;
      result.collisions = item.c;
      result.path = reconstruct(item.label);
      return result;
    }
    if (l.dead) continue;
    ++result.expanded;
    const CollisionTimeline& here = vertexTimeline(l.v);
    const double leaveBy = here.end(l.piece);
    if (l.v == goal && !l.wait) {
      // Resting here from the arrival on meets the agents of every later piece.
      long long rest = 0;
      for (int p = l.piece + 1; p < here.pieces(); ++p) rest += here.count[p];
      heap_.push_back({l.c + rest, l.g, l.g, item.label, true});
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    }
    if (l.piece + 1 < here.pieces()) {
      const double next = here.start[l.piece + 1];
      push(l.v, l.piece + 1, l.c + here.count[l.piece + 1], next, item.label, next, true);
    }
    for (int e = graph_.begin(l.v); e < graph_.end(l.v); ++e) {
      const VertexId w = graph_.to(e);
      const double dur = graph_.weight(e) / speed_;
      const CollisionTimeline& there = vertexTimeline(w);
      const CollisionTimeline& starts = edgeTimeline(l.v, e);
      // The first piece of w that ends no earlier than the earliest arrival.
      int j = static_cast<int>(
          std::upper_bound(there.start.begin(), there.start.end(), l.g + dur) - there.start.begin());
      j = std::max(0, j - 1);
      for (; j < there.pieces(); ++j) {
        const double lo = std::max(l.g, there.start[j] - dur);
        const double hi = std::min(leaveBy, there.end(j) - dur);
        if (there.start[j] - dur > leaveBy) break;  // later pieces are later still
        if (lo > hi) continue;
        // The earliest start in each piece of the move's start times within [lo, hi]; a
        // later piece only when it collides less.
        int p = static_cast<int>(
            std::upper_bound(starts.start.begin(), starts.start.end(), lo) - starts.start.begin());
        p = std::max(0, p - 1);
        long long best = std::numeric_limits<long long>::max();
        for (; p < starts.pieces(); ++p) {
          const double t = std::max(lo, starts.start[p]);
          if (t > hi) break;
          const long long c = l.c + starts.count[p] + there.count[j];
          if (c >= best) continue;
          best = c;
          push(w, j, c, t + dur, item.label, t, false);
        }
      }
    }
  }
  return result;
}

}  // namespace mapf
