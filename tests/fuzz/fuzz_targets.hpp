#pragma once
// The fuzz targets: one per reader of the project (tests/fuzz/README.md). Each takes one
// input, hands it to its reader(s) as the tool would, and throws ContractBreach
// (fuzz_support.hpp) when a reader breaks the bad-input contract. fuzz_main.cpp makes each
// a libFuzzer executable; tests/test_fuzz_regressions.cpp replays the reproducers in
// tests/fuzz/regressions/<name>/ through the same functions in the normal test suite.
#include <string>

namespace mapf::fuzz {

void movingAiMap(const std::string& data);   // io/movingai: .map, and its grid graph
void movingAiScen(const std::string& data);  // io/movingai: .scen, and its agents on a grid
void instance(const std::string& data);      // io/instance: instance JSON
void planJson(const std::string& data);      // io/plan_io: JSON plans, on several problems
void planText(const std::string& data);      // io/plan_io: LaCAM / pypibt text plans
void graphMl(const std::string& data);       // io/graphml: roadmaps
void ccbsMap(const std::string& data);       // io/ccbs_xml: Continuous-CBS grid maps
void ccbsTask(const std::string& data);      // io/ccbs_xml: task files, agents on grid and roadmap
void ccbsConfig(const std::string& data);    // io/ccbs_xml: config files
void ccbsLog(const std::string& data);       // io/ccbs_xml: logs, on a grid and a roadmap problem
void scene(const std::string& data);         // roadmaps/scene: scene YAML
void objMesh(const std::string& data);       // roadmaps/scene: .obj mesh of a scene obstacle
void shapeSpec(const std::string& data);     // io/shape_spec: compact and JSON shape descriptions
void benchCsv(const std::string& data);      // tools/bench_csv: `mapf bench` result CSV

struct Target {
  const char* name;  ///< the executable is fuzz_<name>; seeds/<name>/, regressions/<name>/
  void (*run)(const std::string& data);
};

inline constexpr Target kTargets[] = {
    {"movingai_map", movingAiMap}, {"movingai_scen", movingAiScen}, {"instance", instance},
    {"plan_json", planJson},       {"plan_text", planText},         {"graphml", graphMl},
    {"ccbs_map", ccbsMap},         {"ccbs_task", ccbsTask},         {"ccbs_config", ccbsConfig},
    {"ccbs_log", ccbsLog},         {"scene", scene},                {"obj", objMesh},
    {"shape_spec", shapeSpec},     {"bench_csv", benchCsv},
};

/// The target of that name, or nullptr.
inline const Target* findTarget(const std::string& name) {
  for (const Target& t : kTargets)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace mapf::fuzz
