#pragma once
// Whether two agents' timed paths collide, by the project's continuous validator's rule
// (validate/continuous_validator.hpp): discs overlap deeper than its tolerance at some time.
// Its sub-tolerance contacts are not collisions: a path that leaves exactly at the end of an
// unsafe interval (SIPP's earliest departures) can touch another that deep, and the
// closed-form intervals (disc_motion.hpp) cannot see it, so a repair that counted them could
// never remove them. Agents with shapes and pairs of points: conflicts.hpp's firstConflict.
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

bool pathsCollide(const Problem& problem, const PairGeometry& geometry, int a, const TimedPath& pa,
                  int b, const TimedPath& pb);

}  // namespace mapf
