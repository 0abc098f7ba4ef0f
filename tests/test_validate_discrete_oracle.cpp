// The discrete validator against a brute-force reading of the paper's definitions
// (discrete_oracle.hpp) on many small random plans.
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

#include "discrete_oracle.hpp"

using namespace mapf;

namespace {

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
    const std::vector<std::string> expected = test::DiscreteOracle(plan, atTarget).conflicts();
    ASSERT_EQ(test::conflictNames(r), expected) << "trial " << trial;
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
    for (const std::string& c : test::DiscreteOracle(plan, AtTarget::Stay).conflicts())
      if (rules.forbidden.forbids(*parseConflictKind(c.substr(0, c.find('[')))))
        expected.push_back(c);
    ASSERT_EQ(test::conflictNames(validateDiscretePlan(problem, plan)), expected)
        << "trial " << trial << " forbid " << rules.forbidden.toString();
  }
}
