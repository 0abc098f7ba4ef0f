#include <mapf/geometry/conflict_table.hpp>

#include <fcl/fcl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <mapf/geometry/conflict_kinds.hpp>

namespace mapf::geometry {

namespace {

constexpr char kMagic[8] = {'M', 'A', 'P', 'F', 'C', 'T', '0', '1'};

// FNV-1a, 64 bit.
struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void value(const T& v) { bytes(&v, sizeof v); }
  void text(const std::string& s) {
    value(s.size());
    bytes(s.data(), s.size());
  }
};

std::vector<std::array<VertexId, 2>> undirectedEdges(const Graph& g) {
  std::vector<std::array<VertexId, 2>> edges;
  for (VertexId u = 0; u < g.numVertices(); ++u)
    for (const Edge& e : g.neighbors(u)) edges.push_back({std::min(u, e.to), std::max(u, e.to)});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<Shape> distinctShapes(const std::vector<Shape>& shapes) {
  std::vector<Shape> out;
  for (const Shape& s : shapes)
    if (std::none_of(out.begin(), out.end(), [&](const Shape& o) { return o == s; }))
      out.push_back(s);
  std::sort(out.begin(), out.end(),
            [](const Shape& a, const Shape& b) { return a.describe() < b.describe(); });
  return out;
}

// The narrow phase, called by FCL's broad phase for every pair of overlapping boxes.
struct NarrowPhase {
  const std::vector<std::array<Point, 2>>* segments;
  const std::vector<ShapePair>* pairs;
  const Deadline* deadline;
  std::vector<std::array<ElementId, 2>> found;
  std::int64_t tested = 0;
  bool expired = false;

  bool conflict(ElementId a, ElementId b) const {
    const auto& sa = (*segments)[a];
    const auto& sb = (*segments)[b];
    for (const ShapePair& p : *pairs)
      if (sweptVolumesIntersect(p, sa[0], sa[1], sb[0], sb[1])) return true;
    return false;
  }
  bool test(ElementId a, ElementId b) {  // returns true to stop
    if ((tested++ & 1023) == 0 && deadline->expired()) return expired = true;
    if (conflict(a, b)) found.push_back({a, b});
    return false;
  }
};

bool broadPhaseCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* narrow = static_cast<NarrowPhase*>(data);
  const auto a = static_cast<ElementId>(reinterpret_cast<std::intptr_t>(o1->getUserData()));
  const auto b = static_cast<ElementId>(reinterpret_cast<std::intptr_t>(o2->getUserData()));
  return narrow->test(a, b);
}

}  // namespace

std::string defaultConflictCacheDir() {
  if (const char* d = std::getenv("MAPF_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/mapf";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/mapf";
  return "";
}

std::uint64_t conflictTableKey(const Graph& graph, const std::vector<Shape>& shapes,
                               double overlapTolerance) {
  Hasher h;
  h.text("mapf conflict table 1");
  h.value(graph.dimension());
  h.value(graph.numVertices());
  for (VertexId v = 0; v < graph.numVertices(); ++v) {
    const Point& p = graph.position(v);
    h.value(p.x), h.value(p.y), h.value(p.z);
  }
  for (const auto& e : undirectedEdges(graph)) h.value(e);
  for (const Shape& s : distinctShapes(shapes)) h.text(s.describe());
  h.value(overlapTolerance);
  return h.h;
}

void ConflictTable::indexGraph(const Graph& graph) {
  numVertices_ = graph.numVertices();
  edges_ = undirectedEdges(graph);
}

std::optional<ElementId> ConflictTable::edgeElement(VertexId u, VertexId v) const {
  const std::array<VertexId, 2> key{std::min(u, v), std::max(u, v)};
  const auto it = std::lower_bound(edges_.begin(), edges_.end(), key);
  if (it == edges_.end() || *it != key) return std::nullopt;
  return numVertices_ + static_cast<ElementId>(it - edges_.begin());
}

std::array<VertexId, 2> ConflictTable::endpoints(ElementId e) const {
  if (isVertex(e)) return {e, e};
  return edges_[e - numVertices_];
}

bool ConflictTable::canConflict(ElementId a, ElementId b) const {
  const auto begin = partners_.begin() + offsets_[a], end = partners_.begin() + offsets_[a + 1];
  return std::binary_search(begin, end, b);
}

std::vector<ElementId> ConflictTable::conflicting(ElementId e) const {
  return std::vector<ElementId>(partners_.begin() + offsets_[e], partners_.begin() + offsets_[e + 1]);
}

std::int64_t ConflictTable::numPairs() const {
  std::int64_t self = 0;
  for (ElementId e = 0; e < numElements(); ++e) self += canConflict(e, e) ? 1 : 0;
  return (static_cast<std::int64_t>(partners_.size()) - self) / 2 + self;
}

std::optional<ConflictTable> ConflictTable::build(const Graph& graph,
                                                  const std::vector<Shape>& shapes,
                                                  const Deadline& deadline,
                                                  double overlapTolerance) {
  if (shapes.empty()) throw std::invalid_argument("a conflict table needs at least one shape");
  const std::vector<Shape> distinct = distinctShapes(shapes);
  const int dim = graph.dimension() == 3 ? 3 : 2;
  std::vector<ShapePair> pairs;
  Vec3 shapeLo = distinct[0].aabbMin(), shapeHi = distinct[0].aabbMax();
  for (const Shape& a : distinct) {
    if (a.dimension() != dim)
      throw std::invalid_argument("shape " + a.describe() + " does not fit a graph of dimension " +
                                  std::to_string(dim));
    shapeLo = shapeLo.cwiseMin(a.aabbMin());
    shapeHi = shapeHi.cwiseMax(a.aabbMax());
    for (const Shape& b : distinct) pairs.emplace_back(a, b, overlapTolerance);
  }

  ConflictTable table;
  table.indexGraph(graph);
  table.key_ = conflictTableKey(graph, shapes, overlapTolerance);
  const int n = table.numElements();
  std::vector<std::array<Point, 2>> segments(n);
  for (ElementId e = 0; e < n; ++e) {
    const auto ends = table.endpoints(e);
    segments[e] = {graph.position(ends[0]), graph.position(ends[1])};
  }

  // Broad phase: one box per element around its swept volume (2D boxes get height 1).
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<fcl::CollisionObjectd*> raw;
  objects.reserve(n);
  for (ElementId e = 0; e < n; ++e) {
    const Vec3 p = toVec(segments[e][0]), q = toVec(segments[e][1]);
    const Vec3 lo = p.cwiseMin(q) + shapeLo, hi = p.cwiseMax(q) + shapeHi;
    Vec3 extent = hi - lo;
    if (dim == 2) extent.z() = 1;
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = (lo + hi) / 2;
    objects.push_back(std::make_unique<fcl::CollisionObjectd>(
        std::make_shared<fcl::Boxd>(extent), pose));
    objects.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(e)));
    raw.push_back(objects.back().get());
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(raw);
  manager.setup();

  NarrowPhase narrow{&segments, &pairs, &deadline, {}, 0, false};
  for (ElementId e = 0; e < n && !narrow.expired; ++e) narrow.test(e, e);  // FCL skips self pairs
  if (!narrow.expired) manager.collide(&narrow, broadPhaseCallback);
  if (narrow.expired) return std::nullopt;

  // Compressed rows, both directions.
  std::vector<std::int64_t> count(n + 1, 0);
  for (const auto& [a, b] : narrow.found) {
    ++count[a + 1];
    if (a != b) ++count[b + 1];
  }
  for (int i = 0; i < n; ++i) count[i + 1] += count[i];
  table.offsets_ = count;
  table.partners_.resize(count[n]);
  std::vector<std::int64_t> next(count.begin(), count.end() - 1);
  for (const auto& [a, b] : narrow.found) {
    table.partners_[next[a]++] = b;
    if (a != b) table.partners_[next[b]++] = a;
  }
  for (ElementId e = 0; e < n; ++e)
    std::sort(table.partners_.begin() + table.offsets_[e], table.partners_.begin() + table.offsets_[e + 1]);
  return table;
}

// File layout: magic, key, numVertices, numEdges, numPartners, offsets, partners (native
// byte order; the key guards against a file of another graph, shape set or format).
bool ConflictTable::save(const std::string& path) const {
  const std::string tmp = path + ".tmp" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return false;
    const std::int64_t header[3] = {numVertices_, numEdges(), static_cast<std::int64_t>(partners_.size())};
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&key_), sizeof key_);
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    out.write(reinterpret_cast<const char*>(offsets_.data()), offsets_.size() * sizeof(std::int64_t));
    out.write(reinterpret_cast<const char*>(partners_.data()), partners_.size() * sizeof(ElementId));
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

