#pragma once
// Rectangle reasoning (Li et al., AAAI 2019 / AIJ 2021, the start-goal version "R") for
// 4-neighbour grids with vertex conflicts forbidden: when two agents whose paths are
// Manhattan-optimal (no wait, no detour) meet at a vertex, every pair of their shortest paths
// through the rectangle between their starts and goals conflicts somewhere inside it. CBS
// then splits with barrier constraints instead of one vertex: agent X (entering across the
// rectangle's width) may not be on the rectangle's far column at the time a Manhattan move
// from its start would reach it, agent Y likewise on the far row.
//
// Why sound: a path of X at a barrier vertex at its Manhattan time from X's start is monotone
// from the start (each step advances); so it crosses the rectangle from its near column to
// its far column; Y's crosses it from its near row to its far row. Two such 4-connected
// lattice paths share a vertex, and as both agents reached the conflict vertex at the same
// Manhattan time, their Manhattan times agree on the whole rectangle: they are there at the
// same time, a vertex conflict. So no plan violates both barriers.
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>

namespace mapf {

/// The rectangle conflict of agents a and b (vertex conflict of their paths at time t), or
/// null when their paths are not Manhattan-optimal, the geometry does not form a rectangle,
/// or the current paths do not both violate the barriers.
ConflictPtr rectangleConflict(const Grid& grid, int a, const DiscretePath& pa, int b,
                              const DiscretePath& pb, int t);

/// The barrier split of a rectangle (start-goal or generalized) of agents a and b at time t:
/// one child gets barrierX (for the agent whose path is px), the other barrierY; null when
/// the current paths do not both violate their barrier (the split would not progress).
ConflictPtr barrierConflict(int a, int b, int t, const DiscretePath& px,
                            std::vector<Constraint> barrierX, const DiscretePath& py,
                            std::vector<Constraint> barrierY);

}  // namespace mapf
