#include <mapf/io/task_problem.hpp>

#include <memory>

#include <mapf/io/graphml.hpp>

namespace mapf {

Problem loadRoadmapProblem(const std::string& roadmapPath, const std::string& tasksPath,
                           int numAgents) {
  auto graph = std::make_shared<const Graph>(readGraphMl(roadmapPath, EdgeWeights::Euclidean));
  Problem p = makeGraphProblem(graph, readCcbsAgents(tasksPath, *graph, numAgents, 0));
  p.mapName = fileBaseName(roadmapPath);
  p.scenName = fileBaseName(tasksPath);
  return p;
}

Problem loadCcbsProblem(const std::string& mapPath, const std::string& taskPath, int numAgents,
                        const CcbsConfig& config) {
  Problem p;
  if (isCcbsGridMap(mapPath)) {
    p = loadCcbsGridProblem(mapPath, taskPath, numAgents, config);
  } else {
    auto graph = std::make_shared<const Graph>(readGraphMl(mapPath, EdgeWeights::Euclidean));
    p = makeGraphProblem(graph, readCcbsAgents(taskPath, *graph, numAgents, config.agentSize));
  }
  p.mapName = fileBaseName(mapPath);
  p.scenName = fileBaseName(taskPath);
  return p;
}

}  // namespace mapf
