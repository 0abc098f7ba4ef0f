#pragma once
// Conflict tables of a roadmap for large agents: which pairs of graph elements (vertex or
// edge, vertex or edge) can ever conflict, i.e. an agent at (or on) one and another agent at
// (or on) the other can overlap for some timing. That holds exactly when their swept volumes
// overlap: a vertex sweeps its agent's shape, an edge the shape moved along the segment.
//
// With several shapes, a pair of elements is in the table when some two shapes of the set
// (also a shape with itself) conflict there, so the table is a safe filter for any two agents
// of the set. Edges are undirected (u -> v and v -> u sweep the same volume).
//
// Building: FCL's dynamic AABB tree (broad phase) over the axis-aligned boxes of all swept
// volumes, then the exact test sweptVolumesIntersect (narrow phase) on each candidate pair.
//
// Cache: loadOrBuild keeps tables as binary files <cache dir>/conflict-table-<key>.bin, where
// key is a 64-bit hash of the graph's coordinates and edges, the shapes and the tolerance;
// a file whose header does not match is rebuilt. The cache directory is
// ConflictTableOptions::cacheDir, else $MAPF_CACHE_DIR, else $XDG_CACHE_HOME/mapf, else
// $HOME/.cache/mapf.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/geometry/timed_pair.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf::geometry {

/// A vertex (ids 0 .. V-1) or an undirected edge (ids V .. V+E-1) of a graph.
using ElementId = int;

struct ConflictTableOptions {
  bool useCache = true;
  std::string cacheDir;  // empty: defaultConflictCacheDir()
  double overlapTolerance = kOverlapTolerance;
};

/// $MAPF_CACHE_DIR, else $XDG_CACHE_HOME/mapf, else $HOME/.cache/mapf, else "" (no cache).
std::string defaultConflictCacheDir();

class ConflictTable {
 public:
  /// Builds the table; nullopt when the deadline expires first. Throws std::invalid_argument
  /// on an empty shape set or shapes of another dimension than the graph.
  static std::optional<ConflictTable> build(const Graph& graph, const std::vector<Shape>& shapes,
                                            const Deadline& deadline = Deadline::never(),
                                            double overlapTolerance = kOverlapTolerance);
  /// The cached table when present and matching, else builds it and writes the cache
  /// (a failure to write is not an error: loadedFromCache() and cacheFile() tell what happened).
  static std::optional<ConflictTable> loadOrBuild(const Graph& graph,
                                                  const std::vector<Shape>& shapes,
                                                  const ConflictTableOptions& options = {},
                                                  const Deadline& deadline = Deadline::never());

  int numVertices() const { return numVertices_; }
  int numEdges() const { return static_cast<int>(edges_.size()); }  // undirected
  int numElements() const { return numVertices_ + numEdges(); }
  ElementId vertexElement(VertexId v) const { return v; }
  /// The element of the undirected edge {u, v}, or nullopt when the graph has no such edge.
  std::optional<ElementId> edgeElement(VertexId u, VertexId v) const;
  bool isVertex(ElementId e) const { return e < numVertices_; }
  /// The two end vertices of an element (both the same for a vertex).
  std::array<VertexId, 2> endpoints(ElementId e) const;

  /// Whether agents on elements a and b can ever conflict (symmetric; a == b allowed).
  bool canConflict(ElementId a, ElementId b) const;
  /// The elements that can conflict with e, ascending.
  std::vector<ElementId> conflicting(ElementId e) const;
  /// Number of unordered conflicting pairs {a, b} (including a == b).
  std::int64_t numPairs() const;

  std::uint64_t key() const { return key_; }
  bool loadedFromCache() const { return loadedFromCache_; }
  const std::string& cacheFile() const { return cacheFile_; }

 private:
  ConflictTable() = default;
  void indexGraph(const Graph& graph);
  bool load(const std::string& path);
  bool save(const std::string& path) const;

  int numVertices_ = 0;
  std::vector<std::array<VertexId, 2>> edges_;  // (u < v), sorted
  std::vector<std::int64_t> offsets_;           // CSR over elements
  std::vector<ElementId> partners_;             // sorted within each element
  std::uint64_t key_ = 0;
  bool loadedFromCache_ = false;
  std::string cacheFile_;
};

/// The cache key of a graph and a set of shapes (order and repetition of shapes ignored).
std::uint64_t conflictTableKey(const Graph& graph, const std::vector<Shape>& shapes,
                               double overlapTolerance = kOverlapTolerance);

}  // namespace mapf::geometry
