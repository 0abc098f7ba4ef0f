#pragma once
// sipp-lns: anytime large neighbourhood search in continuous time (MAPF-LNS, Li et al. 2021;
// its repair of a colliding first plan after MAPF-LNS2, Li et al. 2022), on the pieces of
// sipp-pp (sipp_pp_search.hpp): continuous SIPP against the exact swept-volume reservations of
// the other agents, for discs of any radius and speed, point agents and shapes, 2D and 3D.
//
// 1. First plan: sipp-pp's priority orders (parameter order, then its restarts) for at most a
//    share of the time (parameter initial_share) or a number of orders (initial_orders).
// 2. Repair, when no order succeeded within that: MAPF-LNS2 in continuous time. The agents
//    the last order did not plan are planned against the reservations of those planned so
//    far, by SIPP or, when it finds no path, by soft SIPP (soft_sipp.hpp: the fewest
//    collisions with the reservations, then the earliest arrival): the plan has collisions.
//    Then, repeatedly, a neighbourhood from the collision graph (a random colliding agent's
//    connected component; a random walk in it when larger than `neighborhood`, random agents
//    added when smaller) is replanned in a random order the same way against all the others,
//    and kept when the number of colliding pairs (by the validator's rule, paths_collide.hpp)
//    does not grow, until none is left. A pair no plan can separate keeps it going until the
//    time limit (status timeout).
// 3. Improvement (lns_improvement.hpp) until the time limit (or parameter iterations): a neighbourhood of
//    `neighborhood` agents is removed and replanned by SIPP in a random order against the
//    reservations of all the others; the new paths are kept when the sum of costs drops,
//    otherwise the old ones are restored. It stops early when the sum of costs reaches the
//    sum of the single-agent shortest times (no plan costs less). Neighbourhoods (parameter neighborhood_kind):
//    agent: the agent with the largest delay over its single-agent shortest time (not
//    chosen since the last improvement) and agents whose paths visit the vertices of its
//    current or its shortest path; random: agents drawn at random; map: the agents whose
//    paths visit the vertices nearest (breadth first) to a random vertex; adaptive (default):
//    one of the three drawn by weights that follow each kind's recent improvements (ALNS).
// Every accepted plan is collision-free (each replanned agent avoids all the others'
// reservations, its rest at the target included), so the best plan is always the current
// one. Randomness from parameter seed: with a bound on iterations and time to spare, a
// seed gives one plan (when the first order fails, with a bound on initial_orders too).
// Status: solved when a plan was found (not proven optimal), timeout when none, infeasible
// only when proven (as sipp-pp). Rules as sipp-pp.
#include <mapf/solvers/solver.hpp>

namespace mapf {

/// Registers "sipp-lns".
void registerSippLns();

}  // namespace mapf
