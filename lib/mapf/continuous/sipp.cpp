#include <mapf/continuous/sipp.hpp>

#include <algorithm>
#include <cmath>

#include <mapf/continuous/disc_motion.hpp>

namespace mapf {

namespace {
struct HeapCmp {
  template <class T>
  bool operator()(const T& a, const T& b) const {
    // std heap is a max-heap: "less" = worse. Lower f first; ties: nearer the goal first
    // (when f is held flat by a bound on the arrival time, this heads for the goal instead
    // of sweeping every state that can still make it), then larger g.
    if (a.f != b.f) return a.f > b.f;
    if (a.toGo != b.toGo) return a.toGo > b.toGo;
    return a.g < b.g;
  }
};
}  // namespace

void Sipp::buildIntervals(const std::vector<VertexConstraint>& cons) {
  for (VertexId v : touchedV_) {
    ivFirst_[v] = -1;
    ivCount_[v] = 0;
  }
  touchedV_.clear();
  ivs_.clear();
  ivVertex_.clear();
  if (cons.empty()) return;
  std::vector<VertexConstraint> sorted = cons;
  std::sort(sorted.begin(), sorted.end(), [](const VertexConstraint& a, const VertexConstraint& b) {
    return a.v != b.v ? a.v < b.v : a.t1 < b.t1;
  });
  for (size_t i = 0; i < sorted.size();) {
    const VertexId v = sorted[i].v;
    ivFirst_[v] = static_cast<int>(ivs_.size());
    touchedV_.push_back(v);
    double safeFrom = -kInf;  // start of the current safe interval
    for (; i < sorted.size() && sorted[i].v == v; ++i) {
      const VertexConstraint& c = sorted[i];
      if (!(c.t1 < c.t2)) continue;
      if (c.t1 >= safeFrom) {
        ivs_.push_back({std::max(safeFrom, 0.0), c.t1});
        ivVertex_.push_back(v);
        safeFrom = c.t2;
      } else {
        safeFrom = std::max(safeFrom, c.t2);  // overlaps the previous forbidden interval
      }
    }
    // Drop intervals that end before time 0.
    ivs_.push_back({std::max(safeFrom, 0.0), kInf});
    ivVertex_.push_back(v);
    int first = ivFirst_[v], count = static_cast<int>(ivs_.size()) - first;
    int w = first;
    for (int k = first; k < first + count; ++k)
      if (ivs_[k].hi >= 0 && ivs_[k].lo <= ivs_[k].hi) ivs_[w++] = ivs_[k];
    ivs_.resize(w);
    ivVertex_.resize(w);
    ivCount_[v] = w - first;
  }
}

void Sipp::buildMoveIndex(const std::vector<MoveConstraint>& cons) {
  for (const MoveConstraint& c : moves_) moveFirst_[c.from] = -1;
  moves_ = cons;
  std::sort(moves_.begin(), moves_.end(), [](const MoveConstraint& a, const MoveConstraint& b) {
    if (a.from != b.from) return a.from < b.from;
    if (a.to != b.to) return a.to < b.to;
    return a.t1 < b.t1;
  });
  for (int i = static_cast<int>(moves_.size()) - 1; i >= 0; --i) moveFirst_[moves_[i].from] = i;
}

const Sipp::SafeInterval* Sipp::intervals(VertexId v, int& count) const {
  static const SafeInterval kAlways{0, kInf};
  if (ivFirst_[v] < 0) {
    count = 1;
    return &kAlways;
  }
  count = ivCount_[v];
  return ivs_.data() + ivFirst_[v];
}

double Sipp::earliestDeparture(VertexId from, VertexId to, double t) const {
  int i = moveFirst_[from];
  if (i < 0) return t;
  for (; i < static_cast<int>(moves_.size()) && moves_[i].from == from; ++i) {
    const MoveConstraint& c = moves_[i];
    if (c.to != to) continue;
    if (c.t1 <= t && t < c.t2) t = c.t2;  // sorted by t1: one pass suffices
  }
  return t;
}

const std::vector<double>& Sipp::distancesTo(VertexId v) {
  auto it = distCache_.find(v);
  if (it != distCache_.end()) return it->second;
  // Bounded memory: about 2^22 distances (32 MiB) in all, then start afresh.
  if ((distCache_.size() + 1) * static_cast<size_t>(graph_.numVertices()) > (size_t{1} << 22))
    distCache_.clear();
  return distCache_.emplace(v, graph_.distancesTo(v)).first->second;
}

SippResult Sipp::plan(VertexId start, VertexId goal, double speed,
                      const std::vector<double>& distToGoal, const AgentConstraints& constraints,
                      const Deadline& deadline) {
  SippResult result;
  const int n = graph_.numVertices();
  if (numV_ != n) {
    numV_ = n;
    ivFirst_.assign(n, -1);
    ivCount_.assign(n, 0);
    moveFirst_.assign(n, -1);
    touchedV_.clear();
    moves_.clear();
  }
  if (!graph_.usable(start) || !graph_.usable(goal) || !(distToGoal[start] < kInf)) return result;
  buildIntervals(constraints.vertices);
  buildMoveIndex(constraints.moves);

  std::vector<MoveConstraint> landmarks = constraints.landmarks;
  std::sort(landmarks.begin(), landmarks.end(),
            [](const MoveConstraint& a, const MoveConstraint& b) { return a.t1 < b.t1; });
  const int K = static_cast<int>(landmarks.size());
  // A landmark whose whole window is forbidden by move constraints cannot be met: answer at
  // once instead of exhausting the graph (common under disjoint splitting).
  for (const MoveConstraint& m : landmarks)
    if (!(earliestDeparture(m.from, m.to, m.t1) < m.t2)) return result;
  // Per landmark L: its move's duration, and exact distances to its from-vertex.
  std::vector<double> lmDur(K);
  std::vector<const std::vector<double>*> toLm(K);
  for (int L = 0; L < K; ++L) {
    const MoveConstraint& m = landmarks[L];
    double w = kInf;
    for (int e = graph_.begin(m.from); e < graph_.end(m.from); ++e)
      if (graph_.to(e) == m.to) w = graph_.weight(e);
    if (!(w < kInf)) return result;  // landmark move not usable by this agent
    lmDur[L] = w / speed;
    toLm[L] = &distancesTo(m.from);
  }
  // The earliest time the goal can be reached when standing at v at time g with landmarks
  // L.. still ahead; +inf when some landmark window can no longer be met.
  auto completion = [&](VertexId v, int L, double g) {
    double t = g;
    VertexId at = v;
    for (int M = L; M < K; ++M) {
      const MoveConstraint& m = landmarks[M];
      const double start = std::max(t + (*toLm[M])[at] / speed, m.t1);
      if (!(start < m.t2)) return kInf;
      t = start + lmDur[M];
      at = m.to;
    }
    return t + distToGoal[at] / speed;
  };
  std::vector<double> lb(K + 1, 0);
  // Nothing arrives for good before the target's last (unbounded) safe interval opens. With
  // f flat at that bound, ties go to larger g, i.e. towards the target.
  {
    int gc = 0;
    const SafeInterval* gi = intervals(goal, gc);
    for (double& b : lb) b = std::max({b, gi[gc - 1].lo, constraints.finalArrivalFrom});
  }
  // Target constraint: one extra state per layer, the goal's last interval entered at or
  // after finalArrivalFrom (the only goal state then).
  const double arriveFrom = constraints.finalArrivalFrom;
  const bool targetConstrained = arriveFrom > 0;
  int goalLast = 0;
  {
    int gc = 0;
    intervals(goal, gc);
    goalLast = gc - 1;
  }
  const int finalSid = n + static_cast<int>(ivs_.size());
  const int perLayer = finalSid + (targetConstrained ? 1 : 0);
  const size_t total = static_cast<size_t>(perLayer) * (K + 1);
  if (stamp_.size() < total) {
    stamp_.resize(total, 0);
    g_.resize(total);
    depart_.resize(total);
    parent_.resize(total);
    closed_.resize(total);
  }
  if (++curStamp_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    curStamp_ = 1;
  }
  heap_.clear();
  HeapCmp cmp;
  auto push = [&](int sid, VertexId v, int L, double g, int par, double dep) {
    const size_t idx = sid + static_cast<size_t>(L) * perLayer;
    if (stamp_[idx] == curStamp_ && g_[idx] <= g) return;
    const double f = std::max(completion(v, L, g), lb[L]);
    if (!(f < kInf)) return;  // a landmark ahead can no longer be met
    stamp_[idx] = curStamp_;
    g_[idx] = g;
    parent_[idx] = par;
    depart_[idx] = dep;
    closed_[idx] = 0;
    heap_.push_back({f, g, L < K ? (*toLm[L])[v] : distToGoal[v], static_cast<int>(idx)});
    std::push_heap(heap_.begin(), heap_.end(), cmp);
  };
  auto vertexOfState = [&](int sid, int& k) -> VertexId {
    if (sid == finalSid) {
      k = goalLast;
      return goal;
    }
    if (sid < n) {
      k = 0;
      return sid;
    }
    const int j = sid - n;
    const VertexId v = ivVertex_[j];
    k = j - ivFirst_[v];
    return v;
  };

  {
    int cnt = 0;
    const SafeInterval* iv = intervals(start, cnt);
    if (cnt == 0 || iv[0].lo > 0) return result;  // the agent may not be at its start at t = 0
    push(stateId(start, 0), start, 0, 0.0, -1, 0.0);
  }

  int goalIdx = -1;
  while (!heap_.empty()) {
    if ((result.expanded & 255) == 0 && deadline.expired()) {
      result.status = SippResult::Status::Timeout;
      return result;
    }
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const HeapItem item = heap_.back();
    heap_.pop_back();
    const int idx = item.state;
    if (closed_[idx] || item.g > g_[idx]) continue;
    closed_[idx] = 1;
    ++result.expanded;
    const int L = idx / perLayer, sid = idx % perLayer;
    int k = 0;
    const VertexId v = vertexOfState(sid, k);
    int cnt = 0;
    const SafeInterval* ivV = intervals(v, cnt);
    const double g = item.g, leaveBy = ivV[k].hi;
    if (v == goal && L == K && leaveBy == kInf && (!targetConstrained || sid == finalSid)) {
      goalIdx = idx;
      break;
    }
    for (int e = graph_.begin(v); e < graph_.end(v); ++e) {
      const VertexId w = graph_.to(e);
      const double dur = graph_.weight(e) / speed;
      int wc = 0;
      const SafeInterval* ivW = intervals(w, wc);
      const bool isLandmark = L < K && landmarks[L].from == v && landmarks[L].to == w;
      for (int j = 0; j < wc; ++j) {
        const double lo = std::max(g, ivW[j].lo - dur), hi = std::min(leaveBy, ivW[j].hi - dur);
        if (lo > hi) {
          if (ivW[j].lo - dur > leaveBy) break;  // later intervals are later still
          continue;
        }
        const bool intoFinal = targetConstrained && w == goal && j == goalLast;
        // Pushes departure at t (arrival t + dur) in layer L2; into the goal's last interval
        // under a target constraint, an arrival before T also tries arriving at T.
        auto relax = [&](double t, int L2, double windowEnd) {
          if (!(t <= hi && t < windowEnd && t < kInf)) return;
          if (!intoFinal || L2 != K) {  // (final arrivals only after the last landmark)
            push(stateId(w, j), w, L2, t + dur, idx, t);
            return;
          }
          if (t + dur >= arriveFrom) {
            push(finalSid, w, L2, t + dur, idx, t);
            return;
          }
          push(stateId(w, j), w, L2, t + dur, idx, t);
          const double late = earliestDeparture(v, w, arriveFrom - dur);
          if (late <= hi && late < windowEnd && late < kInf) push(finalSid, w, L2, late + dur, idx, late);
        };
        relax(earliestDeparture(v, w, lo), L, kInf);
        if (isLandmark) {
          const MoveConstraint& m = landmarks[L];
          relax(earliestDeparture(v, w, std::max(lo, m.t1)), L + 1, m.t2);
        }
      }
    }
  }
  if (goalIdx < 0) return result;

  // Reconstruct: each state knows its parent and the departure time from it.
  std::vector<int> chain;
  for (int idx = goalIdx; idx >= 0; idx = parent_[idx]) chain.push_back(idx);
  std::reverse(chain.begin(), chain.end());
  TimedPath path;
  for (size_t c = 0; c < chain.size(); ++c) {
    int k = 0;
    const VertexId v = vertexOfState(chain[c] % perLayer, k);
    if (c > 0) {
      const double dep = depart_[chain[c]];
      if (dep > path.back().t) path.push_back({dep, path.back().v});
    }
    path.push_back({g_[chain[c]], v});
  }
  result.status = SippResult::Status::Found;
  result.cost = path.back().t;
  result.path = std::move(path);
  return result;
}

}  // namespace mapf
