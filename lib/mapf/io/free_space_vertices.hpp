#pragma once
// The vertices of a plan read in free space (a scene without a roadmap): the plan's own
// positions are the vertices, and its moves between them are the edges (straight segments of
// their Euclidean length), so the validators check the motions as the plan writes them.
//
// The problem's own vertices (its agents' starts and goals) come first, and a position that
// matches one of them within VertexLookup's tolerance is that vertex: a path that starts and
// ends at its agent's start and goal is seen to do so, and one that does not is reported.
// Every other position becomes a vertex of its own (equal coordinates, one vertex).
#include <array>
#include <map>
#include <vector>

#include <mapf/io/vertex_lookup.hpp>
#include <mapf/model/graph.hpp>
#include <mapf/model/plan.hpp>

namespace mapf {

class FreeSpaceVertices {
 public:
  /// Starts with the vertices of `given` (kept by reference; it must outlive this).
  explicit FreeSpaceVertices(const Graph& given);

  /// The vertex at p: one of the given vertices, a position seen before, or a new vertex.
  VertexId at(const Point& p);

  /// The given vertices and every position added, in their order, with an edge for each move
  /// of `plan` between two different vertices (a wait needs none).
  Graph motionGraph(const Plan& plan) const;

 private:
  const Graph& given_;
  VertexLookup lookup_;
  std::vector<Point> added_;  // vertex given_.numVertices() + k is added_[k]
  std::map<std::array<double, 3>, VertexId> byPosition_;
};

}  // namespace mapf
