#include <mapf/solvers/cbsh_triple_dependency.hpp>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace mapf {

namespace {

// One agent's MDD as layers of indices; past its last level the agent stays at its goal
// (stay-at-target) or is absent, one state with itself as its only successor.
struct Layers {
  const Mdd& m;
  int depth() const { return m.depth(); }
  VertexId vertex(int t, int i) const {
    if (t <= depth()) return m.levels[t][i];
    return m.atTarget == AtTarget::Stay ? m.goal : kNoVertex;
  }
  // successors of state i at t: indices [begin, end) into kids(t), or the one state 0
  const int* kidsBegin(int t, int i) const {
    return t >= depth() ? &kZero : m.kids[t].data() + m.kidOffsets[t][i];
  }
  const int* kidsEnd(int t, int i) const {
    return t >= depth() ? &kZero + 1 : m.kids[t].data() + m.kidOffsets[t][i + 1];
  }
  static const int kZero;
};
const int Layers::kZero = 0;

struct Clash {
  bool vertex, edge, swapping;
  // Whether one agent's move u -> u2 and another's w -> w2, arriving at one time, conflict.
  bool operator()(VertexId u, VertexId u2, VertexId w, VertexId w2) const {
    if (u2 == kNoVertex || w2 == kNoVertex) return false;
    if (vertex && u2 == w2) return true;
    const bool aMoves = u != kNoVertex && u != u2;
    const bool bMoves = w != kNoVertex && w != w2;
    if (swapping && aMoves && bMoves && u2 == w && w2 == u) return true;
    return edge && aMoves && bMoves && u == w && u2 == w2;
  }
};

constexpr int kBits = 21;  // per agent in a packed joint state
constexpr uint64_t kMask = (uint64_t{1} << kBits) - 1;
constexpr size_t kTableLimit = size_t{1} << 22;  // stamped joint states (16 MB)

}  // namespace

namespace {

uint64_t packPair(int i, int j) { return (static_cast<uint64_t>(i) << 32) | static_cast<uint32_t>(j); }
int firstOf(uint64_t s) { return static_cast<int>(s >> 32); }
int secondOf(uint64_t s) { return static_cast<int>(s & 0xFFFFFFFFu); }

Clash clashOf(const Rules& rules) {
  return {rules.forbidden.forbids(ConflictKind::Vertex), rules.forbidden.forbids(ConflictKind::Edge),
          rules.forbidden.forbids(ConflictKind::Swapping)};
}

// Calls f(successor) for every conflict-free joint move of the pair out of state s at t.
template <class F>
void forPairMoves(const Layers& la, const Layers& lb, const Clash& clash, int t, uint64_t s, F&& f) {
  const int i = firstOf(s), j = secondOf(s);
  const VertexId u = la.vertex(t, i), w = lb.vertex(t, j);
  for (const int* pi = la.kidsBegin(t, i); pi != la.kidsEnd(t, i); ++pi)
    for (const int* pj = lb.kidsBegin(t, j); pj != lb.kidsEnd(t, j); ++pj)
      if (!clash(u, la.vertex(t + 1, *pi), w, lb.vertex(t + 1, *pj))) f(packPair(*pi, *pj));
}

}  // namespace

