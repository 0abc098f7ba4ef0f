#pragma once
// A continuous or shaped validator's report on a case of continuous_cases.hpp against the
// tests' brute-force check (sampled_plan_check.hpp): the same agents with path errors, the same
// pairs colliding, collision intervals that are the sampled overlap, the same verdict and
// costs. Used by the validators' property tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <mapf/validate/report.hpp>

#include "continuous_cases.hpp"
#include "sampled_plan_check.hpp"

namespace mapf::test {

constexpr double kStep = 1e-3;  // time step of the sampling

// The agents named by the validator's errors ("agent i: ...").
inline std::set<int> agentsWithErrors(const ValidationReport& r) {
  std::set<int> out;
  for (const std::string& e : r.errors)
    if (e.rfind("agent ", 0) == 0) out.insert(std::stoi(e.substr(6)));
  return out;
}

struct ValidatorTally {
  std::map<std::string, int> cases, invalid, collide, free, unsure, errors, obstacles;
  int intervalSamples = 0;
};

// Compares a validator's report `r` on a case with the brute-force check; returns the failures
// ("" when they agree). Pairs and agents the sampling cannot decide are left out.
inline std::string compareWithSampling(const ContinuousCase& c, const ValidationReport& r,
                                       const std::string& mode, ValidatorTally& tally) {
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
        if (!reported.empty())
          fail << "agents " << i << "," << j << ": a collision of an unusable path; ";
        continue;
      }
      for (size_t k = 1; k < reported.size(); ++k)
        if (!(reported[k]->tEnter > reported[k - 1]->tExit))
          fail << "agents " << i << "," << j << ": collisions not separate and in time order; ";
      // The reported intervals must be the sampled overlap: every deep sample inside one, no
      // clearly apart sample inside one (up to a step at their ends).
      std::ostringstream intervals;
      const auto checkIntervals = [&](double t, double s) {
        bool near = false, deep = false;
        for (const CollisionReport* h : reported) {
          near = near || (t >= h->tEnter - kStep && t <= h->tExit + kStep);
          deep = deep || (t > h->tEnter + kStep && t < h->tExit - kStep);
        }
        ++tally.intervalSamples;
        if (s < -kDeep && !near) intervals << "overlap at t = " << t << " outside every interval; ";
        if (s > kDeep && deep) intervals << "apart at t = " << t << " inside an interval; ";
      };
      const bool points = pointPair(c.bodies[i], c.bodies[j]);
      const Verdict v =
          points ? scanPoints(tracks[i], tracks[j]).verdict(kPointHeadway)
                 : scanBodies(c.bodies[i], tracks[i], c.bodies[j], tracks[j], kStep, checkIntervals)
                       .verdict;
      if (!intervals.str().empty())
        fail << "agents " << i << "," << j << ": " << intervals.str().substr(0, 200);
      (v == Verdict::Collide ? tally.collide
       : v == Verdict::Free  ? tally.free
                             : tally.unsure)[mode]++;
      if (v == Verdict::Unsure) {
        unsure = true;
        continue;
      }
      collides = collides || v == Verdict::Collide;
      if ((v == Verdict::Collide) != !reported.empty())
        fail << "agents " << i << "," << j << ": the sampled check says " << verdictName(v)
             << ", the validator reports " << reported.size() << " collisions; ";
    }

  if (!unsure && r.valid != (!faulty && !collides))
    fail << "validator says " << (r.valid ? "valid" : "invalid") << "; ";
  const PlanCosts costs = sampledCosts(p, c.plan);
  if (std::abs(costs.soc - r.soc) > 1e-9 || std::abs(costs.makespan - r.makespan) > 1e-9 ||
      std::abs(costs.fuel - r.fuel) > 1e-9)
    fail << "costs " << r.soc << "/" << r.makespan << "/" << r.fuel << ", sampled " << costs.soc
         << "/" << costs.makespan << "/" << costs.fuel << "; ";
  ++tally.cases[mode];
  tally.invalid[mode] += !r.valid;
  return fail.str();
}

/// Prints the tally and expects every corruption to have exercised what it is for.
inline void expectEveryCorruptionExercised(ValidatorTally& tally) {
  for (const std::string& mode : corruptionModes()) {
    std::printf(
        "%-8s %3d cases, %3d invalid; pairs: %3d collide, %3d free, %3d unsure; agents: "
        "%3d with path errors, %3d on blocked cells\n",
        mode.c_str(), tally.cases[mode], tally.invalid[mode], tally.collide[mode], tally.free[mode],
        tally.unsure[mode], tally.errors[mode], tally.obstacles[mode]);
    EXPECT_LE(tally.unsure[mode], (tally.collide[mode] + tally.free[mode]) / 5) << mode;
    if (mode == "teleport" || mode == "timing" || mode == "offgraph") {
      EXPECT_GE(tally.errors[mode], tally.cases[mode] * 3 / 4) << mode;
    } else {
      EXPECT_EQ(tally.errors[mode], 0) << mode;
    }
    if (mode == "shadow" || mode == "headon" || mode == "onto" || mode == "delay") {
      EXPECT_GT(tally.collide[mode], tally.cases[mode] / 4) << mode;
    }
    if (mode == "obstacle") {
      EXPECT_GE(tally.obstacles[mode], tally.cases[mode] * 3 / 4) << mode;
    }
  }
  EXPECT_GT(tally.free["none"], tally.collide["none"]);
}

}  // namespace mapf::test
