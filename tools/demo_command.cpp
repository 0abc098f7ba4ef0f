// mapf demo: the main job end to end on a bundled scene (the warehouse of
// data/scenes/warehouse.yaml): build a roadmap, solve with CCBS, validate against the
// obstacles and the other agents, draw a picture and an animation. Each step runs the same
// code as its own subcommand, and the equivalent commands are printed.
#include <sys/stat.h>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <mapf/io/output_file.hpp>

#include "cli.hpp"
#include "commands.hpp"

namespace mapf::cli {

const char* demoSceneYaml() {
  return R"(# A warehouse: four shelf rows with aisles 1.2 wide, a pillar, a pallet at an angle and a
# triangular ramp. Three robots, one of them a box-shaped cart (planned with its exact shape).
dimension: 2
bounds: [[0, 12], [0, 8]]
obstacles:
  - {type: box, center: [6, 1.2], size: [7, 0.8]}
  - {type: box, center: [6, 3.2], size: [7, 0.8]}
  - {type: box, center: [6, 5.2], size: [7, 0.8]}
  - {type: box, center: [6, 7.2], size: [7, 0.8]}
  - {type: circle, center: [11, 6.4], radius: 0.35}
  - {type: box, center: [1.2, 6.8], size: [0.8, 0.5], yaw: 0.5}
  - {type: polygon, points: [[0.0, 0.0], [1.2, 0.0], [0.0, 1.0]]}
agents:
  - {start: [0.8, 2.2], goal: [11.2, 4.2], shape: {type: disc, radius: 0.25}, speed: 1.0}
  - {start: [11.2, 2.2], goal: [0.8, 4.2], shape: {type: box, size: [0.4, 0.3]}, speed: 1.0}
  - {start: [0.8, 4.2], goal: [11.2, 2.2], radius: 0.25, speed: 1.5}
)";
}

namespace {

std::string demoHelp() {
  return R"(usage: mapf demo [--out DIR] [--force]

Runs the bundled warehouse scene (data/scenes/warehouse.yaml) through the whole tool chain
and writes into DIR (default ./mapf-demo):
  scene.yaml       the scene
  roadmap.graphml  mapf roadmap build scene.yaml --planner prm --vertices 300 --seed 1
  plan.json        mapf solve --scene scene.yaml --roadmap roadmap.graphml --solver ccbs
  (validation)     mapf validate --scene scene.yaml --roadmap roadmap.graphml --plan plan.json
  picture.svg      mapf render --scene ... --roadmap ... --plan ...
  animation.svg    the same with --animate (open it in a web browser)
Existing files are not overwritten unless --force is given.
Exit status: 0 when every step succeeds, else the failing step's status.
)";
}

bool exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

// Runs one subcommand as if typed on the command line.
int step(int (*run)(int, char**, int), std::vector<std::string> words) {
  std::cout << "\n$ mapf";
  for (const std::string& w : words) std::cout << " " << w;
  std::cout << std::endl;
  words.insert(words.begin(), "mapf");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  return run(static_cast<int>(words.size()), argv.data(), 2);
}

}  // namespace

int runDemo(int argc, char** argv, int first) {
  Args args;
  args.option("--out");
  args.flag("--force");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << demoHelp();
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const std::string dir = args.getOr("--out", "mapf-demo");
  const std::string scene = dir + "/scene.yaml", roadmap = dir + "/roadmap.graphml",
                    plan = dir + "/plan.json", picture = dir + "/picture.svg",
                    animation = dir + "/animation.svg";
  if (!args.has("--force"))
    for (const std::string& f : {scene, roadmap, plan, picture, animation})
      if (exists(f)) throw UsageError(f + " already exists; use another --out DIR or --force");
  if (!exists(dir) && mkdir(dir.c_str(), 0777) != 0) throw UsageError("cannot create directory " + dir);
  writeOutputFile(scene, demoSceneYaml());
  std::cout << "scene written to " << scene << std::endl;
  if (int rc = step(runRoadmap, {"roadmap", "build", scene, "--planner", "prm", "--vertices", "300",
                                 "--seed", "1", "-o", roadmap}))
    return rc;
  if (int rc = step(runSolve, {"solve", "--scene", scene, "--roadmap", roadmap, "--solver", "ccbs",
                               "--time-limit", "30", "--plan", plan}))
    return rc;
  if (int rc = step(runValidate, {"validate", "--scene", scene, "--roadmap", roadmap, "--plan", plan}))
    return rc;
  if (int rc = step(runRender, {"render", "--scene", scene, "--roadmap", roadmap, "--plan", plan,
                                "-o", picture}))
    return rc;
  if (int rc = step(runRender, {"render", "--scene", scene, "--roadmap", roadmap, "--plan", plan,
                                "--animate", "-o", animation}))
    return rc;
  std::cout << "\ndemo done: open " << animation << " in a web browser" << std::endl;
  return 0;
}

}  // namespace mapf::cli