bool ConflictTable::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char magic[sizeof kMagic];
  std::uint64_t key = 0;
  std::int64_t header[3];
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&key), sizeof key);
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0 || key != key_ ||
      header[0] != numVertices_ || header[1] != numEdges() || header[2] < 0)
    return false;
  // The file must hold what its header counts, before that much is allocated (a damaged
  // count asked for terabytes).
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::uintmax_t fixed = sizeof magic + sizeof key + sizeof header +
                               (static_cast<std::uintmax_t>(numElements()) + 1) * sizeof(std::int64_t);
  if (ec || size < fixed || static_cast<std::uintmax_t>(header[2]) != (size - fixed) / sizeof(ElementId))
    return false;
  std::vector<std::int64_t> offsets(numElements() + 1);
  std::vector<ElementId> partners(header[2]);
  in.read(reinterpret_cast<char*>(offsets.data()), offsets.size() * sizeof(std::int64_t));
  in.read(reinterpret_cast<char*>(partners.data()), partners.size() * sizeof(ElementId));
  if (!in || offsets.front() != 0 || offsets.back() != header[2]) return false;
  for (size_t i = 0; i + 1 < offsets.size(); ++i)
    if (offsets[i] > offsets[i + 1]) return false;
  for (ElementId p : partners)
    if (p < 0 || p >= numElements()) return false;
  offsets_ = std::move(offsets);
  partners_ = std::move(partners);
  return true;
}

std::optional<ConflictTable> ConflictTable::loadOrBuild(const Graph& graph,
                                                        const std::vector<Shape>& shapes,
                                                        const ConflictTableOptions& options,
                                                        const Deadline& deadline) {
  const std::string dir = options.cacheDir.empty() ? defaultConflictCacheDir() : options.cacheDir;
  std::string path;
  if (options.useCache && !dir.empty()) {
    char name[64];
    std::snprintf(name, sizeof name, "conflict-table-%016llx.bin",
                  static_cast<unsigned long long>(conflictTableKey(graph, shapes, options.overlapTolerance)));
    path = dir + "/" + name;
    ConflictTable cached;
    cached.indexGraph(graph);
    cached.key_ = conflictTableKey(graph, shapes, options.overlapTolerance);
    if (cached.load(path)) {
      cached.loadedFromCache_ = true;
      cached.cacheFile_ = path;
      return cached;
    }
  }
  auto table = build(graph, shapes, deadline, options.overlapTolerance);
  if (table && !path.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!ec && table->save(path)) table->cacheFile_ = path;
  }
  return table;
}

}  // namespace mapf::geometry
