#include <mapf/continuous/sipp.hpp>

#include <algorithm>
#include <cmath>

#include <mapf/continuous/conflict_avoidance.hpp>
#include <mapf/continuous/constraint_intervals.hpp>
#include <mapf/continuous/disc_motion.hpp>
#include <mapf/continuous/goal_distances.hpp>
#include <mapf/search/focal_list.hpp>

namespace mapf {

namespace {
struct HeapCmp {
  template <class T>
  bool operator()(const T& a, const T& b) const {
    // std heap is a max-heap: "less" = worse. Lower f first; ties: nearer the goal first
    // (when f is held flat by a bound on the arrival time, this heads for the goal instead
    // of sweeping every state that can still make it), then larger g.
    if (a.f != b.f) return a.f > b.f;
    // (Fewer conflicts: the optimal search's tie-breaking by the other agents' paths; the
    // count is 0 without them.)
    if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
    if (a.toGo != b.toGo) return a.toGo > b.toGo;
    return a.g < b.g;
  }
};
// The focal variant's FOCAL order: fewer conflicts first, then the order above.
struct FocalCmp {
  template <class T>
  bool operator()(const T& a, const T& b) const {
    if (a.conflicts != b.conflicts) return a.conflicts < b.conflicts;
    return HeapCmp()(b, a);
  }
};
}  // namespace

Sipp::Sipp(const AgentGraph& graph)
    : graph_(graph), constraintIntervals_(std::make_unique<ConstraintIntervals>(graph)) {}

Sipp::~Sipp() = default;

const std::vector<double>& Sipp::distancesTo(VertexId v) {
  auto it = distCache_.find(v);
  if (it != distCache_.end()) return it->second;
  // Bounded memory: about 2^22 distances (32 MiB) in all, then start afresh.
  if ((distCache_.size() + 1) * static_cast<size_t>(graph_.numVertices()) > (size_t{1} << 22))
    distCache_.clear();
  return distCache_.emplace(v, graph_.distancesTo(v)).first->second;
}

int Sipp::newStates(VertexId v, int intervals, int layers) {
  const int first = static_cast<int>(states_.size());
  for (int L = 0; L < layers; ++L)
    for (int k = 0; k < intervals; ++k)
      states_.push_back(State{v, -1, k, L, kInf, 0, false, 0});
  return first;
}

template <class Constraints>
int Sipp::blockOf(VertexId v, Constraints& cons) {
  Block& b = blocks_[v];
  if (b.stamp == curStamp_) return b.first;
  b.stamp = curStamp_;
  b.ivs = cons.safeIntervals(v, b.count);
  if (softSplit_ && v != softGoal_) splitAtOthers(v, b);
  b.first = newStates(v, b.count, layers_);
  return b.first;
}

void Sipp::splitAtOthers(VertexId v, Block& b) {
  if (static_cast<int>(pieces_.size()) != graph_.numVertices()) pieces_.resize(graph_.numVertices());
  softSplit_->others->occupied(softSplit_->agent, v, occupied_);
  if (occupied_.empty()) return;
  std::vector<SafeInterval>& out = pieces_[v];
  out.clear();
  size_t o = 0;
  for (int k = 0; k < b.count; ++k) {
    const SafeInterval iv = b.ivs[k];
    double lo = iv.lo;
    while (o < occupied_.size() && occupied_[o].hi <= lo) ++o;
    for (size_t c = o; c < occupied_.size() && occupied_[c].lo < iv.hi; ++c)
      for (double cut : {occupied_[c].lo, occupied_[c].hi})
        if (lo < cut && cut < iv.hi) {
          out.push_back({lo, cut});
          lo = cut;
        }
    out.push_back({lo, iv.hi});
  }
  b.ivs = out.data();
  b.count = static_cast<int>(out.size());
}

SippResult Sipp::plan(VertexId start, VertexId goal, double speed,
                      const std::vector<double>& distToGoal, const AgentConstraints& constraints,
                      const Deadline& deadline, const SippFocal* focal) {
  constraintIntervals_->set(constraints.vertices, constraints.moves);
  return search(start, goal, speed, [&distToGoal](VertexId v) { return distToGoal[v]; },
                *constraintIntervals_, constraints.landmarks, constraints.finalArrivalFrom, true,
                deadline, focal);
}

SippResult Sipp::plan(VertexId start, VertexId goal, double speed, GoalDistances& distToGoal,
                      SippConstraints& constraints, const Deadline& deadline) {
  return search(start, goal, speed, distToGoal, constraints, {}, -kInf, false, deadline, nullptr);
}

template <class Constraints, class Dist>
SippResult Sipp::search(VertexId start, VertexId goal, double speed, Dist&& distToGoal,
                        Constraints& cons,
                        const std::vector<MoveConstraint>& landmarkMoves, double arriveFrom,
                        bool flatBound, const Deadline& deadline, const SippFocal* focal) {
  SippResult result;
  // Focal variant: safe intervals cut where the other agents pass (see sipp.hpp). The goal
  // keeps its intervals (its last one is the arrival for good, and the flat bound below).
  softSplit_ = focal && focal->w > 1 && focal->others ? focal : nullptr;
  softGoal_ = goal;
  const int n = graph_.numVertices();
  if (static_cast<int>(blocks_.size()) != n) {
    blocks_.assign(n, Block{});
    curStamp_ = 0;
  }
  if (!graph_.usable(start) || !graph_.usable(goal) || !(distToGoal(start) < kInf)) return result;

  // Landmarks in time order, each with its edge, duration and distances to its from-vertex.
  std::vector<Landmark> landmarks;
  for (const MoveConstraint& m : landmarkMoves) {
    int edge = -1;
    for (int e = graph_.begin(m.from); e < graph_.end(m.from); ++e)
      if (graph_.to(e) == m.to) edge = e;
    if (edge < 0) return result;  // landmark move not usable by this agent
    landmarks.push_back({m, edge, graph_.weight(edge) / speed, nullptr});
  }
  std::sort(landmarks.begin(), landmarks.end(),
            [](const Landmark& a, const Landmark& b) { return a.move.t1 < b.move.t1; });
  const int K = static_cast<int>(landmarks.size());
  // A landmark whose whole window is forbidden cannot be met: answer at once instead of
  // exhausting the graph (common under disjoint splitting).
  for (const Landmark& l : landmarks)
    if (!(cons.earliestDeparture(l.move.from, l.edge, l.move.t1) < l.move.t2)) return result;
  for (Landmark& l : landmarks) l.distTo = &distancesTo(l.move.from);

  // New search: fresh state blocks.
  layers_ = K + 1;
  if (++curStamp_ == 0) {
    blocks_.assign(n, Block{});
    curStamp_ = 1;
  }
  states_.clear();
  heap_.clear();

  // The earliest time the goal can be reached when standing at v at time g with landmarks
  // L.. still ahead; +inf when some landmark window can no longer be met.
  auto completion = [&](VertexId v, int L, double g) {
    double t = g;
    VertexId at = v;
    for (int M = L; M < K; ++M) {
      const MoveConstraint& m = landmarks[M].move;
      const double begin = std::max(t + (*landmarks[M].distTo)[at] / speed, m.t1);
      if (!(begin < m.t2)) return kInf;
      t = begin + landmarks[M].duration;
      at = m.to;
    }
    return t + distToGoal(at) / speed;
  };
  blockOf(goal, cons);
  const int goalLast = blocks_[goal].count - 1;
  if (goalLast < 0) return result;  // the agent may never be at its goal
  // Nothing arrives for good before the target's last (unbounded) safe interval opens. With
  // f flat at that bound (flatBound), ties go to larger g, i.e. towards the target; a state
  // may then be closed before its earliest arrival and is reopened when that is found.
  // Without, f = g + h is consistent (plain A* order, no reopening): under many
  // reservations (prioritized planning) the target's last interval often opens late, and the
  // reopenings under the flat bound cost several times the expansions.
  const double lb = flatBound ? std::max(blocks_[goal].ivs[goalLast].lo, arriveFrom) : -kInf;
  // Target constraint: one extra state, the goal's last interval entered at or after
  // arriveFrom in the last layer (the only goal state then).
  const bool targetConstrained = arriveFrom > 0;
  const int finalSid = targetConstrained ? newStates(goal, 1, 1) : -1;
  if (targetConstrained) {  // the goal's last interval, after every landmark
    states_[finalSid].k = goalLast;
    states_[finalSid].L = K;
  }

  HeapCmp cmp;
  const bool useFocal = focal && focal->w > 1;
  // w = 1 with the other agents' paths: the optimal search, its ties in f broken by fewest
  // conflicts with them (the conflict avoidance table of CBS's low level).
  const bool tieBreak = !useFocal && focal && focal->others;
  FocalList<HeapItem, FocalCmp> focalList(useFocal ? focal->w : 1);

  // Focal variant: the other agents that the step from `par` (waiting there until `dep`,
  // then moving to v, arriving at g) collides with, and for a final arrival the rest at v.
  auto stepConflicts = [&](int sid, VertexId v, int L, double g, int par, double dep) {
    if (par < 0 || !focal->others) return 0;
    const State& ps = states_[par];
    const ConflictAvoidance& others = *focal->others;
    int n = ps.conflicts;
    if (dep > ps.g) n += others.count(focal->agent, ps.v, ps.v, ps.g, dep);
    if (ps.v != v) n += others.count(focal->agent, ps.v, v, dep, g);
    const bool final = v == goal && L == K && blocks_[v].ivs[states_[sid].k].hi == kInf &&
                       (!targetConstrained || sid == finalSid);
    if (final) n += others.count(focal->agent, v, v, g, kInf);
    return n;
  };
  auto push = [&](int sid, VertexId v, int L, double g, int par, double dep) {
    State& st = states_[sid];
    if (st.g <= g) return;
    const double raw = completion(v, L, g), f = std::max(raw, lb);
    if (!(f < kInf)) return;  // a landmark ahead can no longer be met
    st.g = g;
    st.parent = par;
    st.depart = dep;
    st.closed = false;  // (f is held flat by lb, so a closed state can still improve)
    const double toGo = L < K ? (*landmarks[L].distTo)[v] : distToGoal(v);
    if (useFocal) {
      st.conflicts = stepConflicts(sid, v, L, g, par, dep);
      focalList.push(f, f, {f, g, toGo, sid, st.conflicts});
      return;
    }
    int key = 0;
    if (tieBreak) {
      st.conflicts = stepConflicts(sid, v, L, g, par, dep);
      // On the plateau that the bound holds flat (and at its edge, where the goal is), the
      // order stays the one above, heading for the goal: by conflicts it would sweep the
      // whole plateau first.
      if (raw > lb) key = st.conflicts;
    }
    heap_.push_back({f, g, toGo, sid, key});
    std::push_heap(heap_.begin(), heap_.end(), cmp);
  };
  auto stale = [&](const HeapItem& it) { return states_[it.state].closed || it.g > states_[it.state].g; };
  {
    const int first = blockOf(start, cons);
    if (blocks_[start].count == 0 || blocks_[start].ivs[0].lo > 0)
      return result;  // the agent may not be at its start at t = 0
    push(first, start, 0, 0.0, -1, 0.0);
  }

  int goalSid = -1;
  while (useFocal ? !focalList.empty() : !heap_.empty()) {
    // Every 32 expansions: with a thousand earlier agents one expansion's unsafe intervals
    // can take a millisecond, and the limit must hold to a few.
    if ((result.expanded & 31) == 0 && deadline.expired()) {
      result.status = SippResult::Status::Timeout;
      return result;
    }
    HeapItem item;
    if (useFocal) {
      if (!focalList.pop(item, stale)) break;
    } else {
      std::pop_heap(heap_.begin(), heap_.end(), cmp);
      item = heap_.back();
      heap_.pop_back();
    }
    const int sid = item.state;
    if (states_[sid].closed || item.g > states_[sid].g) continue;
    states_[sid].closed = true;
    ++result.expanded;
    const VertexId v = states_[sid].v;
    const int L = states_[sid].L;
    const double g = item.g, leaveBy = blocks_[v].ivs[states_[sid].k].hi;
    if (v == goal && L == K && leaveBy == kInf && (!targetConstrained || sid == finalSid)) {
      goalSid = sid;
      break;
    }
    if (softSplit_) {  // wait on into the next piece of the same safe interval
      const Block& b = blocks_[v];
      const int k = states_[sid].k;
      if (sid != finalSid && k + 1 < b.count && b.ivs[k + 1].lo <= leaveBy)
        push(b.first + L * b.count + k + 1, v, L, b.ivs[k + 1].lo, sid, b.ivs[k + 1].lo);
    }
    for (int e = graph_.begin(v); e < graph_.end(v); ++e) {
      const VertexId w = graph_.to(e);
      const double dur = graph_.weight(e) / speed;
      const int wBlock = blockOf(w, cons);
      const int wc = blocks_[w].count;
      const SafeInterval* ivW = blocks_[w].ivs;
      const bool isLandmark = L < K && landmarks[L].move.from == v && landmarks[L].move.to == w;
      // Intervals of w that end before the agent could arrive are skipped (busy vertices
      // have many).
      const int j0 = static_cast<int>(
          std::partition_point(ivW, ivW + wc,
                               [&](const SafeInterval& iv) { return iv.hi - dur < g; }) -
          ivW);
      for (int j = j0; j < wc; ++j) {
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
            push(wBlock + L2 * wc + j, w, L2, t + dur, sid, t);
            return;
          }
          if (t + dur >= arriveFrom) {
            push(finalSid, w, L2, t + dur, sid, t);
            return;
          }
          push(wBlock + L2 * wc + j, w, L2, t + dur, sid, t);
          const double late = cons.earliestDeparture(v, e, arriveFrom - dur);
          if (late <= hi && late < windowEnd && late < kInf) push(finalSid, w, L2, late + dur, sid, late);
        };
        relax(cons.earliestDeparture(v, e, lo), L, kInf);
        if (isLandmark) {
          const MoveConstraint& m = landmarks[L].move;
          relax(cons.earliestDeparture(v, e, std::max(lo, m.t1)), L + 1, m.t2);
        }
      }
    }
  }
  if (goalSid < 0) return result;

  // Reconstruct: each state knows its parent and the departure time from it.
  std::vector<int> chain;
  for (int s = goalSid; s >= 0; s = states_[s].parent) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  TimedPath path;
  for (size_t c = 0; c < chain.size(); ++c) {
    const State& st = states_[chain[c]];
    if (c > 0 && st.v == path.back().v) continue;  // waiting on (focal variant's pieces)
    if (c > 0 && st.depart > path.back().t) path.push_back({st.depart, path.back().v});
    path.push_back({st.g, st.v});
  }
  result.status = SippResult::Status::Found;
  result.cost = path.back().t;
  result.lowerBound = useFocal ? std::min(result.cost, focalList.lowerBound()) : result.cost;
  result.path = std::move(path);
  return result;
}

}  // namespace mapf
