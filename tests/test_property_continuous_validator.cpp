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
#include "validator_comparison.hpp"

using namespace mapf;
using namespace mapf::test;

namespace {

// Discs and spheres of radius 0.1-0.6, and on lattices and roadmaps points a third of the time.
Body randomDisc(std::mt19937& rng, int dimension, bool points) {
  if (points && cases_detail::integer(rng, 0, 2) == 0) return roundBody(0, dimension, false);
  return roundBody(cases_detail::hundredths(rng, 0.1, 0.6), dimension, false);
}

ContinuousCase makeCase(unsigned seed, const std::string& graph, const std::string& mode, bool stay,
                        bool pointsOnly) {
  return randomContinuousCase(
      seed, graph, mode, stay,
      [&](std::mt19937& rng, int dim, int) {
        return pointsOnly ? roundBody(0, dim, false) : randomDisc(rng, dim, graph != "grid");
      },
      [](const Body& b) { return b.radius; });
}

void runProperty(unsigned firstSeed, int casesPerKind, bool pointsOnly) {
  ValidatorTally tally;
  unsigned seed = firstSeed;
  for (const std::string& graph : continuousGraphKinds())
    for (const std::string& mode : corruptionModes())
      // (blocked cells only on grids: four times as many cases there)
      for (int k = 0; k < (mode == "obstacle" ? 4 : 1) * casesPerKind; ++k, ++seed) {
        if (pointsOnly && graph == "grid") continue;  // point agents on grids: the discrete model
        if (mode == "obstacle" && graph != "grid") continue;
        const bool stay = k % 3 != 2;
        const ContinuousCase c = makeCase(seed, graph, mode, stay, pointsOnly);
        const std::string failures =
            compareWithSampling(c, validateTimedPlan(c.problem, c.plan), mode, tally);
        ASSERT_EQ(failures, "") << "seed " << seed << " (" << graph << ", " << mode << ", "
                                << (stay ? "stay" : "disappear") << ")";
      }
  expectEveryCorruptionExercised(tally);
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
  ValidatorTally tally;
  int caught = 0, compared = 0;
  for (unsigned seed = 1000; seed < 1200; ++seed) {
    const std::string& graph = continuousGraphKinds()[seed % 4];
    const ContinuousCase c = makeCase(seed, graph, "shadow", true, seed % 2 == 0);
    caught +=
        compareWithSampling(c, validateTimedPlan(c.problem, c.plan, lax), "shadow", tally) != "";
    ++compared;
  }
  std::printf("%d of %d cases caught\n", caught, compared);
  EXPECT_GT(caught, compared / 20);
}
