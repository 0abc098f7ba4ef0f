// roadmaps/scene: a scene YAML (from text, mesh files resolved next to the input, where
// data/scenes/pillar.obj is), and an .obj file as the mesh obstacle of a fixed 3D scene (its
// vertices read, then their convex hull built).
#include <mapf/roadmaps/scene.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

void scene(const std::string& data) {
  static const bool copied = (copyFixture("data/scenes/pillar.obj", "pillar.obj"), true);
  (void)copied;
  readCleanly([&] { roadmaps::parseScene(data, inputDir() + "/input.yaml", inputDir()); });
}

void objMesh(const std::string& data) {
  static const std::string kScene =
      "dimension: 3\n"
      "bounds: [[-10, 10], [-10, 10], [-10, 10]]\n"
      "obstacles:\n"
      "  - {type: mesh, file: input.obj}\n"
      "agents:\n"
      "  - {start: [-9, -9, -9], goal: [9, 9, 9], radius: 0.5}\n";
  writeInput("input.obj", data);
  readCleanly([&] { roadmaps::parseScene(kScene, inputDir() + "/scene.yaml", inputDir()); });
}

}  // namespace mapf::fuzz