PairJoint::PairJoint(std::shared_ptr<const Mdd> a, std::shared_ptr<const Mdd> b, const Rules& rules,
                     size_t maxLevel)
    : a_(std::move(a)), b_(std::move(b)), rules_(rules) {
  if (a_->levels.empty() || b_->levels.empty()) return;
  const Layers la{*a_}, lb{*b_};
  const Clash clash = clashOf(rules_);
  last_ = std::max(a_->depth(), b_->depth());
  known_ = true;
  if (clash(kNoVertex, la.vertex(0, 0), kNoVertex, lb.vertex(0, 0))) {
    dependent_ = true;
    return;
  }
  levels_.resize(last_ + 1);
  levels_[0] = {packPair(0, 0)};
  thread_local std::vector<uint32_t> seen;  // stamped (i, j) of the level being built
  thread_local uint32_t stamp = 0;
  for (int t = 1; t <= last_; ++t) {
    std::vector<uint64_t>& next = levels_[t];
    const size_t wb = t <= b_->depth() ? b_->levels[t].size() : 1;
    const size_t wa = t <= a_->depth() ? a_->levels[t].size() : 1;
    if (seen.size() < wa * wb) seen.resize(wa * wb, 0);
    if (++stamp == 0) {
      std::fill(seen.begin(), seen.end(), 0);
      stamp = 1;
    }
    for (uint64_t s : levels_[t - 1])
      forPairMoves(la, lb, clash, t - 1, s, [&](uint64_t n) {
        uint32_t& mark = seen[static_cast<size_t>(firstOf(n)) * wb + secondOf(n)];
        if (mark == stamp) return;
        mark = stamp;
        next.push_back(n);
      });
    work_ += static_cast<long long>(levels_[t - 1].size());
    std::sort(next.begin(), next.end());
    if (next.empty() || next.size() > maxLevel) {
      dependent_ = next.empty();
      known_ = dependent_;
      levels_.clear();
      return;
    }
  }
  // Backward: keep the states with a kept successor (every state of the last layer is an end).
  for (int t = last_ - 1; t >= 0; --t) {
    const std::vector<uint64_t>& below = levels_[t + 1];
    std::vector<uint64_t>& level = levels_[t];
    work_ += static_cast<long long>(level.size());
    size_t kept = 0;
    for (uint64_t s : level) {
      bool alive = false;
      forPairMoves(la, lb, clash, t, s, [&](uint64_t n) {
        if (!alive) alive = std::binary_search(below.begin(), below.end(), n);
      });
      if (alive) level[kept++] = s;
    }
    level.resize(kept);
  }
  usedA_.resize(last_ + 1);
  usedB_.resize(last_ + 1);
  for (int t = 0; t <= last_; ++t) {
    for (uint64_t s : levels_[t]) {
      usedA_[t].push_back(la.vertex(t, firstOf(s)));
      usedB_[t].push_back(lb.vertex(t, secondOf(s)));
    }
    for (std::vector<VertexId>* v : {&usedA_[t], &usedB_[t]}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
      anywhere_.insert(anywhere_.end(), v->begin(), v->end());
    }
  }
  anywhere_.push_back(la.vertex(last_ + 1, 0));
  anywhere_.push_back(lb.vertex(last_ + 1, 0));
  std::sort(anywhere_.begin(), anywhere_.end());
  anywhere_.erase(std::unique(anywhere_.begin(), anywhere_.end()), anywhere_.end());
}

bool PairJoint::meets(const DiscretePath& p, bool stays) const {
  if (!known_ || dependent_ || p.empty()) return false;
  const Layers la{*a_}, lb{*b_};
  const int end = static_cast<int>(p.size()) - 1;
  auto in = [](const std::vector<VertexId>& s, VertexId v) {
    return std::binary_search(s.begin(), s.end(), v);
  };
  // first untimed: most paths never come near the pair's choices
  bool near = false;
  for (VertexId v : p)
    if ((near = in(anywhere_, v))) break;
  if (!near) return false;
  for (int t = 0; t <= std::max(end, last_); ++t) {
    if (t > end && !stays) break;
    const VertexId v = p[std::min(t, end)];
    if (t <= last_ ? in(usedA_[t], v) || in(usedB_[t], v)
                   : v == la.vertex(t, 0) || v == lb.vertex(t, 0))
      return true;
  }
  return false;
}

