// Property: the discrete validator (lib/validate/discrete_validator.hpp) agrees with the
// tests' brute-force reading of the paper (discrete_oracle.hpp) on random valid and corrupted
// plans: the same conflicts (kind, agents, step) under every closed forbidden-conflict set,
// the same path errors per agent, the same verdict and costs, on grids with 4, 8, 16 and 32
// neighbours and on roadmaps with one-way edges, under stay- and disappear-at-target. Each
// case is made from its own seed, printed on failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <mapf/validate/discrete_validator.hpp>

#include "discrete_oracle.hpp"
#include "random_instances.hpp"

using namespace mapf;
using namespace mapf::test;

namespace {

// Corruptions of a plan of random walks (the walks kept free of forbidden conflicts, when
// that is found, unless the mode is "dense"):
//   none      as generated          dense     up to six unchecked walks: rotations, swaps, ...
//   onto      agent 0 steps onto agent 1's vertex and ends there
//   headon    agent 0 walks agent 1's path backwards (swaps or meets it)
//   shadow    agent 0 starts beside agent 1's start and follows its path a step behind
//   rotate    the first agents step along a shortest cycle of the graph (more agents if need be)
//   delay     agent 0 waits one more step somewhere (the rest shifted in time)
//   teleport  a step of agent 0 moved to another vertex
//   offgraph  a step that is no vertex, or an empty path
//   obstacle  agent 0 waits two steps in a blocked cell (no vertex, as the plan reader has it)
// For the first seven the problem's sources and targets are the corrupted paths' ends, for the
// others the generated ones.
const std::vector<std::string> kModes = {"none",   "dense", "onto",     "headon",   "shadow",
                                         "rotate", "delay", "teleport", "offgraph", "obstacle"};

int integer(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

DiscretePath randomWalk(std::mt19937& rng, const Graph& g) {
  DiscretePath p{integer(rng, 0, g.numVertices() - 1)};
  for (int s = integer(rng, 0, 5); s > 0; --s) {
    const auto& nb = g.neighbors(p.back());
    const int pick = integer(rng, 0, int(nb.size()));
    p.push_back(pick == int(nb.size()) ? p.back() : nb[pick].to);
  }
  return p;
}

std::shared_ptr<const Graph> randomGraph(std::mt19937& rng, const std::string& kind,
                                         Problem& holder) {
  if (kind == "roadmap") {
    holder = randomRoadmapProblem(rng, 6, 4, 0, Rules{}, 2, 4, 0.3);
    return holder.graph;
  }
  const int w = integer(rng, 3, 4), h = integer(rng, 2, 4);
  holder = randomGridProblem(rng, w, h, integer(rng, 0, 2), 0, Rules{}, std::stoi(kind));
  return holder.graph;
}

// A shortest directed cycle of at least three vertices (empty when there is none).
std::vector<VertexId> shortestCycle(const Graph& g) {
  std::vector<VertexId> best;
  for (VertexId s = 0; s < g.numVertices(); ++s) {
    // breadth-first from s over simple paths of at most 6 vertices back to s
    std::vector<std::vector<VertexId>> layer{{s}};
    for (int len = 1; len <= 6 && (best.empty() || len < int(best.size())); ++len) {
      std::vector<std::vector<VertexId>> next;
      for (const auto& path : layer)
        for (const Edge& e : g.neighbors(path.back())) {
          if (e.to == s && path.size() >= 3) {
            if (best.empty() || path.size() < best.size()) best = path;
            continue;
          }
          if (std::find(path.begin(), path.end(), e.to) != path.end()) continue;
          auto longer = path;
          longer.push_back(e.to);
          next.push_back(longer);
        }
      layer.swap(next);
    }
  }
  return best;
}

struct Case {
  Problem problem;
  DiscretePlan plan;
};

Case makeCase(unsigned seed, const std::string& graphKind, const std::string& mode,
              const ConflictSet& forbid, AtTarget atTarget) {
  std::mt19937 rng(seed);
  Case c;
  randomGraph(rng, graphKind, c.problem);
  c.problem.rules.forbidden = forbid;
  c.problem.rules.atTarget = atTarget;
  const Graph& g = c.problem.g();
  const int n = mode == "dense" ? integer(rng, 4, 6) : integer(rng, 2, 4);
  for (int i = 0; i < n; ++i) {
    DiscretePath path;
    for (int attempt = 0; attempt < 20; ++attempt) {
      path = randomWalk(rng, g);
      if (mode == "dense") break;
      DiscretePlan sofar = c.plan;
      sofar.paths.push_back(path);
      if (DiscreteOracle(sofar, atTarget).conflicts(forbid).empty()) break;
    }
    c.plan.paths.push_back(path);
  }
  for (const DiscretePath& p : c.plan.paths) {
    Agent a;
    a.start = p.front();
    a.goal = p.back();
    c.problem.agents.push_back(a);
  }
  DiscretePath& p0 = c.plan.paths[0];
  const DiscretePath& p1 = c.plan.paths[1];
  if (mode == "onto") {
    // the first step t (from a random one on) at which agent 1's vertex is one step from
    // agent 0's at t - 1 (its last vertex for t beyond its path)
    auto at = [](const DiscretePath& p, int t) { return p[std::min<int>(t, int(p.size()) - 1)]; };
    const int from = integer(rng, 1, int(p1.size()));
    for (int t = from; t < from + 6; ++t) {
      const VertexId u = at(p0, t - 1), v = at(p1, t);
      if (u != v && !g.hasEdge(u, v)) continue;
      p0.resize(std::min<size_t>(p0.size(), t));
      while (int(p0.size()) < t) p0.push_back(p0.back());
      p0.push_back(v);
      break;
    }
  } else if (mode == "rotate") {
    // the first agents enter a rotation at step 1: each to the next vertex of a shortest cycle
    const std::vector<VertexId> cycle = shortestCycle(g);
    while (c.plan.paths.size() < cycle.size()) {
      c.plan.paths.push_back({cycle[0]});
      c.problem.agents.push_back(Agent{cycle[0], cycle[0]});
    }
    for (size_t k = 0; k < cycle.size(); ++k) {
      c.plan.paths[k] = {cycle[k], cycle[(k + 1) % cycle.size()]};
      c.problem.agents[k] = Agent{cycle[k], cycle[(k + 1) % cycle.size()]};
    }
  } else if (mode == "headon") {
    p0.assign(p1.rbegin(), p1.rend());
    // it walks back along agent 1's moves, which are edges the other way only on roadmaps
    for (size_t t = 1; t < p0.size(); ++t)
      if (p0[t] != p0[t - 1] && !g.hasEdge(p0[t - 1], p0[t])) p0.resize(t);
  } else if (mode == "shadow") {
    VertexId before = p1.front();
    for (VertexId u = 0; u < g.numVertices(); ++u)
      if (g.hasEdge(u, p1.front())) before = u;
    p0 = {before};
    p0.insert(p0.end(), p1.begin(), p1.end());
  } else if (mode == "delay") {
    const int t = integer(rng, 0, int(p0.size()) - 1);
    p0.insert(p0.begin() + t, p0[t]);
  } else if (mode == "teleport") {
    const int t = integer(rng, 0, int(p0.size()) - 1);
    p0[t] = (p0[t] + integer(rng, 1, g.numVertices() - 1)) % g.numVertices();
  } else if (mode == "offgraph") {
    const int pick = integer(rng, 0, 4);
    if (pick == 0)
      p0.clear();
    else
      p0[integer(rng, 0, int(p0.size()) - 1)] = pick % 2 ? kNoVertex : g.numVertices() + pick;
  } else if (mode == "obstacle") {
    const int t = integer(rng, 0, int(p0.size()) - 1);
    p0[t] = kNoVertex;
    p0.insert(p0.begin() + t, kNoVertex);
  }
  if (mode != "teleport" && mode != "offgraph" && mode != "obstacle") {
    c.problem.agents[0].start = c.plan.paths[0].front();  // (rotate may have moved p0)
    c.problem.agents[0].goal = c.plan.paths[0].back();
  }
  return c;
}

std::map<int, int> errorsPerAgent(const ValidationReport& r, std::string& other) {
  std::map<int, int> out;
  for (const std::string& e : r.errors)
    if (e.rfind("agent ", 0) == 0)
      ++out[std::stoi(e.substr(6))];
    else
      other += e + "; ";
  return out;
}

struct Tally {
  std::map<std::string, int> cases, invalid, conflicts, errors;
  std::map<std::string, int> kinds;  // conflicts per kind over all cases
};

std::string compare(const Case& c, const ValidationReport& r, const std::string& mode,
                    Tally& tally) {
  std::ostringstream fail;
  const Problem& p = c.problem;
  const DiscreteOracle oracle(c.plan, p.rules.atTarget, p.g());
  const std::vector<std::string> expected = oracle.conflicts(p.rules.forbidden);
  const std::vector<std::string> got = conflictNames(r);
  if (got != expected) {
    fail << "conflicts: validator";
    for (const std::string& s : got) fail << " " << s;
    fail << "; brute force";
    for (const std::string& s : expected) fail << " " << s;
    fail << "; ";
  }
  std::string other;
  const std::map<int, int> errors = errorsPerAgent(r, other);
  if (!other.empty()) fail << "other errors: " << other;
  int errorCount = 0;
  for (int i = 0; i < p.numAgents(); ++i) {
    const int mine = oracle.pathErrors(p, i);
    errorCount += mine;
    const auto it = errors.find(i);
    if ((it == errors.end() ? 0 : it->second) != mine)
      fail << "agent " << i << ": validator " << (it == errors.end() ? 0 : it->second)
           << " path errors, brute force " << mine << "; ";
  }
  if (r.valid != (expected.empty() && errorCount == 0)) fail << "valid flag; ";
  const PlanCosts costs = oracle.costs(p);
  if (costs.soc != r.soc || costs.makespan != r.makespan || costs.fuel != r.fuel)
    fail << "costs " << r.soc << "/" << r.makespan << "/" << r.fuel << ", brute force " << costs.soc
         << "/" << costs.makespan << "/" << costs.fuel << "; ";
  ++tally.cases[mode];
  tally.invalid[mode] += !r.valid;
  tally.conflicts[mode] += !expected.empty();
  tally.errors[mode] += errorCount > 0;
  for (const std::string& s : expected) ++tally.kinds[s.substr(0, s.find('['))];
  return fail.str();
}

void runProperty(unsigned firstSeed, const std::vector<std::string>& graphs) {
  Tally tally;
  unsigned seed = firstSeed;
  for (const std::string& graph : graphs)
    for (const std::string& mode : kModes)
      for (const ConflictSet& forbid : allClosedConflictSets())
        for (int k = 0; k < 4; ++k) {
          const AtTarget at = k % 2 ? AtTarget::Disappear : AtTarget::Stay;
          const Case c = makeCase(++seed, graph, mode, forbid, at);
          ASSERT_EQ(compare(c, validateDiscretePlan(c.problem, c.plan), mode, tally), "")
              << "seed " << seed << " (graph " << graph << ", " << mode << ", forbid "
              << forbid.toString() << ", " << atTargetName(at) << ")";
        }
  for (const std::string& mode : kModes) {
    std::printf("%-8s %3d cases, %3d invalid, %3d with conflicts, %3d with path errors\n",
                mode.c_str(), tally.cases[mode], tally.invalid[mode], tally.conflicts[mode],
                tally.errors[mode]);
    if (mode == "teleport" || mode == "offgraph" || mode == "obstacle") {
      EXPECT_GE(tally.errors[mode], tally.cases[mode] * 3 / 4) << mode;
    } else {
      EXPECT_EQ(tally.errors[mode], 0) << mode;
    }
    if (mode == "none") {
      EXPECT_LT(tally.invalid[mode], tally.cases[mode] / 4);
    }
    const bool meant = mode == "dense" || mode == "onto" || mode == "headon" || mode == "shadow" ||
                       mode == "rotate";
    if (meant) {
      EXPECT_GT(tally.conflicts[mode], tally.cases[mode] / 8) << mode;
    }
  }
  for (const char* kind : {"vertex", "edge", "following", "cycle", "swapping"})
    EXPECT_GT(tally.kinds[kind], 10) << kind;
}

}  // namespace

TEST(PropertyDiscreteValidator, AgreesWithBruteForceOnFourAndEightNeighbourGrids) {
  runProperty(100000, {"4", "8"});
}

TEST(PropertyDiscreteValidator, AgreesWithBruteForceOn16And32NeighbourGridsAndRoadmaps) {
  runProperty(200000, {"16", "32", "roadmap"});
}

// The comparison can fail: a validator told a smaller forbidden set than the oracle's misses
// conflicts it should report.
TEST(PropertyDiscreteValidator, TheComparisonCatchesAValidatorWithOtherRules) {
  Tally tally;
  int caught = 0;
  for (unsigned seed = 300000; seed < 300100; ++seed) {
    const Case c = makeCase(seed, "4", "dense", ConflictSet::parse("following"), AtTarget::Stay);
    Problem lax = c.problem;
    lax.rules.forbidden = ConflictSet::parse("swapping");
    caught += compare(c, validateDiscretePlan(lax, c.plan), "dense", tally) != "";
  }
  EXPECT_GT(caught, 50);
}
