#pragma once
// CBSH's dependency test (Li et al. 2019, DG): two agents are dependent when no pair of their
// cheapest paths (paths of their MDDs) is free of conflicts, found by a breadth-first search
// over the joint MDD. Only conflict kinds the rules forbid are counted, and MDD edges are not
// checked against edge constraints: both can only make the pair look independent, which keeps
// the heuristic admissible. A joint level larger than `maxLevel` pairs also gives up with
// "independent".
#include <mapf/model/rules.hpp>
#include <mapf/search/mdd.hpp>
#include <mapf/search/step_graph.hpp>

namespace mapf {

bool mddsDependent(const StepGraph& g, const Mdd& a, const Mdd& b, const Rules& rules,
                   size_t maxLevel = 20000);

}  // namespace mapf
