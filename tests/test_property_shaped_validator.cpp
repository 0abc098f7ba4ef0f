// Property: the shaped validator (geometry/shaped_validation.hpp, exact shape intervals with
// FCL and CGAL) agrees with the tests' brute-force check, which samples positions densely in
// time and tests overlap with the tests' own separating-axis code (sampled_geometry.hpp, no
// FCL), on random valid and corrupted plans: rectangles, convex polygons, discs and points in
// 2D (lattices, roadmaps, grids with blocked cells), boxes, spheres and points in 3D, with
// some plain discs (a radius, no shape) among them. Each case is made from its own seed,
// printed on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <mapf/geometry/shape.hpp>
#include <mapf/geometry/shaped_validation.hpp>

#include "continuous_cases.hpp"
#include "random_bodies.hpp"
#include "validator_comparison.hpp"

using namespace mapf;
using namespace mapf::test;

namespace {

ContinuousCase makeCase(unsigned seed, const std::string& graph, const std::string& mode,
                        bool stay) {
  return randomContinuousCase(
      seed, graph, mode, stay,
      [](std::mt19937& rng, int dim, int) { return randomShape(rng, dim); }, boundingRadius);
}

}  // namespace

TEST(PropertyShapedValidator, ShapesAgreeWithDenseSamplingAndTheTestsOwnOverlapTest) {
  ValidatorTally tally;
  unsigned seed = 9000;
  for (const std::string& graph : continuousGraphKinds())
    for (const std::string& mode : corruptionModes())
      // (blocked cells only on grids: four times as many cases there)
      for (int k = 0; k < (mode == "obstacle" ? 20 : 5); ++k, ++seed) {
        if (mode == "obstacle" && graph != "grid") continue;
        const bool stay = k % 3 != 2;
        const ContinuousCase c = makeCase(seed, graph, mode, stay);
        const std::string failures =
            compareWithSampling(c, geometry::validateShapedPlan(c.problem, c.plan), mode, tally);
        ASSERT_EQ(failures, "") << "seed " << seed << " (" << graph << ", " << mode << ", "
                                << (stay ? "stay" : "disappear") << ")";
      }
  expectEveryCorruptionExercised(tally);
  EXPECT_GT(tally.intervalSamples, 100000);
  EXPECT_GT(tally.obstacles["none"], 0);  // shapes on grids do touch blocked cells
}

// The tests' own bodies are the shapes the texts describe: the geometry module parses each
// text to a shape with the same bounding radius.
TEST(PropertyShapedValidator, TheTestsBodiesAreTheShapesOfTheirTexts) {
  std::mt19937 rng(77);
  for (int k = 0; k < 200; ++k) {
    const Body b = randomShape(rng, k % 2 ? 3 : 2);
    if (b.spec.empty()) continue;
    EXPECT_NEAR(geometry::parseShapeSpec(b.spec).boundingRadius(), boundingRadius(b), 1e-12)
        << b.spec;
  }
}

// The comparison can fail: a validator that ignores overlaps up to 0.05 deep disagrees with
// the brute-force check on some cases.
TEST(PropertyShapedValidator, TheComparisonCatchesATolerantValidator) {
  ContinuousValidationOptions lax;
  lax.overlapTolerance = 0.05;
  ValidatorTally tally;
  int caught = 0, compared = 0;
  for (unsigned seed = 9000; seed < 9060; ++seed, ++compared) {
    const ContinuousCase c = makeCase(seed, continuousGraphKinds()[seed % 5], "shadow", true);
    caught += compareWithSampling(c, geometry::validateShapedPlan(c.problem, c.plan, lax), "shadow",
                                  tally) != "";
  }
  std::printf("%d of %d cases caught\n", caught, compared);
  EXPECT_GT(caught, compared / 20);
}
