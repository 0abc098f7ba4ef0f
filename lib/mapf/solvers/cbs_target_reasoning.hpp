#pragma once
// Target reasoning (Li et al., AIJ 2021): a vertex conflict at agent a's target at time t,
// after a has finished there (its path ends by t), is split on a's path length instead of
// on the vertex: either a's cost exceeds t (a may not be at its target for good at t), or
// it does not, and then a occupies its target from t on, so agent b may not be there at any
// time >= t. Every plan satisfies one of the two branches, so the split keeps CBS complete
// and optimal; it applies under stay-at-target with vertex conflicts forbidden only.
#include <mapf/model/graph.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>

namespace mapf {

/// The target conflict of `finished` (at its target `target` for good since before t) and
/// `other`, which is at `target` at t.
ConflictPtr targetConflict(int finished, VertexId target, int other, int t);

}  // namespace mapf
