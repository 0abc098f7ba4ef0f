#pragma once
// Generalized rectangle reasoning (after Li et al., ICAPS 2020 / AIJ 2021, "GR") for
// 4-neighbour grids with vertex conflicts forbidden. The start-goal version
// (cbs_rectangle_reasoning.hpp) needs both whole paths Manhattan-optimal with the starts on
// the rectangle's near sides. Here the rectangle R is spanned by the monotone pieces of the
// two paths around the conflict (entry and exit anywhere, the rest of each path free: a
// detour before, a corridor, a goal elsewhere), and it is accepted only when the split is
// proved valid by the agents' distance-from-start tables d_X, d_Y (BFS on the empty map):
//
//  (A) on every free cell p of R, d_X(p) = d_Y(p) = k + u(p) + w(p) for one constant k
//      (u, w: the coordinates growing in the agents' travel directions);
//  (B) a free cell q outside R next to a cell p of R with d_X(q) = d_X(p) - 1 lies across
//      R's near column (u(q) = u_near - 1); X's start, if in R, lies on the near column;
//      likewise for Y with the near row;
//  barriers: X may not be on R's far column, Y not on R's far row, at time k + u + w.
//
// Why no pair of paths violating both barriers is conflict-free: let X be at far-column cell
// c at time T(c) = d_X(c). Then X's path up to c is a shortest path from its start, so at
// every earlier time s it is at a cell q with d_X(q) = s. Traced back from c inside R, each
// step lowers d_X by one, so by (A) it lowers u or w by one and the trace stays monotone; by
// (B) it leaves R (or starts) only at the near column. So X's path holds, inside R, a
// 4-connected piece from the near column to the far column, at time k + u + w on each cell.
// Y's holds one from the near row to the far row, at the same times. In a rectangle such a
// left-right and a bottom-up path share a cell (the hex lemma), where both agents are at the
// same time: a vertex conflict. The argument uses no constraint and no cost of the node, so
// it holds for every path of every descendant.
//
// Only distances decide soundness; the MDDs of the paths are not needed (a barrier timed on
// an MDD's levels alone is not a valid split for paths of another cost).
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>

namespace mapf {

/// The generalized rectangle conflict of agents a and b, whose paths meet at a vertex at time
/// t, given their distance-from-start tables; null when no rectangle passes (A) and (B) or
/// the current paths do not both violate its barriers.
ConflictPtr generalizedRectangleConflict(const Grid& grid, int a, const DiscretePath& pa,
                                         const std::vector<int>& fromStartA, int b,
                                         const DiscretePath& pb,
                                         const std::vector<int>& fromStartB, int t);

}  // namespace mapf