bool PairJoint::avoidable(const DiscretePath& p, bool stays) const {
  if (!known_ || dependent_ || p.empty()) return false;
  const Layers la{*a_}, lb{*b_};
  const Clash clash = clashOf(rules_);
  const int end = static_cast<int>(p.size()) - 1;
  auto pos = [&](int t) { return t <= end ? p[t] : stays ? p[end] : kNoVertex; };
  // Whether the pair, both at rest after the last layer, stays clear of p there.
  auto restClear = [&]() {
    const VertexId ra = la.vertex(last_ + 1, 0), rb = lb.vertex(last_ + 1, 0);
    for (int t = last_ + 1; t <= end + 1; ++t)
      if (clash(pos(t - 1), pos(t), ra, ra) || clash(pos(t - 1), pos(t), rb, rb)) return false;
    return true;
  };
  if (!restClear()) return false;
  if (clash(kNoVertex, pos(0), kNoVertex, la.vertex(0, 0)) ||
      clash(kNoVertex, pos(0), kNoVertex, lb.vertex(0, 0)))
    return false;
  std::vector<std::vector<char>> dead(last_ + 1);
  for (int t = 0; t <= last_; ++t) dead[t].assign(levels_[t].size(), 0);
  // depth first over the kept joint states, each move also clear of p's move
  auto search = [&](auto&& self, int t, size_t idx) -> bool {
    ++work_;
    if (t == last_) return true;
    const uint64_t s = levels_[t][idx];
    const VertexId u = la.vertex(t, firstOf(s)), w = lb.vertex(t, secondOf(s));
    bool found = false;
    forPairMoves(la, lb, clash, t, s, [&](uint64_t n) {
      if (found) return;
      const std::vector<uint64_t>& below = levels_[t + 1];
      auto it = std::lower_bound(below.begin(), below.end(), n);
      if (it == below.end() || *it != n) return;
      const size_t k = static_cast<size_t>(it - below.begin());
      if (dead[t + 1][k]) return;
      const VertexId u2 = la.vertex(t + 1, firstOf(n)), w2 = lb.vertex(t + 1, secondOf(n));
      if (clash(pos(t), pos(t + 1), u, u2) || clash(pos(t), pos(t + 1), w, w2)) return;
      if (self(self, t + 1, k)) found = true;
      else dead[t + 1][k] = 1;
    });
    return found;
  };
  return search(search, 0, 0);
}

bool PairJoint::dependentWith(const Mdd& x, size_t maxLevel) const {
  if (!known_ || dependent_ || x.levels.empty()) return false;
  const Layers la{*a_}, lb{*b_}, lx{x};
  const Clash clash = clashOf(rules_);
  const int last = std::max(last_, x.depth());
  // the pair's state index in its kept layer t (after last_ it rests in its one final state)
  auto layerOf = [&](int t) { return std::min(t, last_); };
  auto pairVertex = [&](const Layers& l, int t, size_t idx, bool first) {
    const uint64_t s = levels_[layerOf(t)][idx];
    return l.vertex(t, first ? firstOf(s) : secondOf(s));
  };
  const VertexId x0 = lx.vertex(0, 0);
  if (clash(kNoVertex, x0, kNoVertex, la.vertex(0, 0)) || clash(kNoVertex, x0, kNoVertex, lb.vertex(0, 0)))
    return true;
  thread_local std::vector<uint32_t> seen;
  thread_local uint32_t stamp = 0;
  std::vector<uint64_t> level{0}, next;  // packed (pair index << 32 | x index)
  for (int t = 1; t <= last; ++t) {
    next.clear();
    const size_t wx = t <= x.depth() ? x.levels[t].size() : 1;
    const std::vector<uint64_t>& below = levels_[layerOf(t)];
    if (seen.size() < below.size() * wx) seen.resize(below.size() * wx, 0);
    if (++stamp == 0) {
      std::fill(seen.begin(), seen.end(), 0);
      stamp = 1;
    }
    work_ += static_cast<long long>(level.size());
    for (uint64_t s : level) {
      const size_t pi = static_cast<size_t>(s >> 32);
      const int k = static_cast<int>(s & 0xFFFFFFFFu);
      const VertexId u = pairVertex(la, t - 1, pi, true), w = pairVertex(lb, t - 1, pi, false);
      const VertexId v = lx.vertex(t - 1, k);
      auto withPair = [&](size_t ni) {
        const VertexId u2 = pairVertex(la, t, ni, true), w2 = pairVertex(lb, t, ni, false);
        for (const int* pk = lx.kidsBegin(t - 1, k); pk != lx.kidsEnd(t - 1, k); ++pk) {
          const VertexId v2 = lx.vertex(t, *pk);
          if (clash(u, u2, v, v2) || clash(w, w2, v, v2)) continue;
          uint32_t& mark = seen[ni * wx + *pk];
          if (mark == stamp) continue;
          mark = stamp;
          next.push_back((static_cast<uint64_t>(ni) << 32) | static_cast<uint32_t>(*pk));
        }
      };
      if (t - 1 >= last_) {
        withPair(pi);  // the pair rests
      } else {
        forPairMoves(la, lb, clash, t - 1, levels_[t - 1][pi], [&](uint64_t n) {
          auto it = std::lower_bound(below.begin(), below.end(), n);
          if (it != below.end() && *it == n) withPair(static_cast<size_t>(it - below.begin()));
        });
      }
      if (next.size() > maxLevel) return false;
    }
    if (next.empty()) return true;
    std::swap(level, next);
  }
  return false;
}

