#pragma once
// Large agents in the discrete grid solvers (CBS and prioritized planning), after
// multi-constraint CBS (Li et al., AAAI 2019, "Multi-Agent Path Finding for Large Agents").
//
// Model (see search/footprint_geometry.hpp): on a 4-neighbour grid every action -- a wait or
// a move to a neighbouring cell -- takes one time step, during which the agent's reference
// point moves at constant speed 1 along the straight segment between the two cell centres;
// read with times 0, 1, 2, ... the plan is exactly the continuous plan `mapf validate`
// checks. Two agents conflict in step [t, t + 1] when their exact shapes overlap at some
// moment while they execute their two actions (touching is not a conflict); under
// stay-at-target an agent rests at its target for ever after its path ends. Each agent uses
// only the vertices and moves at which its shape, resting or swept, overlaps no blocked or
// outside cell.
//
// Why only 4-neighbour grids at speed 1: the validator requires a move to last its length
// divided by the agent's speed, so a diagonal (or 16/32-neighbour) move cannot take one unit
// step; those problems are refused (CCBS plans them with moves timed by their length).
// Disappear-at-target is refused too (a large agent vanishing from its target is not a
// physical model), and so is a non-default --forbid list: the shapes' collisions are the
// conflict rule.
//
// CBS branching on a conflict of agents a and b: when their resting shapes overlap at time t
// (each child forbids one agent its vertex at t: every plan with both there collides), else
// each child forbids one agent its action in step [t-1, t] (an edge constraint, or a wait
// constraint u -> u). Every conflict-free plan satisfies one of the children, so CBS stays
// optimal. Multi-constraint branching (Li et al. 2019, on by default) forbids more per child:
// sets Sa of a's actions (vertices, for the resting form) and Sb of b's in that step such
// that every member of Sa collides with every member of Sb; a conflict-free plan cannot use a
// member of each, so it satisfies "a avoids Sa" or "b avoids Sb", and CBS stays optimal
// while each child prunes more. The sets are grown greedily from the conflicting pair.
//
// Target reasoning (Li et al., AIJ 2021, for large agents; on by default): when b's shape
// rests overlapping a's at time t and a has already finished at its target g, one child
// requires a's cost to exceed t (a is not at g for good at t), the other forbids b, from t on
// for ever, every vertex at which its resting shape overlaps a's at g (a then rests there for
// ever). Every plan satisfies one of the two. It saves the long chains of one-step
// constraints that delay b past a resting agent.
#include <string>
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/search/footprint_table.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>

namespace mapf {

/// Why `solver` cannot plan `problem`'s large agents ("" when it can): not a 4-neighbour
/// grid, a speed other than 1, disappear-at-target, or a non-default forbidden set.
std::string largeAgentsUnsupported(const Problem& problem, const std::string& solver);

/// The message of a solver that does not plan large agents at all (icbs, cbsh, icts,
/// joint-astar), or "" when no agent is large.
std::string refuseLargeAgents(const Problem& problem, const std::string& solver);

/// The footprint table of a grid problem's agents; throws std::invalid_argument when the
/// geometry cannot be built (a shape without the geometry module, a 3D shape). Stops early
/// (an incomplete table, not to be used) when `deadline` expires.
std::unique_ptr<FootprintTable> makeFootprintTable(const Problem& problem,
                                                   const Deadline& deadline = Deadline::never());

/// Per agent: steps from every vertex to its target in its footprint's usable subgraph
/// (fewer tables when `deadline` expires first).
std::vector<std::vector<int>> footprintDistances(const Problem& problem,
                                                 const FootprintTable& table,
                                                 const Deadline& deadline = Deadline::never());

/// Why no plan exists, evident without search, or "": a source or target the agent's shape
/// cannot rest at, a target unreachable in the usable subgraph, two sources whose shapes
/// overlap, or (stay-at-target) two targets whose shapes overlap.
std::string largeAgentsInfeasible(const Problem& problem, const FootprintTable& table,
                                  const std::vector<std::vector<int>>& distances);

/// The earliest conflict of agents a and b (stay-at-target), with its two branches, or null.
/// With `multiConstraint`, each branch forbids a set of actions (multi-constraint CBS): see
/// the top of this file.
/// With `targetReasoning`, a resting overlap with an agent that has finished at its target
/// is split on that agent's cost instead (see the top of this file).
ConflictPtr largeAgentConflict(const FootprintTable& table, int a, const DiscretePath& pa, int b,
                               const DiscretePath& pb, bool multiConstraint, bool targetReasoning);

/// Whether every path of `mdd` (the agent's cheapest paths under its constraints, on its
/// usable subgraph `g`) breaks some constraint of `branch` (all on that agent), so that the
/// child raises its cost: the classification of ICBS (Boyarski et al. 2015) for the branches
/// of largeAgentConflict. A sufficient test: it may say false for a forced branch.
bool largeBranchForced(const StepGraph& g, const Mdd& mdd, const std::vector<Constraint>& branch);

/// Adds to `table` what an agent of footprint `fk`, planned after agent `j` (footprint fj)
/// on `path`, may not do: every action that collides with j's action in the same step, every
/// vertex at which it would overlap j resting, and, after j's path ends, everything that
/// collides with j resting at its target for ever.
void reserveLargeAgentPath(const FootprintTable& footprints, int fk, int fj,
                           const DiscretePath& path, ConstraintTable& table);

}  // namespace mapf
