#include <mapf/solvers/joint_state_search.hpp>
#include <mapf/solvers/large_agents.hpp>
#include <mapf/solvers/preflight.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_map>
#include <vector>

namespace mapf {

namespace {

constexpr int kFar = std::numeric_limits<int>::max() / 4;

// Per vertex, the vertices with an edge into it (self-loops left out).
std::vector<std::vector<VertexId>> inNeighbours(const Graph& g) {
  std::vector<std::vector<VertexId>> in(g.numVertices());
  for (VertexId u = 0; u < g.numVertices(); ++u)
    for (const Edge& e : g.neighbors(u))
      if (e.to != u) in[e.to].push_back(u);
  return in;
}

// Steps to `goal` from every vertex: a plain breadth-first search on reversed edges.
std::vector<int> bfsTo(const std::vector<std::vector<VertexId>>& in, VertexId goal) {
  std::vector<int> d(in.size(), kFar);
  std::vector<VertexId> queue{goal};
  d[goal] = 0;
  for (size_t k = 0; k < queue.size(); ++k)
    for (VertexId u : in[queue[k]])
      if (d[u] == kFar) {
        d[u] = d[queue[k]] + 1;
        queue.push_back(u);
      }
  return d;
}

struct Joint {
  std::vector<VertexId> pos;
  unsigned done = 0;  // bit i: agent i has finished
};

class JointSearch {
 public:
  JointSearch(const Problem& p) : p_(p), n_(p.numAgents()), nv_(p.g().numVertices()) {
    const ConflictSet& f = p.rules.forbidden;
    vertex_ = f.forbids(ConflictKind::Vertex);
    edge_ = f.forbids(ConflictKind::Edge);
    swapping_ = f.forbids(ConflictKind::Swapping);
    following_ = f.forbids(ConflictKind::Following);
    cycle_ = f.forbids(ConflictKind::Cycle);
    stay_ = p.rules.atTarget == AtTarget::Stay;
  }

  bool encodable() const {
    return n_ <= 16 && n_ * std::log2(std::max(nv_, 2)) + n_ < 62;
  }

  uint64_t encode(const Joint& s) const {
    uint64_t k = 0;
    for (int i = n_ - 1; i >= 0; --i) k = k * nv_ + s.pos[i];
    return (k << n_) | s.done;
  }
  Joint decode(uint64_t k) const {
    Joint s;
    s.done = static_cast<unsigned>(k & ((1ull << n_) - 1));
    k >>= n_;
    s.pos.resize(n_);
    for (int i = 0; i < n_; ++i) {
      s.pos[i] = static_cast<VertexId>(k % nv_);
      k /= nv_;
    }
    return s;
  }

  int heuristic(const Joint& s) const {
    int sum = 0, mx = 0;
    for (int i = 0; i < n_; ++i) {
      if (s.done >> i & 1) continue;
      const int d = dist_[i][s.pos[i]];
      if (d >= kFar) return kFar;
      sum += d;
      mx = std::max(mx, d);
    }
    return p_.rules.objective == Objective::Makespan ? mx : sum;
  }

  bool startValid(const Joint& s) const {
    if (!vertex_) return true;
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j)
        if (s.pos[i] == s.pos[j]) return false;
    return true;
  }

