#pragma once
// Roadmaps in GraphML, as written by OMPL (PlannerData::printGraphML: boost's write_graphml
// with a "coords" string "x,y[,z]" per node and a "weight" per edge; PlannerData is a
// directed graph, so edgedefault is "directed" and planners list each edge both ways) and by
// Continuous-CBS (the same layout: nodes n0..n{N-1} in document order, first <data> child
// "x,y", edges directed and listed both ways). Vertex ids are the nodes' order in the
// document. Under edgedefault "undirected" each edge is added both ways; a missing weight
// is the Euclidean length.
//
// Details of the reader:
// - Coordinates come from the node key with attr.name "coords" ("x,y" or "x,y,z"), else from
//   keys named "x", "y" (and "z"), else from the node's first <data> child (Continuous-CBS).
//   All nodes must have the same number of coordinates; 3 make a 3D graph.
// - Weights come from the edge key with attr.name "weight" (or its <default>); they must be
//   finite and not negative. A weight is the edge's length (a move takes length / speed in
//   continuous time), so with EdgeWeights::FromFile it must also be at least the Euclidean
//   distance between the nodes, and > 0 unless they are at one point (edgeWeightRefusal,
//   model/graph.hpp). (Length 0 occurs: Continuous-CBS's sparse roadmap has two nodes at one
//   point, n85 and n120, joined by an edge.) An edge's "directed" attribute overrides the
//   graph's edgedefault.
// - Self-loops are skipped (waiting is always possible); a repeated edge is kept once.
// - Continuous-CBS's own roadmaps carry weight 1 on every edge (OMPL's default edge weight),
//   while Continuous-CBS itself uses the Euclidean length: read them with
//   EdgeWeights::Euclidean (with FromFile they are refused: 1 is shorter than most edges).
#include <string>

#include <mapf/model/graph.hpp>

namespace mapf {

/// Where a roadmap's edge weights come from.
enum class EdgeWeights {
  FromFile,   ///< the file's weight where given, the Euclidean length elsewhere
  Euclidean,  ///< always the Euclidean length (the file's weights are still checked)
};

/// Reads a roadmap with the file's weights. Throws InputError (file:line) on malformed files.
Graph readGraphMl(const std::string& path);
/// Reads a roadmap with the weights chosen. Throws InputError (file:line) on malformed files.
Graph readGraphMl(const std::string& path, EdgeWeights weights);
/// Writes a GraphML readable by mapf, OMPL tools and Continuous-CBS: nodes n0.. in vertex
/// order with a "coords" key, every directed edge (so undirected ones appear both ways)
/// with a "weight" key, numbers at round-trip precision.
void writeGraphMl(const std::string& path, const Graph& graph);

}  // namespace mapf
