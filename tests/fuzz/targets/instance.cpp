// io/instance: an instance file next to the fixture maps and roadmaps that the instances of
// tests/data and data/ name. A shape the reader accepts must also build as geometry's Shape
// (what the solvers and the validator do with Agent::shape).
#include <mapf/geometry/shape.hpp>
#include <mapf/io/instance.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

namespace {
void copyFixtures() {
  for (const char* f : {"small.map", "ompl_roadmap.graphml", "roadmap3d.graphml", "undirected.graphml"})
    copyFixture(std::string("tests/data/io/") + f, f);
  copyFixture("tests/data/io/small.map", "../io/small.map");  // tests/data/shapes/grid_pair.json
  copyFixture("tests/data/shapes/cross2d.graphml", "cross2d.graphml");
  copyFixture("tests/data/shapes/cross3d.graphml", "cross3d.graphml");
  copyFixture("tests/data/points/t_grid.map", "t_grid.map");
  copyFixture("data/maps/random-32-32-10.map", "maps/random-32-32-10.map");  // data/example.json
  copyFixture("data/maps/empty-8-8.map", "maps/empty-8-8.map");
}
}  // namespace

void instance(const std::string& data) {
  static const bool copied = (copyFixtures(), true);
  (void)copied;
  const std::string path = writeInput("input.json", data);
  readCleanly([&] {
    const Problem p = readInstance(path);
    for (const Agent& a : p.agents) {
      if (a.shape.empty()) continue;
      try {
        geometry::parseShapeSpec(a.shape);
      } catch (const std::exception& e) {
        throw ContractBreach("the instance's shape \"" + a.shape + "\" does not build: " + e.what());
      }
    }
  });
}

}  // namespace mapf::fuzz
