#pragma once
// The options every subcommand uses to name a problem and its rules:
//   --map/-m M --scen/-a S --agents/-k N [--neighborhood 4|8|16|32]   (MovingAI grid)
//   --instance FILE                                                   (mapf's JSON instance)
//   --forbid LIST --at-target stay|disappear --objective soc|makespan|fuel
//   --roadmap G.graphml --tasks T.xml                                 (roadmap + CCBS tasks)
//   --ccbs-map M.xml --ccbs-task T.xml [--ccbs-config C.xml]          (Continuous-CBS files)
//   --scene S [--roadmap R.graphml]                                   (geometric scene)
//   --radius R | --shape SPEC, --speed V                              (all agents)
// Command-line rules override the instance file's.
#include <memory>
#include <optional>
#include <string>

#include "cli.hpp"
#include <mapf/model/problem.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::cli {

/// Declares the problem options on `args`.
void declareProblemOptions(Args& args);
/// The time limit of a Continuous-CBS config given with --ccbs-config, if any.
std::optional<double> ccbsConfigTimeLimit(const Args& args);
/// What the problem of `--scene S` without `--roadmap` is on.
enum class SceneWithoutRoadmap {
  BuildOne,   ///< a roadmap built for the scene (sceneRoadmap): for solving
  Endpoints,  ///< only the agents' starts and goals (roadmaps::endpointGraph): for a plan
              ///< that brings its own positions (validate)
};
/// The help text block for the problem options (what --scene without --roadmap means).
std::string problemOptionsHelp(SceneWithoutRoadmap scene = SceneWithoutRoadmap::BuildOne);
/// Builds the problem; throws InputError for bad files and UsageError for bad options. With
/// --scene, the scene is also kept in `*keepScene` when that is given: it is read only once,
/// since it may come through a pipe.
Problem loadProblem(const Args& args, SceneWithoutRoadmap scene = SceneWithoutRoadmap::BuildOne,
                    std::optional<roadmaps::Scene>* keepScene = nullptr);
/// The roadmap for a scene: --roadmap, else one built with the default options (PRM,
/// 200 vertices, seed 1; a note on stderr).
std::shared_ptr<const Graph> sceneRoadmap(const Args& args, const roadmaps::Scene& scene);

}  // namespace mapf::cli
