#include <mapf/solvers/cbs_target_reasoning.hpp>

#include <memory>

namespace mapf {

ConflictPtr targetConflict(int finished, VertexId target, int other, int t) {
  auto c = std::make_shared<Conflict>();
  c->kind = ConflictKind::Vertex;
  c->target = true;
  c->t = t;
  c->agents = {finished, other};
  c->branches = {{Constraint::unfinished(finished, t)}, {Constraint::vertexFrom(other, target, t)}};
  return c;
}

}  // namespace mapf