  // Is the joint step from (prev, doneBefore) to (next, doneAfter) free of forbidden
  // conflicts? moving[i]: agent i takes a non-wait action.
  bool stepAllowed(const Joint& prev, const Joint& next, const std::vector<char>& moving) const {
    auto presentBefore = [&](int i) { return stay_ || !(prev.done >> i & 1); };
    auto presentAfter = [&](int i) { return stay_ || !(next.done >> i & 1); };
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        if (i == j) continue;
        if (vertex_ && i < j && presentAfter(i) && presentAfter(j) && next.pos[i] == next.pos[j])
          return false;
        if (!moving[i]) continue;
        if (moving[j] && i < j) {
          if (edge_ && prev.pos[i] == prev.pos[j] && next.pos[i] == next.pos[j]) return false;
          if (swapping_ && prev.pos[i] == next.pos[j] && next.pos[i] == prev.pos[j]) return false;
        }
        if (following_ && presentBefore(j) && prev.pos[j] == next.pos[i]) return false;
      }
    }
    if (cycle_) {
      // i -> j when i moves into the vertex j leaves; a cycle of these is a rotating cycle.
      std::vector<int> color(n_, 0);
      for (int i = 0; i < n_; ++i)
        if (moving[i] && color[i] == 0 && reachesCycle(i, prev, next, moving, color)) return false;
    }
    return true;
  }

  bool reachesCycle(int i, const Joint& prev, const Joint& next, const std::vector<char>& moving,
                    std::vector<int>& color) const {
    color[i] = 1;
    for (int j = 0; j < n_; ++j) {
      if (j == i || !moving[j] || prev.pos[j] != next.pos[i]) continue;
      if (color[j] == 1) return true;
      if (color[j] == 0 && reachesCycle(j, prev, next, moving, color)) return true;
    }
    color[i] = 2;
    return false;
  }

  int stepCost(const Joint& next, const std::vector<char>& moving) const {
    int active = 0, moves = 0;
    for (int i = 0; i < n_; ++i) {
      if (!(next.done >> i & 1)) ++active;
      if (moving[i]) ++moves;
    }
    switch (p_.rules.objective) {
      case Objective::SumOfCosts: return active;
      case Objective::Makespan: return active > 0 ? 1 : 0;
      case Objective::SumOfFuel: return moves;
    }
    return active;
  }

  // Every joint successor of s: each unfinished agent finishes (at its target), waits or moves.
  // With many agents one state has millions of successors: the deadline is checked every
  // 1024 of them, and false returned when it expired.
  template <class F>
  bool forEachSuccessor(const Joint& s, const Deadline& deadline, F&& visit) const {
    // option -2: finish, -1: wait, k >= 0: k-th out-neighbour
    std::vector<std::vector<int>> options(n_);
    for (int i = 0; i < n_; ++i) {
      if (s.done >> i & 1) {
        options[i] = {-1};
        continue;
      }
      if (s.pos[i] == p_.agents[i].goal) options[i].push_back(-2);
      options[i].push_back(-1);
      const auto& nb = p_.g().neighbors(s.pos[i]);
      for (int k = 0; k < static_cast<int>(nb.size()); ++k)
        if (nb[k].to != s.pos[i]) options[i].push_back(k);
    }
    std::vector<int> pick(n_, 0);
    Joint next;
    std::vector<char> moving(n_);
    for (long long k = 1;; ++k) {
      if ((k & 1023) == 0 && deadline.expired()) return false;
      next = s;
      for (int i = 0; i < n_; ++i) {
        const int o = options[i][pick[i]];
        moving[i] = o >= 0;
        if (o == -2) next.done |= 1u << i;
        if (o >= 0) next.pos[i] = p_.g().neighbors(s.pos[i])[o].to;
      }
      if (stepAllowed(s, next, moving)) visit(next, stepCost(next, moving));
      int i = 0;
      while (i < n_ && ++pick[i] == static_cast<int>(options[i].size())) pick[i++] = 0;
      if (i == n_) return true;
    }
  }

  SolveResult run(const Deadline& deadline, long long maxStates) {
    SolveResult r;
    auto finish = [&](SolveStatus st, std::string msg) {
      r.status = st;
      r.message = std::move(msg);
      r.stats.runtimeSeconds = deadline.elapsedSeconds();
      return r;
    };
    if (!encodable()) return finish(SolveStatus::Error, "joint-astar: instance too large");
    const std::vector<std::vector<VertexId>> in = inNeighbours(p_.g());
    for (const Agent& a : p_.agents) {
      if (deadline.expired()) return finish(SolveStatus::Timeout, "time limit reached");
      dist_.push_back(bfsTo(in, a.goal));
    }
    Joint start;
    for (const Agent& a : p_.agents) start.pos.push_back(a.start);
    if (!startValid(start) || heuristic(start) >= kFar)
      return finish(SolveStatus::Infeasible, "joint-astar: no plan exists");
    const uint64_t startKey = encode(start);
    info_[startKey] = {0, startKey, false};
    open_.push({{heuristic(start), 0}, startKey});
    const unsigned all = n_ == 0 ? 0 : (n_ >= 32 ? ~0u : (1u << n_) - 1);
    while (!open_.empty()) {
      const uint64_t key = open_.top().second;
      open_.pop();
      Info& cur = info_[key];
      if (cur.closed) continue;
      cur.closed = true;
      ++r.stats.expanded;
      if ((r.stats.expanded & 1023) == 0 && deadline.expired())
        return finish(SolveStatus::Timeout, "time limit reached");
      const Joint s = decode(key);
      if (s.done == all) return reconstruct(r, info_, key, startKey, deadline);
      const long long g = cur.g;
      const bool inTime = forEachSuccessor(s, deadline, [&](const Joint& next, int cost) {
        const int h = heuristic(next);
        if (h >= kFar) return;
        const uint64_t nk = encode(next);
        auto it = info_.find(nk);
        if (it != info_.end() && (it->second.closed || it->second.g <= g + cost)) return;
        info_[nk] = {g + cost, key, false};
        ++r.stats.generated;
        open_.push({{g + cost + h, -(g + cost)}, nk});
      });
      if (!inTime) return finish(SolveStatus::Timeout, "time limit reached");
      if (static_cast<long long>(info_.size()) > maxStates)
        return finish(SolveStatus::Error, "joint-astar: joint state space too large");
    }
    return finish(SolveStatus::Infeasible, "joint-astar: no plan exists");
  }

  template <class Map>
  SolveResult& reconstruct(SolveResult& r, const Map& info, uint64_t goalKey, uint64_t startKey,
                           const Deadline& deadline) {
    std::vector<Joint> states;
    for (uint64_t k = goalKey;; k = info.at(k).parent) {
      states.push_back(decode(k));
      if (k == startKey) break;
    }
    std::reverse(states.begin(), states.end());
    DiscretePlan plan;
    plan.paths.resize(n_);
    for (int i = 0; i < n_; ++i) {
      // the agent finishes at the first step whose successor has it done
      for (size_t t = 0; t < states.size(); ++t) {
        plan.paths[i].push_back(states[t].pos[i]);
        if (t + 1 < states.size() && (states[t + 1].done >> i & 1)) break;
      }
    }
    std::vector<VertexId> goals;
    for (const Agent& a : p_.agents) goals.push_back(a.goal);
    r.status = SolveStatus::Solved;
    r.costs = discreteCosts(plan, goals);
    r.plan = toTimedPlan(plan);
    r.stats.runtimeSeconds = deadline.elapsedSeconds();
    return r;
  }

 private:
  const Problem& p_;
  int n_, nv_;
  std::vector<std::vector<int>> dist_;
  bool vertex_, edge_, swapping_, following_, cycle_, stay_;
  // The search: per joint state its cost, parent and whether closed; the open list.
  struct Info {
    long long g;
    uint64_t parent;
    bool closed;
  };
  std::unordered_map<uint64_t, Info> info_;
  using Item = std::pair<std::pair<long long, long long>, uint64_t>;  // ((f, -g), key)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open_;
};

