#include <mapf/io/free_space_vertices.hpp>

namespace mapf {

FreeSpaceVertices::FreeSpaceVertices(const Graph& given) : given_(given), lookup_(given) {}

VertexId FreeSpaceVertices::at(const Point& p) {
  if (const VertexId v = lookup_.find(p); v != kNoVertex) return v;
  const auto [it, isNew] = byPosition_.try_emplace({p.x, p.y, p.z}, given_.numVertices() + static_cast<VertexId>(added_.size()));
  if (isNew) added_.push_back(p);
  return it->second;
}

Graph FreeSpaceVertices::motionGraph(const Plan& plan) const {
  Graph g(given_.dimension());
  for (VertexId v = 0; v < given_.numVertices(); ++v) g.addVertex(given_.position(v));
  for (const Point& p : added_) g.addVertex(p);
  for (const TimedPath& path : plan.paths)
    for (size_t k = 1; k < path.size(); ++k) {
      const VertexId a = path[k - 1].v, b = path[k].v;
      if (a != b && g.valid(a) && g.valid(b)) g.addEdge(a, b);
    }
  return g;
}

}  // namespace mapf
