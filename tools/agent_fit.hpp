#pragma once
// Large agents on grids must fit where they rest: an agent whose footprint (its disc or
// shape, centred on its source or target cell) overlaps a blocked cell or leaves the map
// cannot be placed there at all. That is bad input, like a scene's start inside an
// obstacle, not a problem for a solver to prove infeasible.
#include <mapf/model/problem.hpp>

#include "cli.hpp"

namespace mapf::cli {

/// Throws InputError naming the file that gave the agents (and, for a MovingAI scenario or a
/// Continuous-CBS task file, the agent's line) when some agent's footprint does not fit at
/// its source or target. Only grids have blocked cells; roadmaps and scenes (checked when the
/// scene is read) pass.
void checkAgentsFitTheGrid(const Args& args, const Problem& problem);

}  // namespace mapf::cli
