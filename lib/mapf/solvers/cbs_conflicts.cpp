#include <mapf/solvers/cbs_conflicts.hpp>

#include <algorithm>

#include <mapf/solvers/cbs_target_reasoning.hpp>

namespace mapf {

namespace {

ConflictPtr twoWay(ConflictKind kind, int t, int a, Constraint ca, int b, Constraint cb) {
  auto c = std::make_shared<Conflict>();
  c->kind = kind;
  c->t = t;
  c->agents = {a, b};
  c->branches = {{ca}, {cb}};
  return c;
}

}  // namespace

ConflictFinder::ConflictFinder(const Rules& rules, int numVertices)
    : rules_(rules),
      vertex_(rules.forbidden.forbids(ConflictKind::Vertex)),
      edge_(rules.forbidden.forbids(ConflictKind::Edge)),
      swapping_(rules.forbidden.forbids(ConflictKind::Swapping)),
      following_(rules.forbidden.forbids(ConflictKind::Following)),
      firstMover_(numVertices, -1),
      color_(numVertices, 0),
      mark_(numVertices, 0) {}

void ConflictFinder::markPath(const DiscretePath& p) {
  if (++markStamp_ == 0) {  // wrapped around: start afresh
    std::fill(mark_.begin(), mark_.end(), 0);
    markStamp_ = 1;
  }
  for (VertexId v : p) mark_[v] = markStamp_;
}

VertexId ConflictFinder::pos(const DiscretePath& p, int t) const {
  const int n = static_cast<int>(p.size());
  if (t < n) return p[t];
  return rules_.atTarget == AtTarget::Stay ? p.back() : kNoVertex;
}

ConflictPtr ConflictFinder::followingConflict(int leader, int follower, VertexId v, int t) const {
  // Either the leader is not at v at t-1, or the follower does not enter v at t. When vertex
  // conflicts are forbidden the follower may simply not be at v at t: staying there from t-1
  // would meet the leader at t-1.
  const Constraint onFollower =
      vertex_ ? Constraint::vertex(follower, v, t) : Constraint::enter(follower, v, t);
  return twoWay(ConflictKind::Following, t, leader, Constraint::vertex(leader, v, t - 1), follower,
                onFollower);
}

ConflictPtr ConflictFinder::pairConflict(int a, const DiscretePath& pa, int b,
                                         const DiscretePath& pb) const {
  return scanPair(a, pa, b, pb, nullptr);
}

void ConflictFinder::allPairConflicts(int a, const DiscretePath& pa, int b,
                                      const DiscretePath& pb, std::vector<ConflictPtr>& out) const {
  scanPair(a, pa, b, pb, &out);
}

ConflictPtr ConflictFinder::scanPair(int a, const DiscretePath& pa, int b, const DiscretePath& pb,
                                     std::vector<ConflictPtr>* all) const {
  const int last = static_cast<int>(std::max(pa.size(), pb.size())) - 1;
  VertexId ua = kNoVertex, ub = kNoVertex;  // positions at t-1
  // With `all`, every conflict (at most one per time step) is collected; else the first returns.
  auto found = [&](ConflictPtr c) {
    if (all) all->push_back(c);
    return all ? nullptr : c;
  };
  for (int t = 0; t <= last; ++t) {
    const VertexId va = pos(pa, t), vb = pos(pb, t);
    ConflictPtr c;
    if (vertex_ && va != kNoVertex && va == vb) {
      if (target_ && t >= static_cast<int>(pa.size()) - 1 && va == pa.back())
        c = targetConflict(a, va, b, t);
      else if (target_ && t >= static_cast<int>(pb.size()) - 1 && vb == pb.back())
        c = targetConflict(b, vb, a, t);
      else
        c = twoWay(ConflictKind::Vertex, t, a, Constraint::vertex(a, va, t), b,
                 Constraint::vertex(b, vb, t));
    } else if (t > 0) {
      const bool aMoves = ua != kNoVertex && va != kNoVertex && ua != va;
      const bool bMoves = ub != kNoVertex && vb != kNoVertex && ub != vb;
      if (edge_ && aMoves && bMoves && ua == ub && va == vb)
        c = twoWay(ConflictKind::Edge, t, a, Constraint::edge(a, ua, va, t), b,
                   Constraint::edge(b, ub, vb, t));
      else if (swapping_ && aMoves && bMoves && ua == vb && va == ub)
        c = twoWay(ConflictKind::Swapping, t, a, Constraint::edge(a, ua, va, t), b,
                   Constraint::edge(b, ub, vb, t));
      else if (following_ && aMoves && ub == va)
        c = followingConflict(b, a, va, t);
      else if (following_ && bMoves && ua == vb)
        c = followingConflict(a, b, vb, t);
    }
    if (c) {
      if (ConflictPtr first = found(std::move(c))) return first;
    }
    ua = va;
    ub = vb;
  }
  return nullptr;
}

void ConflictFinder::cycleConflicts(const std::vector<const DiscretePath*>& paths,
                                    std::vector<ConflictPtr>& out) {
  if (!cyclesForbidden()) return;
  const int n = static_cast<int>(paths.size());
  int last = 0;
  for (const DiscretePath* p : paths) last = std::max(last, static_cast<int>(p->size()) - 1);
  nextMover_.assign(n, -1);
  std::vector<VertexId> origins;  // vertices with movers at this step
  struct Frame {
    VertexId v;
    int agent;  // next agent to try from v (-1: exhausted)
  };
  std::vector<Frame> stack;
  std::vector<int> via;  // via[k]: agent that moved from stack[k].v to stack[k+1].v

  for (int t = 1; t <= last; ++t) {
    origins.clear();
    for (int i = 0; i < n; ++i) {
      const VertexId u = pos(*paths[i], t - 1), v = pos(*paths[i], t);
      if (u == kNoVertex || v == kNoVertex || u == v) continue;
      if (firstMover_[u] == -1) origins.push_back(u);
      nextMover_[i] = firstMover_[u];
      firstMover_[u] = i;
    }
    bool found = false;
    for (VertexId root : origins) {
      if (found || color_[root] != 0) continue;
      stack.assign(1, {root, firstMover_[root]});
      via.clear();
      color_[root] = 1;
      while (!stack.empty() && !found) {
        Frame& top = stack.back();
        if (top.agent == -1) {
          color_[top.v] = 2;
          stack.pop_back();
          if (!via.empty()) via.pop_back();
          continue;
        }
        const int i = top.agent;
        top.agent = nextMover_[i];
        const VertexId w = pos(*paths[i], t);
        if (color_[w] == 1) {
          // back edge: the cycle runs from w's frame to the top, closed by agent i
          size_t k = 0;
          while (stack[k].v != w) ++k;
          std::vector<int> agents(via.begin() + k, via.end());
          agents.push_back(i);
          if (agents.size() >= 3) {
            auto c = std::make_shared<Conflict>();
            c->kind = ConflictKind::Cycle;
            c->t = t;
            c->agents = agents;
            for (int m : agents)
              c->branches.push_back(
                  {Constraint::edge(m, pos(*paths[m], t - 1), pos(*paths[m], t), t)});
            out.push_back(std::move(c));
            found = true;
          }
        } else if (color_[w] == 0 && firstMover_[w] != -1) {
          color_[w] = 1;
          via.push_back(i);
          stack.push_back({w, firstMover_[w]});
        }
      }
    }
    for (VertexId u : origins) {
      firstMover_[u] = -1;
      color_[u] = 0;
    }
  }
}

}  // namespace mapf
