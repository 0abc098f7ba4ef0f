#include <mapf/solvers/cbsh_dependency.hpp>

#include <algorithm>
#include <utility>

namespace mapf {

namespace {

// One agent's MDD as a layered graph of indices (its kids lists). Past the last level the
// agent is at its goal (stay) or absent, one state that stays where it is.
class LayeredMdd {
 public:
  explicit LayeredMdd(const Mdd& m) : m_(m) {}
  int depth() const { return m_.depth(); }
  int width(int t) const { return t <= depth() ? static_cast<int>(m_.levels[t].size()) : 1; }
  VertexId vertex(int t, int i) const {
    if (t <= depth()) return m_.levels[t][i];
    return m_.atTarget == AtTarget::Stay ? m_.goal : kNoVertex;
  }
  /// Calls f with the index at t+1 of every successor of state i at t.
  template <class F>
  void forKids(int t, int i, F&& f) const {
    if (t >= depth()) {
      f(0);
      return;
    }
    for (int k = m_.kidOffsets[t][i]; k < m_.kidOffsets[t][i + 1]; ++k) f(m_.kids[t][k]);
  }

 private:
  const Mdd& m_;
};

}  // namespace

bool mddsDependent(const StepGraph& /*g*/, const Mdd& a, const Mdd& b, const Rules& rules,
                   size_t maxLevel) {
  if (a.levels.empty() || b.levels.empty()) return false;
  const bool vertex = rules.forbidden.forbids(ConflictKind::Vertex);
  const bool edge = rules.forbidden.forbids(ConflictKind::Edge);
  const bool swapping = rules.forbidden.forbids(ConflictKind::Swapping);
  const LayeredMdd la(a), lb(b);
  const int last = std::max(a.depth(), b.depth());
  std::vector<std::pair<int, int>> level{{0, 0}}, next;
  if (vertex && la.vertex(0, 0) == lb.vertex(0, 0)) return true;
  std::vector<unsigned> seen;  // per joint state of the next level: the level that saw it
  for (int t = 1; t <= last; ++t) {
    next.clear();
    const int nb = lb.width(t);
    seen.assign(static_cast<size_t>(la.width(t)) * nb, 0);
    for (const std::pair<int, int>& ij : level) {
      const int i = ij.first, j = ij.second;  // not a structured binding: the lambdas capture j
      const VertexId u = la.vertex(t - 1, i), w = lb.vertex(t - 1, j);
      la.forKids(t - 1, i, [&](int i2) {
        const VertexId u2 = la.vertex(t, i2);
        lb.forKids(t - 1, j, [&](int j2) {
          unsigned& mark = seen[static_cast<size_t>(i2) * nb + j2];
          if (mark) return;
          const VertexId w2 = lb.vertex(t, j2);
          const bool bothThere = u2 != kNoVertex && w2 != kNoVertex;
          if (vertex && bothThere && u2 == w2) return;
          const bool aMoves = u != kNoVertex && u2 != kNoVertex && u != u2;
          const bool bMoves = w != kNoVertex && w2 != kNoVertex && w != w2;
          if (swapping && aMoves && bMoves && u2 == w && w2 == u) return;
          if (edge && aMoves && bMoves && u == w && u2 == w2) return;
          mark = 1;
          next.push_back({i2, j2});
        });
      });
    }
    if (next.empty()) return true;
    if (next.size() > maxLevel) return false;
    std::swap(level, next);
  }
  return false;
}

}  // namespace mapf