// Why the discrete joint search cannot take `problem`, or "".
std::string jointRefusal(const Problem& problem) {
  if (std::string bad = discreteAgentsRefusal(problem); !bad.empty()) return "joint-astar: " + bad;
  return "";
}

}  // namespace

SolveResult solveJointState(const Problem& problem, const Deadline& deadline, long long maxStates) {
  if (std::string why = jointRefusal(problem); !why.empty()) return refusal(std::move(why));
  JointSearch search(problem);
  return search.run(deadline, maxStates);
}

JointStateSolver::JointStateSolver() {
  declareParam("max_states", "20000000", ParamDomain::integer(1, 1e18),
               "give up (status error) beyond this many joint states");
}

SolveResult JointStateSolver::solve(const Problem& problem, const Deadline& deadline) {
  if (std::string why = refuseLargeAgents(problem, "joint-astar"); !why.empty())
    return refusal(std::move(why));
  const auto maxStates = static_cast<long long>(doubleParam("max_states"));
  if (std::string bad = jointRefusal(problem); !bad.empty()) return refusal(std::move(bad));
  return keep(std::make_unique<JointSearch>(problem)).run(deadline, maxStates);
}

void registerJointState() {
  registerSolver("joint-astar", [] { return std::make_unique<JointStateSolver>(); });
}

}  // namespace mapf
