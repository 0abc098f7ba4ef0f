// Property: the continuous validator (lib/validate/continuous_validator.hpp) agrees with the
// tests' brute-force check (sampled_plan_check.hpp: positions sampled densely in time for
// discs and spheres, shared points by segment intersection for point agents under the
// headway rule) on random valid and corrupted plans, in 2D and 3D, on lattices, roadmaps and
// grids with obstacles, under stay- and disappear-at-target. Every case is made from its own
// seed, printed on failure.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <mapf/validate/continuous_validator.hpp>

#include "continuous_cases.hpp"
#include "sampled_plan_check.hpp"

using namespace mapf;
using namespace mapf::test;

namespace {

constexpr double kStep = 1e-3;

// The agents named by the validator's errors ("agent i: ...").
std::set<int> agentsWithErrors(const ValidationReport& r) {
  std::set<int> out;
  for (const std::string& e : r.errors)
    if (e.rfind("agent ", 0) == 0) out.insert(std::stoi(e.substr(6)));
  return out;
}

struct Tally {
  std::map<std::string, int> cases, invalid, collide, free, unsure, errors, obstacles;
  int intervalSamples = 0;
};

// Compares the validator's report `r` with the brute-force check on one case; returns the
// failures.
std::string compare(const ContinuousCase& c, const ValidationReport& r, const std::string& mode,
                    Tally& tally) {
  std::ostringstream fail;
  const Problem& p = c.problem;
  const int n = p.numAgents();
  const bool stay = p.rules.atTarget == AtTarget::Stay;

  // Path errors, agent by agent.
  const std::set<int> flagged = agentsWithErrors(r);
  std::vector<AgentPathCheck> own;
  bool unsure = false, faulty = false;
  for (int i = 0; i < n; ++i) {
    own.push_back(checkAgentPath(p, i, c.plan.paths[i], c.bodies[i]));
    if (own[i].obstacle == Verdict::Unsure) {
      unsure = true;
      continue;
    }
    faulty = faulty || own[i].faulty();
    if (own[i].faulty() != (flagged.count(i) > 0))
      fail << "agent " << i << ": validator " << (flagged.count(i) ? "reports" : "finds no")
           << " path errors, the sampled check " << own[i].errors << " (obstacle "
           << verdictName(own[i].obstacle) << "); ";
    tally.errors[mode] += own[i].errors > 0;
    tally.obstacles[mode] += own[i].obstacle == Verdict::Collide;
  }

  // Collisions, pair by pair.
  std::vector<Track> tracks;
  for (int i = 0; i < n; ++i)
    tracks.push_back(own[i].usable ? trackOf(p.g(), c.plan.paths[i], stay) : Track{});
  bool collides = false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      std::vector<const CollisionReport*> reported;
      for (const CollisionReport& h : r.collisions)
        if (h.agents == std::vector<int>{i, j}) reported.push_back(&h);
      if (!own[i].usable || !own[j].usable) {
        if (!reported.empty()) fail << "agents " << i << "," << j << ": a collision of an unusable path; ";
        continue;
      }
      for (size_t k = 1; k < reported.size(); ++k)
        if (!(reported[k]->tEnter > reported[k - 1]->tExit))
          fail << "agents " << i << "," << j << ": collisions not separate and in time order; ";
      const Verdict v = pairVerdict(c.bodies[i], tracks[i], c.bodies[j], tracks[j], kStep);
      (v == Verdict::Collide ? tally.collide : v == Verdict::Free ? tally.free : tally.unsure)[mode]++;
      if (v == Verdict::Unsure) {
        unsure = true;
        continue;
      }
      collides = collides || v == Verdict::Collide;
      if ((v == Verdict::Collide) != !reported.empty())
        fail << "agents " << i << "," << j << ": the sampled check says " << verdictName(v)
             << ", the validator reports " << reported.size() << " collisions; ";
      const bool points = c.bodies[i].radius == 0 && c.bodies[j].radius == 0;
      if (points) continue;
      // The reported intervals are the sampled overlap: every deep sample inside one, no
      // clearly apart sample inside one (up to a step at their ends).
      scanBodies(c.bodies[i], tracks[i], c.bodies[j], tracks[j], kStep, [&](double t, double s) {
        bool near = false, deep = false;
        for (const CollisionReport* h : reported) {
          near = near || (t >= h->tEnter - kStep && t <= h->tExit + kStep);
          deep = deep || (t > h->tEnter + kStep && t < h->tExit - kStep);
        }
        ++tally.intervalSamples;
        if (s < -kDeep && !near)
          fail << "agents " << i << "," << j << ": overlap at t = " << t << " outside every interval; ";
        if (s > kDeep && deep)
          fail << "agents " << i << "," << j << ": apart at t = " << t << " inside an interval; ";
      });
    }

