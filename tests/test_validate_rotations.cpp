// The rotation search behind the validator's cycle conflicts.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include <mapf/validate/rotation_cycles.hpp>

using namespace mapf;

namespace {
using Moves = std::vector<std::pair<VertexId, VertexId>>;
using Cycles = std::vector<std::vector<VertexId>>;
}  // namespace

TEST(ValidateRotations, NoMovesNoCycles) {
  const RotationSearch r = findRotations({});
  EXPECT_TRUE(r.cycles.empty());
  EXPECT_TRUE(r.complete);
}

TEST(ValidateRotations, ChainIsNoCycle) {
  EXPECT_TRUE(findRotations(Moves{{1, 2}, {2, 3}, {3, 4}}).cycles.empty());
}

TEST(ValidateRotations, TwoCycleIsASwapNotARotation) {
  EXPECT_TRUE(findRotations(Moves{{4, 7}, {7, 4}}).cycles.empty());
}

TEST(ValidateRotations, ThreeCycleStartsAtItsSmallestVertex) {
  EXPECT_EQ(findRotations(Moves{{5, 9}, {9, 2}, {2, 5}}).cycles, Cycles({{2, 5, 9}}));
}

TEST(ValidateRotations, DuplicateMovesAndTailsDoNotMatter) {
  // 7 -> 1 leads into the cycle; 3 -> 8 leads out of it; 1 -> 2 appears twice.
  EXPECT_EQ(findRotations(Moves{{7, 1}, {1, 2}, {1, 2}, {2, 3}, {3, 1}, {3, 8}}).cycles,
            Cycles({{1, 2, 3}}));
}

TEST(ValidateRotations, DisjointCyclesAreAllFound) {
  EXPECT_EQ(findRotations(Moves{{10, 11}, {11, 12}, {12, 13}, {13, 10}, {3, 1}, {1, 2}, {2, 3}})
                .cycles,
            Cycles({{1, 2, 3}, {10, 11, 12, 13}}));
}

TEST(ValidateRotations, SharedVertexGivesEverySimpleCycle) {
  // Two agents leave vertex 3, one to 1 and one to 4: cycles 1-2-3 and 1-2-3-4.
  EXPECT_EQ(findRotations(Moves{{1, 2}, {2, 3}, {3, 1}, {3, 4}, {4, 1}}).cycles,
            Cycles({{1, 2, 3}, {1, 2, 3, 4}}));
  // A swap 1 <-> 2 beside the rotation 1 -> 2 -> 3 -> 1 is not reported.
  EXPECT_EQ(findRotations(Moves{{1, 2}, {2, 1}, {2, 3}, {3, 1}}).cycles, Cycles({{1, 2, 3}}));
}

TEST(ValidateRotations, LongRotationIsOneCycle) {
  Moves moves;
  const int n = 2000;
  for (int k = 0; k < n; ++k) moves.emplace_back((k * 7919) % n, ((k + 1) * 7919) % n);
  const RotationSearch r = findRotations(moves);
  ASSERT_EQ(r.cycles.size(), 1u);
  EXPECT_EQ(r.cycles[0].size(), size_t(n));
  EXPECT_EQ(r.cycles[0][0], 0);
  EXPECT_EQ(r.cycles[0][1], 7919 % n);
}

TEST(ValidateRotations, BudgetStopsAnExplosiveSearch) {
  Moves complete;  // every move between 12 vertices: billions of simple cycles
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 12; ++b)
      if (a != b) complete.emplace_back(a, b);
  const RotationSearch r = findRotations(complete, 10000);
  EXPECT_FALSE(r.complete);
}
