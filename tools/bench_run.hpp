#pragma once
// The benchmark protocol of Stern et al. 2019: for each scenario, solve its first 2
// agents, then 3, ..., and stop at the first instance not solved within the time limit
// (or at the largest agent count to try). Every instance runs in its own child process
// (bench_instance.hpp); up to `jobs` scenarios run at once, each one's agent counts in
// sequence.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_csv.hpp"
#include "bench_progress.hpp"
#include <mapf/model/grid.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/model/rules.hpp>

namespace mapf::bench {

struct ScenarioInput {
  std::string path;
  std::string name;           // file name, the CSV's scen column
  std::vector<Agent> agents;  // the first `limit` agents, already checked against the map
  bool limitIsMaxAgents = false;
};

struct BenchSetup {
  std::string mapPath;  // as given, the CSV's map column
  std::shared_ptr<const Grid> grid;
  std::vector<ScenarioInput> scenarios;  // in the order their rows are written
  std::string solver;
  std::vector<std::pair<std::string, std::string>> params;
  Rules rules;
  double timeLimit = 1;
  double grace = 1;  // extra seconds before an overrunning child is killed
  int jobs = 1;
  bool cpuClock = false;  // --clock cpu: the limit is on the child's CPU time
  bool validate = true;   // check every returned plan with the independent validator
};

/// The protocol's first agent count.
constexpr int kFirstAgentCount = 2;

/// The grace period for a time limit: 0.5 s plus 10 % of the limit.
double gracePeriod(double timeLimit);
/// Wall-clock seconds after which a child is killed: limit + grace; with the CPU clock
/// (where the kernel enforces the limit) 5 times that, for a solver that hangs asleep.
double wallKillAfter(const BenchSetup& setup);

/// Runs the protocol. `emit` receives each scenario's rows (ordered by agent count) in
/// scenario order, as soon as that scenario and all before it are done.
void runProtocol(const BenchSetup& setup,
                 const std::function<void(const std::vector<BenchRow>&)>& emit, Progress& progress);

}  // namespace mapf::bench