  if (!unsure && r.valid != (!faulty && !collides))
    fail << "validator says " << (r.valid ? "valid" : "invalid") << "; ";
  const PlanCosts costs = sampledCosts(p, c.plan);
  if (std::abs(costs.soc - r.soc) > 1e-9 || std::abs(costs.makespan - r.makespan) > 1e-9 ||
      std::abs(costs.fuel - r.fuel) > 1e-9)
    fail << "costs " << r.soc << "/" << r.makespan << "/" << r.fuel << ", sampled "
         << costs.soc << "/" << costs.makespan << "/" << costs.fuel << "; ";
  ++tally.cases[mode];
  tally.invalid[mode] += !r.valid;
  return fail.str();
}

// Discs and spheres of radius 0.1-0.6, and on lattices and roadmaps points a third of the time.
Body randomDisc(std::mt19937& rng, int dimension, bool points) {
  if (points && cases_detail::integer(rng, 0, 2) == 0) return roundBody(0, dimension, false);
  return roundBody(cases_detail::hundredths(rng, 0.1, 0.6), dimension, false);
}

ContinuousCase makeCase(unsigned seed, const std::string& graph, const std::string& mode,
                        bool stay, bool pointsOnly) {
  return randomContinuousCase(
      seed, graph, mode, stay,
      [&](std::mt19937& rng, int dim, int) {
        return pointsOnly ? roundBody(0, dim, false) : randomDisc(rng, dim, graph != "grid");
      },
      [](const Body& b) { return b.radius; });
}

void runProperty(unsigned firstSeed, int casesPerKind, bool pointsOnly) {
  Tally tally;
  unsigned seed = firstSeed;
  for (const std::string& graph : continuousGraphKinds())
    for (const std::string& mode : corruptionModes())
      for (int k = 0; k < casesPerKind; ++k, ++seed) {
        if (pointsOnly && graph == "grid") continue;  // point agents on grids: the discrete model
        const bool stay = k % 3 != 2;
        const ContinuousCase c = makeCase(seed, graph, mode, stay, pointsOnly);
        const std::string failures = compare(c, validateTimedPlan(c.problem, c.plan), mode, tally);
        ASSERT_EQ(failures, "") << "seed " << seed << " (" << graph << ", " << mode << ", "
                                << (stay ? "stay" : "disappear") << ")";
      }
  // Every corruption exercises what it is for.
  for (const std::string& mode : corruptionModes()) {
    std::printf("%-8s %3d cases, %3d invalid; pairs: %3d collide, %3d free, %3d unsure; agents: "
                "%3d with path errors, %3d on blocked cells\n",
                mode.c_str(), tally.cases[mode], tally.invalid[mode], tally.collide[mode],
                tally.free[mode], tally.unsure[mode], tally.errors[mode], tally.obstacles[mode]);
    EXPECT_LE(tally.unsure[mode], (tally.collide[mode] + tally.free[mode]) / 5) << mode;
    if (mode == "teleport" || mode == "timing" || mode == "offgraph") {
      EXPECT_GE(tally.errors[mode], tally.cases[mode] * 3 / 4) << mode;
    } else {
      EXPECT_EQ(tally.errors[mode], 0) << mode;
    }
    if (mode != "none" && mode != "offgraph" && mode != "timing" && mode != "teleport") {
      EXPECT_GT(tally.collide[mode], tally.cases[mode] / 4) << mode;
    }
  }
  EXPECT_GT(tally.free["none"], tally.collide["none"]);
  if (!pointsOnly) {
    EXPECT_GT(tally.intervalSamples, 100000);
    EXPECT_GT(tally.obstacles["none"], 0);  // discs on grids do touch blocked cells
  }
}

}  // namespace

TEST(PropertyContinuousValidator, DiscsSpheresAndPointsAgreeWithDenseSampling) {
  runProperty(1000, 6, false);
}

TEST(PropertyContinuousValidator, PointAgentsAgreeWithTheHeadwayAtSharedPoints) {
  runProperty(5000, 6, true);
}

// The comparison can fail: a validator that ignores overlaps up to 0.05 deep and headway
// shortfalls up to 0.05 disagrees with the brute-force check on some of the same cases.
TEST(PropertyContinuousValidator, TheComparisonCatchesATolerantValidator) {
  ContinuousValidationOptions lax;
  lax.overlapTolerance = 0.05;
  lax.headwayTolerance = 0.05;
  Tally tally;
  int caught = 0, compared = 0;
  for (unsigned seed = 1000; seed < 1200; ++seed) {
    const std::string& graph = continuousGraphKinds()[seed % 4];
    const ContinuousCase c = makeCase(seed, graph, "shadow", true, seed % 2 == 0);
    caught += compare(c, validateTimedPlan(c.problem, c.plan, lax), "shadow", tally) != "";
    ++compared;
  }
  std::printf("%d of %d cases caught\n", caught, compared);
  EXPECT_GT(caught, compared / 20);
}
