#pragma once
// Problems whose agents come from Continuous-CBS task files (start_id / goal_id):
// on a GraphML roadmap (`mapf solve --roadmap G --tasks T`), or on Continuous-CBS's own map,
// grid or roadmap (`--ccbs-map M --ccbs-task T [--ccbs-config C]`).
#include <string>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

/// Point agents (radius 0) from the first `numAgents` tasks (all when < 0) on a roadmap whose
/// edges weigh their Euclidean length. Problem::mapName / scenName are the files' names.
/// Throws InputError (file:line) for bad files.
Problem loadRoadmapProblem(const std::string& roadmapPath, const std::string& tasksPath,
                           int numAgents = -1);

/// Continuous-CBS's files as Continuous-CBS reads them: a grid map.xml (its connectedness
/// gives the neighbourhood) or a GraphML roadmap (Euclidean edge lengths), agents of the
/// config's agent_size. Throws InputError (file:line) for bad files.
Problem loadCcbsProblem(const std::string& mapPath, const std::string& taskPath, int numAgents = -1,
                        const CcbsConfig& config = {});

}  // namespace mapf