Mdd singlePathMdd(const DiscretePath& path, AtTarget atTarget) {
  Mdd m;
  m.goal = path.empty() ? kNoVertex : path.back();
  m.atTarget = atTarget;
  for (VertexId v : path) m.levels.push_back({v});
  if (!path.empty()) {
    m.kidOffsets.assign(path.size() - 1, {0, 1});
    m.kids.assign(path.size() - 1, {0});
  }
  return m;
}

bool mddsTripleDependent(const Mdd& a, const Mdd& b, const Mdd& c, const Rules& rules,
                         size_t maxLevel, long long* work) {
  const Mdd* all[3] = {&a, &b, &c};
  int last = 0;
  for (const Mdd* m : all) {
    if (m->levels.empty()) return false;
    for (const std::vector<VertexId>& level : m->levels)
      if (level.size() > kMask) return false;
    last = std::max(last, m->depth());
  }
  const Layers L[3] = {{a}, {b}, {c}};
  const Clash clash{rules.forbidden.forbids(ConflictKind::Vertex),
                    rules.forbidden.forbids(ConflictKind::Edge),
                    rules.forbidden.forbids(ConflictKind::Swapping)};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (clash(kNoVertex, L[i].vertex(0, 0), kNoVertex, L[j].vertex(0, 0))) return true;
  // Joint states of a level are deduplicated by a stamped table over (i, j, k) when the
  // product of the level widths is small enough, else by sorting.
  thread_local std::vector<uint32_t> seen;
  thread_local uint32_t stamp = 0;
  std::vector<uint64_t> level{0}, next;
  for (int t = 1; t <= last; ++t) {
    next.clear();
    const size_t wb = t <= L[1].depth() ? b.levels[t].size() : 1;
    const size_t wc = t <= L[2].depth() ? c.levels[t].size() : 1;
    const size_t wa = t <= L[0].depth() ? a.levels[t].size() : 1;
    const bool table = wa * wb * wc <= kTableLimit;
    if (table) {
      if (seen.size() < wa * wb * wc) seen.resize(wa * wb * wc, 0);
      if (++stamp == 0) {
        std::fill(seen.begin(), seen.end(), 0);
        stamp = 1;
      }
    }
    if (work) *work += static_cast<long long>(level.size());
    for (uint64_t s : level) {
      const int i = static_cast<int>(s & kMask), j = static_cast<int>((s >> kBits) & kMask),
                k = static_cast<int>(s >> (2 * kBits));
      const VertexId u = L[0].vertex(t - 1, i), w = L[1].vertex(t - 1, j),
                     x = L[2].vertex(t - 1, k);
      for (const int* pi = L[0].kidsBegin(t - 1, i); pi != L[0].kidsEnd(t - 1, i); ++pi) {
        const VertexId u2 = L[0].vertex(t, *pi);
        for (const int* pj = L[1].kidsBegin(t - 1, j); pj != L[1].kidsEnd(t - 1, j); ++pj) {
          const VertexId w2 = L[1].vertex(t, *pj);
          if (clash(u, u2, w, w2)) continue;
          for (const int* pk = L[2].kidsBegin(t - 1, k); pk != L[2].kidsEnd(t - 1, k); ++pk) {
            const VertexId x2 = L[2].vertex(t, *pk);
            if (clash(u, u2, x, x2) || clash(w, w2, x, x2)) continue;
            if (table) {
              uint32_t& mark = seen[(static_cast<size_t>(*pi) * wb + *pj) * wc + *pk];
              if (mark == stamp) continue;
              mark = stamp;
            }
            next.push_back(static_cast<uint64_t>(*pi) | (static_cast<uint64_t>(*pj) << kBits) |
                           (static_cast<uint64_t>(*pk) << (2 * kBits)));
          }
        }
      }
      if (table && next.size() > maxLevel) return false;
    }
    if (!table) {
      std::sort(next.begin(), next.end());
      next.erase(std::unique(next.begin(), next.end()), next.end());
    }
    if (next.empty()) return true;
    if (next.size() > maxLevel) return false;
    std::swap(level, next);
  }
  return false;
}

}  // namespace mapf
