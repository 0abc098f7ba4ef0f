// Plans a fleet of shaped robots in a geometric scene: build a roadmap with OMPL, solve with
// CCBS (each robot with its exact shape), then check the plan against the other robots and
// against the obstacles.
//
//   fleet [SCENE.yaml]
//
// Default: the repository's data/scenes/warehouse.yaml. Exit status: 0 solved and valid,
// 1 not, 2 bad input.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <mapf/geometry/register.hpp>
#include <mapf/mapf.hpp>
#include <mapf/roadmaps/roadmaps.hpp>

int main(int argc, char** argv) {
  const std::string scenePath = argc > 1 ? argv[1] : MAPF_EXAMPLES_DATA "/scenes/warehouse.yaml";
  try {
    const mapf::roadmaps::Scene scene = mapf::roadmaps::readScene(scenePath);

    // One roadmap for every robot, valid for the largest one's bounding disc. Built to a
    // vertex count with a fixed seed, it is the same roadmap on every run.
    mapf::roadmaps::RoadmapOptions options;
    options.planner = mapf::roadmaps::RoadmapPlanner::Prm;
    options.vertices = 300;
    options.seed = 1;
    mapf::roadmaps::RoadmapBuild roadmap = mapf::roadmaps::buildRoadmap(scene, options);
    for (int agent : roadmap.unreachable)
      std::cerr << "agent " << agent << ": goal not reachable on the roadmap\n";
    const auto graph = std::make_shared<const mapf::Graph>(std::move(roadmap.graph));

    // Each robot's start and goal are roadmap vertices; its shape and speed are the scene's.
    const mapf::Problem problem = mapf::roadmaps::makeSceneProblem(scene, graph);

    // CCBS and the validator handle shapes once the geometry module is registered.
    mapf::geometry::registerShapedAgents();
    const mapf::SolveResult result = mapf::solve(problem, "ccbs", /*timeLimitSeconds=*/30);

    bool valid = false;
    double soc = 0;
    if (result.status == mapf::SolveStatus::Solved) {
      // Robots against robots with their exact shapes, then robots against the obstacles.
      const mapf::ValidationReport report = mapf::validate(problem, result.plan);
      const std::vector<std::string> contacts =
          mapf::roadmaps::checkObstacles(scene, *graph, result.plan);
      if (!report.valid) std::cerr << mapf::validationReportText(report, problem);
      for (const std::string& contact : contacts) std::cerr << contact << "\n";
      valid = report.valid && contacts.empty();
      soc = report.soc;
    } else {
      std::cerr << result.message << "\n";  // why not: timeout, refused rules, ...
    }
    std::cout << "status " << mapf::statusName(result.status) << " agents " << problem.numAgents()
              << " soc " << soc << " valid " << (valid ? "yes" : "no") << "\n";
    return result.status == mapf::SolveStatus::Solved && valid ? 0 : 1;
  } catch (const mapf::InputError& e) {  // "FILE:LINE: what is wrong"
    std::cerr << e.what() << "\n";
    return 2;
  }
}
