#pragma once
// The 2^k-neighbour grid graph of a GridMap (k = 2..5: 4, 8, 16 or 32 neighbours).
// One vertex per passable cell, at the cell centre; a move's weight is its Euclidean
// length. A move is allowed only if the closed segment between the two cell centres
// does not meet any blocked cell's closed square: a segment that only touches a blocked
// cell's corner is blocked too (no corner cutting; the MovingAI octile convention).
#include <memory>
#include <utility>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/model/grid_map.hpp>

namespace mapf {

/// A cell of a grid map.
struct Cell {
  int x = 0;  ///< column
  int y = 0;  ///< row
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }  ///< same cell
};

/// The moves (dx, dy) of the 2^k neighbourhood; `neighborhood` is 4, 8, 16 or 32.
std::vector<Cell> moveSet(int neighborhood);
/// Whether `neighborhood` is 4, 8, 16 or 32.
bool validNeighborhood(int neighborhood);

/// True when the segment between the centres of cells a and b meets no blocked cell
/// (and both cells are inside the map and passable).
bool segmentClear(const GridMap& map, Cell a, Cell b);

/// A grid map with its 2^k-neighbour graph: one vertex per passable cell.
class Grid {
 public:
  /// Builds the graph of `map` with 4, 8, 16 or 32 neighbours.
  Grid(GridMap map, int neighborhood);

  const GridMap& map() const { return map_; }          ///< the cells
  int neighborhood() const { return neighborhood_; }  ///< 4, 8, 16 or 32
  const Graph& graph() const { return graph_; }       ///< vertices at the passable cells' centres

  /// Vertex of cell (x, y), or kNoVertex when blocked or outside.
  VertexId vertexAt(int x, int y) const {
    return map_.inside(x, y) ? cellVertex_[y * map_.width() + x] : kNoVertex;
  }
  /// The cell of vertex v.
  Cell cellOf(VertexId v) const { return vertexCell_[v]; }

 private:
  GridMap map_;
  int neighborhood_;
  Graph graph_;
  std::vector<VertexId> cellVertex_;
  std::vector<Cell> vertexCell_;
};

}  // namespace mapf
