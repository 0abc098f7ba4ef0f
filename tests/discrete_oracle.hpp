#pragma once
// A brute-force reading of the paper's definitions for discrete plans, for the tests: every
// pair, every ordered pair and every subset of agents is tried at every step, with no
// grouping, no hashing and no rotation search. Shares no code with lib/validate.
//
// It follows the validator's documented conventions (discrete_validator.hpp): a path that is
// empty or names a non-vertex takes no part in the conflicts; after its last step an agent
// stays at its last vertex (stay-at-target) or is gone (disappear-at-target); the plan's
// horizon is the longest such checked path.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

namespace mapf::test {

class DiscreteOracle {
 public:
  /// Every path taken as checked (the plans of random walks: all vertices).
  DiscreteOracle(const DiscretePlan& plan, AtTarget atTarget)
      : plan_(plan), atTarget_(atTarget), checked_(plan.paths.size(), true) {}
  /// The paths of `plan` that are non-empty and name only vertices of `g` are checked.
  DiscreteOracle(const DiscretePlan& plan, AtTarget atTarget, const Graph& g)
      : plan_(plan), atTarget_(atTarget) {
    for (const DiscretePath& p : plan.paths) {
      bool ok = !p.empty();
      for (VertexId v : p) ok = ok && g.valid(v);
      checked_.push_back(ok);
    }
  }

  int n() const { return int(plan_.paths.size()); }
  bool checked(int i) const { return checked_[i]; }
  int horizon() const {
    int h = 0;
    for (int i = 0; i < n(); ++i)
      if (checked_[i]) h = std::max(h, int(plan_.paths[i].size()) - 1);
    return h;
  }
  bool present(int i, int t) const {
    return checked_[i] && (t < int(plan_.paths[i].size()) || atTarget_ == AtTarget::Stay);
  }
  VertexId at(int i, int t) const {
    const DiscretePath& p = plan_.paths[i];
    return p[std::min(t, int(p.size()) - 1)];
  }
  bool moved(int i, int t) const {
    return present(i, t - 1) && present(i, t) && at(i, t - 1) != at(i, t);
  }

  /// "kind[agents]@t" for every conflict of every kind, sorted.
  std::vector<std::string> conflicts() const {
    std::vector<std::string> out;
    auto add = [&](const char* kind, std::vector<int> agents, int t) {
      std::string s = std::string(kind) + "[";
      for (size_t k = 0; k < agents.size(); ++k) s += (k ? "," : "") + std::to_string(agents[k]);
      out.push_back(s + "]@" + std::to_string(t));
    };
    for (int t = 0; t <= horizon(); ++t) {
      for (int i = 0; i < n(); ++i)
        for (int j = i + 1; j < n(); ++j)
          if (present(i, t) && present(j, t) && at(i, t) == at(j, t)) add("vertex", {i, j}, t);
      if (t == 0) continue;
      for (int i = 0; i < n(); ++i)
        for (int j = 0; j < n(); ++j) {
          if (i == j) continue;
          const bool sameMove =
              moved(i, t) && moved(j, t) && at(i, t - 1) == at(j, t - 1) && at(i, t) == at(j, t);
          if (i < j && sameMove) add("edge", {i, j}, t);
          if (moved(j, t) && present(i, t - 1) && at(j, t) == at(i, t - 1))
            add("following", {j, i}, t);
          const bool exchange =
              moved(i, t) && moved(j, t) && at(i, t - 1) == at(j, t) && at(j, t - 1) == at(i, t);
          if (i < j && exchange) add("swapping", {i, j}, t);
        }
      for (unsigned mask = 0; mask < (1u << n()); ++mask)
        if (rotates(mask, t)) {
          std::vector<int> agents;
          for (int i = 0; i < n(); ++i)
            if (mask & (1u << i)) agents.push_back(i);
          add("cycle", agents, t);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  /// conflicts() of the kinds `forbidden` forbids.
  std::vector<std::string> conflicts(const ConflictSet& forbidden) const {
    std::vector<std::string> out;
    for (const std::string& c : conflicts())
      if (forbidden.forbids(*parseConflictKind(c.substr(0, c.find('['))))) out.push_back(c);
    return out;
  }

  /// The number of path errors of agent i in `problem`, one per: a step that is not a vertex,
  /// a wrong first step, a wrong last step, a move between two vertices that is no edge (or 1
  /// for an empty path).
  int pathErrors(const Problem& problem, int i) const {
    const DiscretePath& p = plan_.paths[i];
    if (p.empty()) return 1;
    const Graph& g = problem.g();
    int errors = 0;
    for (VertexId v : p) errors += !g.valid(v);
    errors += p.front() != problem.agents[i].start;
    errors += p.back() != problem.agents[i].goal;
    for (size_t t = 1; t < p.size(); ++t) {
      const VertexId u = p[t - 1], v = p[t];
      bool edge = false;
      if (g.valid(u) && g.valid(v))
        for (const Edge& e : g.neighbors(u)) edge = edge || e.to == v;
      errors += u != v && g.valid(u) && g.valid(v) && !edge;
    }
    return errors;
  }

  /// The paper's costs over the paths as given: an agent's cost is the first step of the
  /// trailing run of its path at its target (its last step when the path ends elsewhere).
  PlanCosts costs(const Problem& problem) const {
    PlanCosts c;
    for (int i = 0; i < n(); ++i) {
      const DiscretePath& p = plan_.paths[i];
      int cost = p.empty() ? 0 : int(p.size()) - 1;
      if (!p.empty() && p.back() == problem.agents[i].goal)
        while (cost > 0 && p[cost - 1] == problem.agents[i].goal) --cost;
      c.soc += cost;
      c.makespan = std::max(c.makespan, double(cost));
      for (size_t t = 1; t < p.size(); ++t) c.fuel += p[t] != p[t - 1];
    }
    return c;
  }

 private:
  // The agents of `mask` (>= 3) all move, from distinct vertices, and each enters the vertex
  // another one left, so that following "who left my new vertex" visits all of them.
  bool rotates(unsigned mask, int t) const {
    std::map<VertexId, int> leftBy;  // vertex at t-1 -> agent
    for (int i = 0; i < n(); ++i) {
      if (!(mask & (1u << i))) continue;
      if (!moved(i, t) || leftBy.count(at(i, t - 1))) return false;
      leftBy[at(i, t - 1)] = i;
    }
    if (leftBy.size() < 3) return false;
    const int first = leftBy.begin()->second;
    int a = first;
    for (size_t k = 0; k < leftBy.size(); ++k) {
      auto it = leftBy.find(at(a, t));
      if (it == leftBy.end()) return false;
      a = it->second;
      if (a == first) return k + 1 == leftBy.size();
    }
    return false;
  }

  const DiscretePlan& plan_;
  AtTarget atTarget_;
  std::vector<bool> checked_;
};

/// The validator's conflicts in the oracle's notation "kind[agents]@t", sorted.
inline std::vector<std::string> conflictNames(const ValidationReport& r) {
  std::vector<std::string> out;
  for (const ConflictReport& c : r.conflicts) {
    std::string s = std::string(conflictKindName(c.kind)) + "[";
    for (size_t k = 0; k < c.agents.size(); ++k) s += (k ? "," : "") + std::to_string(c.agents[k]);
    out.push_back(s + "]@" + std::to_string(c.t));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace mapf::test
