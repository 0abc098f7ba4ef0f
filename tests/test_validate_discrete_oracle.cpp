// The discrete validator against a brute-force reading of the paper's definitions on many
// small random plans: every pair, every ordered pair and every subset of agents is tried at
// every step, with no grouping, no hashing and no rotation search.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/discrete_validator.hpp>

using namespace mapf;

namespace {

struct Oracle {
  const DiscretePlan& plan;
  AtTarget atTarget;

  int n() const { return int(plan.paths.size()); }
  int horizon() const {
    int h = 0;
    for (const DiscretePath& p : plan.paths) h = std::max(h, int(p.size()) - 1);
    return h;
  }
  bool present(int i, int t) const {
    return t < int(plan.paths[i].size()) || atTarget == AtTarget::Stay;
  }
  VertexId at(int i, int t) const {
    const DiscretePath& p = plan.paths[i];
    return p[std::min(t, int(p.size()) - 1)];
  }
  bool moved(int i, int t) const {
    return present(i, t - 1) && present(i, t) && at(i, t - 1) != at(i, t);
  }

  // "kind[agents]@t" for every conflict of every kind.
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
          const bool sameMove = moved(i, t) && moved(j, t) && at(i, t - 1) == at(j, t - 1) &&
                                at(i, t) == at(j, t);
          if (i < j && sameMove) add("edge", {i, j}, t);
          if (moved(j, t) && present(i, t - 1) && at(j, t) == at(i, t - 1))
            add("following", {j, i}, t);
          const bool exchange = moved(i, t) && moved(j, t) && at(i, t - 1) == at(j, t) &&
                                at(j, t - 1) == at(i, t);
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
};

std::vector<std::string> namesOf(const ValidationReport& r) {
  std::vector<std::string> out;
  for (const ConflictReport& c : r.conflicts) {
    std::string s = std::string(conflictKindName(c.kind)) + "[";
    for (size_t k = 0; k < c.agents.size(); ++k) s += (k ? "," : "") + std::to_string(c.agents[k]);
    out.push_back(s + "]@" + std::to_string(c.t));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Random walks on a small open grid: agents often meet, follow, swap and rotate.
DiscretePlan randomPlan(const Grid& grid, int agents, std::mt19937& rng) {
  const Graph& g = grid.graph();
  DiscretePlan plan;
  for (int i = 0; i < agents; ++i) {
    DiscretePath p{int(rng() % g.numVertices())};
    const int steps = int(rng() % 6);
    for (int s = 0; s < steps; ++s) {
      const auto& nb = g.neighbors(p.back());
      const int pick = int(rng() % (nb.size() + 1));
      p.push_back(pick == int(nb.size()) ? p.back() : nb[pick].to);
    }
    plan.paths.push_back(p);
  }
  return plan;
}

}  // namespace

TEST(ValidateDiscreteOracle, AgreesWithBruteForceOnRandomPlans) {
  std::mt19937 rng(20190612);
  GridMap map(3, 2);
  auto grid = std::make_shared<const Grid>(map, 4);
  std::map<std::string, int> seen;  // conflicts per kind, to know every kind was exercised
  for (int trial = 0; trial < 3000; ++trial) {
    const AtTarget atTarget = trial % 2 ? AtTarget::Stay : AtTarget::Disappear;
    const DiscretePlan plan = randomPlan(*grid, 3 + trial % 5, rng);
    std::vector<Agent> agents;
    for (const DiscretePath& p : plan.paths) agents.push_back(Agent{p.front(), p.back()});
    Rules rules;
    rules.forbidden = ConflictSet::parse("vertex,following");  // every kind
    rules.atTarget = atTarget;
    const Problem problem = makeGridProblem(grid, agents, rules);

    const ValidationReport r = validateDiscretePlan(problem, plan);
    const std::vector<std::string> expected = Oracle{plan, atTarget}.conflicts();
    ASSERT_EQ(namesOf(r), expected) << "trial " << trial;
    EXPECT_TRUE(r.errors.empty());
    EXPECT_EQ(r.valid, expected.empty());
    for (const std::string& c : expected) ++seen[c.substr(0, c.find('['))];
  }
  for (const char* kind : {"vertex", "edge", "following", "cycle", "swapping"})
    EXPECT_GT(seen[kind], 0) << kind;
}

TEST(ValidateDiscreteOracle, OnlyForbiddenKindsAreReported) {
  std::mt19937 rng(7);
  GridMap map(3, 2);
  auto grid = std::make_shared<const Grid>(map, 4);
  const std::vector<std::string> settings = {"edge", "swapping", "cycle", "vertex", "following",
                                             "edge,cycle", ""};
  for (int trial = 0; trial < 600; ++trial) {
    const DiscretePlan plan = randomPlan(*grid, 5, rng);
    std::vector<Agent> agents;
    for (const DiscretePath& p : plan.paths) agents.push_back(Agent{p.front(), p.back()});
    Rules rules;
    rules.forbidden = ConflictSet::parse(settings[trial % settings.size()]);
    const Problem problem = makeGridProblem(grid, agents, rules);

    std::vector<std::string> expected;
    for (const std::string& c : Oracle{plan, AtTarget::Stay}.conflicts())
      if (rules.forbidden.forbids(*parseConflictKind(c.substr(0, c.find('[')))))
        expected.push_back(c);
    ASSERT_EQ(namesOf(validateDiscretePlan(problem, plan)), expected)
        << "trial " << trial << " forbid " << rules.forbidden.toString();
  }
}
