#pragma once
// The conflict footprints of large agents on a grid (Li et al., AAAI 2019): for every pair of
// agent footprints, which pairs of actions collide, and, per footprint, which vertices and
// moves it can use. Built on a FootprintGeometry (footprint_geometry.hpp), whose exact
// answers it caches.
//
// Why a table: shapes translate without rotation and a grid is translation-invariant, so
// whether action u -> v of footprint A collides with action u' -> v' of footprint B (in the
// same unit time step) depends only on A, B, the two move directions and the offset u' - u.
// Each such answer is computed once, on first use, from the exact pair query, and stored in a
// dense block per (A, B, direction of A, direction of B) over the offsets within reach (the
// sum of both bounding radii and both move lengths); farther offsets never collide.
//
// Usable vertices and moves: a vertex is usable when the footprint resting at its cell
// centre is clear of blocked and outside cells, a move (an edge of the grid graph) when the
// footprint swept along it is; the usable subgraph of each footprint is the low level's graph.
#include <memory>
#include <utility>
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/search/footprint_geometry.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

/// An action of one time step: a move u -> v, or a wait (u == v).
struct GridAction {
  VertexId from = kNoVertex, to = kNoVertex;
};

class FootprintTable {
 public:
  /// `problem` must be on a grid; `geometry` gives its agents' footprints. When `deadline`
  /// expires while the usable subgraphs are built, the table is incomplete (some footprints
  /// have no usable graph): the caller must check complete() before using it.
  FootprintTable(const Problem& problem, std::unique_ptr<FootprintGeometry> geometry,
                 const Deadline& deadline = Deadline::never());

  const Grid& grid() const { return grid_; }
  /// Whether every footprint's usable subgraph was built (false when the deadline expired).
  bool complete() const { return static_cast<int>(usable_.size()) == numFootprints(); }
  const FootprintGeometry& geometry() const { return *geometry_; }
  int numFootprints() const { return geometry_->numFootprints(); }
  int footprintOf(int agent) const { return geometry_->footprintOf(agent); }

  /// The footprint's usable subgraph (same vertex ids as the grid graph).
  const StepGraph& usableGraph(int footprint) const { return *usable_[footprint]; }
  bool usableVertex(int footprint, VertexId v) const { return usableVertex_[footprint][v]; }

  /// Whether footprint fa doing action a and footprint fb doing action b, in the same time
  /// step, collide.
  bool collide(int fa, GridAction a, int fb, GridAction b) const;
  /// Whether the two footprints resting at va and vb overlap.
  bool restingOverlap(int fa, VertexId va, int fb, VertexId vb) const {
    return collide(fa, {va, va}, fb, {vb, vb});
  }
  /// Every action of footprint fa (a wait or a move of the neighbourhood, between vertices of
  /// the grid) that collides with footprint fb doing `b` in the same step; appended to `out`.
  void collidingActions(int fa, int fb, GridAction b, std::vector<GridAction>& out) const;

 private:
  struct Block {
    int reach = 0;              // offsets in [-reach, reach]^2
    std::vector<signed char> hit;  // -1 not computed yet, 0 no, 1 collide
  };
  struct Offset {
    int dx, dy, dir;  // a's action from (cell of b's start) - (dx, dy), in direction dir
  };
  int direction(VertexId u, VertexId v) const;  // index into dirs_, -1 when not an action
  Block& block(int fa, int fb, int da, int db) const;
  bool lookup(Block& blk, int fa, int fb, int da, int db, int dx, int dy) const;
  const std::vector<Offset>& collidingOffsets(int fa, int fb, int db) const;

  const Grid& grid_;
  std::unique_ptr<FootprintGeometry> geometry_;
  std::vector<Cell> dirs_;                  // 0: the wait, then the neighbourhood's moves
  int dirIndex_[7][7];                      // by (dx + 3, dy + 3)
  std::vector<std::unique_ptr<StepGraph>> usable_;
  std::vector<std::vector<char>> usableVertex_;
  mutable std::vector<std::unique_ptr<Block>> blocks_;
  mutable std::vector<std::unique_ptr<std::vector<Offset>>> offsets_;
};

}  // namespace mapf
