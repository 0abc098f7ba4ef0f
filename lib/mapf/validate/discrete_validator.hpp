#pragma once
// The independent validator for discrete plans (Stern et al. 2019). Its own simple code: it
// shares no conflict detection with any solver, so a solver and the validator are two
// implementations that must agree.
//
// Path checks (each failure is one `errors` entry): one path per agent; no empty path; every
// step a vertex of the graph; the path starts at the agent's source and ends at its target;
// each step waits or moves along an edge of the graph.
//
// Where agents are: agent i is at paths[i][t] for t < |paths[i]|. After its last step it stays
// at its last vertex up to the plan's horizon (longest path - 1) under stay-at-target, and is
// gone under disappear-at-target. Agents whose path is empty or names a non-vertex are left
// out of the conflict checks (their errors already make the plan invalid).
//
// Conflicts, only of the kinds in problem.rules.forbidden (already closed under dominance).
// A conflict is counted once per kind, per set of agents, per time step: two agents sharing a
// vertex for 3 steps are 3 vertex conflicts. Moves are from step t-1 to step t, reported at t.
// - vertex:    agents [i, j] (i < j) at the same vertex at t; k agents there give every pair.
// - edge:      agents [i, j] (i < j) making the same move u -> v (u != v).
// - following: agents [follower, leader]: the follower moved into the vertex the leader
//              occupied at t-1 (the leader may have moved on, waited, or be finished there
//              under stay-at-target; under disappear-at-target it still occupied the vertex
//              at its last step).
// - swapping:  agents [i, j] (i < j) exchanging their vertices along one edge.
// - cycle:     a rotation through k >= 3 distinct vertices, each agent moving into the vertex
//              the next one left; reported once per rotation (not once per member), agents
//              sorted. A swap is not a cycle. When several agents make the same move of a
//              rotation (possible only if vertex conflicts are allowed), each choice of one
//              agent per move is a simple cycle of its own and is reported.
// One situation can be several conflicts: a swap is also two following conflicts; each is
// reported when its kind is forbidden. Conflicts are sorted by (t, kind, agents).
//
// Costs, over the agents' paths as given: the cost of a path is the step from which the agent
// is at its target and never leaves it again (waiting at the target counts unless it never
// leaves again); a path that does not end at its target costs its last step. soc is the sum
// of costs, makespan their maximum, fuel the number of non-wait actions. The same rule holds
// under disappear-at-target.
//
// valid = no errors and no forbidden conflicts.
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>
#include <mapf/validate/report_format.hpp>  // validationReportJson / validationReportText

namespace mapf {

ValidationReport validateDiscretePlan(const Problem& problem, const DiscretePlan& plan);

}  // namespace mapf
