// The 2^k-neighbour move sets and the corner rule of lib/model/grid.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <mapf/model/grid.hpp>

using namespace mapf;

namespace {

bool hasMove(const std::vector<Cell>& moves, int dx, int dy) {
  return std::find(moves.begin(), moves.end(), Cell{dx, dy}) != moves.end();
}

GridMap openMap(int w, int h) { return GridMap(w, h); }

}  // namespace

TEST(GridMoves, SizesAreTwoToTheK) {
  EXPECT_EQ(moveSet(4).size(), 4u);
  EXPECT_EQ(moveSet(8).size(), 8u);
  EXPECT_EQ(moveSet(16).size(), 16u);
  EXPECT_EQ(moveSet(32).size(), 32u);
  EXPECT_THROW(moveSet(6), std::invalid_argument);
}

TEST(GridMoves, EachRingHasItsMoves) {
  const auto m4 = moveSet(4), m8 = moveSet(8), m16 = moveSet(16), m32 = moveSet(32);
  EXPECT_TRUE(hasMove(m4, 1, 0) && hasMove(m4, -1, 0) && hasMove(m4, 0, 1) && hasMove(m4, 0, -1));
  EXPECT_FALSE(hasMove(m4, 1, 1));
  EXPECT_TRUE(hasMove(m8, 1, 1) && hasMove(m8, -1, -1) && hasMove(m8, 1, -1));
  EXPECT_FALSE(hasMove(m8, 1, 2));
  EXPECT_TRUE(hasMove(m16, 1, 2) && hasMove(m16, -2, 1) && hasMove(m16, 2, -1));
  EXPECT_FALSE(hasMove(m16, 1, 3));
  EXPECT_TRUE(hasMove(m32, 1, 3) && hasMove(m32, -3, 1) && hasMove(m32, 2, 3) &&
              hasMove(m32, -3, -2));
  EXPECT_FALSE(hasMove(m32, 3, 3));
  // Every smaller neighbourhood is contained in the larger ones.
  for (Cell c : m16) EXPECT_TRUE(hasMove(m32, c.x, c.y));
}

TEST(GridMoves, WeightsAreEuclidean) {
  Grid g(openMap(7, 7), 32);
  const VertexId c = g.vertexAt(3, 3);
  EXPECT_DOUBLE_EQ(*g.graph().edgeWeight(c, g.vertexAt(4, 3)), 1.0);
  EXPECT_DOUBLE_EQ(*g.graph().edgeWeight(c, g.vertexAt(4, 4)), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(*g.graph().edgeWeight(c, g.vertexAt(4, 5)), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(*g.graph().edgeWeight(c, g.vertexAt(5, 6)), std::sqrt(13.0));
  EXPECT_EQ(g.graph().neighbors(c).size(), 32u);
  // A corner cell of an open 7x7 map: moves leaving the map are not edges.
  EXPECT_EQ(Grid(openMap(7, 7), 4).graph().neighbors(0).size(), 2u);
}

TEST(GridCornerRule, TouchingABlockedCornerBlocksTheDiagonal) {
  GridMap m = openMap(3, 3);
  m.setBlocked(1, 0, true);  // the diagonal (0,0) -> (1,1) touches this cell's corner only
  EXPECT_FALSE(segmentClear(m, {0, 0}, {1, 1}));
  EXPECT_TRUE(segmentClear(m, {0, 1}, {1, 2}));  // far from the blocked cell
  Grid g(m, 8);
  EXPECT_FALSE(g.graph().hasEdge(g.vertexAt(0, 0), g.vertexAt(1, 1)));
  EXPECT_FALSE(g.graph().hasEdge(g.vertexAt(2, 1), g.vertexAt(1, 0)));  // into a blocked cell
  EXPECT_TRUE(g.graph().hasEdge(g.vertexAt(0, 1), g.vertexAt(1, 2)));
}

TEST(GridCornerRule, StraightMovesAlongAWallAreAllowed) {
  GridMap m = openMap(3, 2);
  m.setBlocked(0, 0, true);
  m.setBlocked(1, 0, true);
  m.setBlocked(2, 0, true);
  Grid g(m, 4);
  EXPECT_TRUE(g.graph().hasEdge(g.vertexAt(0, 1), g.vertexAt(1, 1)));  // shares only a side
}

TEST(GridCornerRule, KnightMoveThroughABlockedCellIsBlocked) {
  // (0,0) -> (1,2) passes through the shared side of cells (0,1) and (1,1) at (0.5, 1).
  for (Cell blocked : {Cell{0, 1}, Cell{1, 1}}) {
    GridMap m = openMap(2, 3);
    m.setBlocked(blocked.x, blocked.y, true);
    EXPECT_FALSE(segmentClear(m, {0, 0}, {1, 2})) << blocked.x << "," << blocked.y;
  }
  GridMap m = openMap(2, 3);
  m.setBlocked(1, 0, true);  // not on the segment
  EXPECT_TRUE(segmentClear(m, {0, 0}, {1, 2}));
}

TEST(GridCornerRule, LongMovesCheckEveryCellOnTheWay) {
  // (0,0) -> (3,1): the segment crosses cells (1,0) and (2,1); it touches no other cell.
  GridMap a = openMap(4, 2);
  a.setBlocked(1, 0, true);
  EXPECT_FALSE(segmentClear(a, {0, 0}, {3, 1}));
  GridMap b = openMap(4, 2);
  b.setBlocked(2, 1, true);
  EXPECT_FALSE(segmentClear(b, {0, 0}, {3, 1}));
  GridMap c = openMap(4, 2);
  c.setBlocked(0, 1, true);
  c.setBlocked(3, 0, true);
  EXPECT_TRUE(segmentClear(c, {0, 0}, {3, 1}));
}

TEST(Grid, VerticesAreThePassableCells) {
  GridMap m = openMap(3, 2);
  m.setBlocked(1, 0, true);
  Grid g(m, 4);
  EXPECT_EQ(g.graph().numVertices(), 5);
  EXPECT_EQ(g.vertexAt(1, 0), kNoVertex);
  EXPECT_EQ(g.vertexAt(5, 0), kNoVertex);
  const VertexId v = g.vertexAt(2, 1);
  EXPECT_EQ(g.cellOf(v), (Cell{2, 1}));
  EXPECT_DOUBLE_EQ(g.graph().position(v).x, 2.0);
  EXPECT_DOUBLE_EQ(g.graph().position(v).y, 1.0);
}
