// mapf: one binary, one subcommand per job. Bad input of any kind ends here as one line on
// stderr ("FILE:LINE: what is wrong" or "mapf CMD: what is wrong") and exit code 2.
#include <exception>
#include <iostream>
#include <string>

#include "bench.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "process_exit.hpp"
#include <mapf/io/text_util.hpp>
#include <mapf/util/input_error.hpp>
#ifdef MAPF_HAVE_GEOMETRY
#include <mapf/geometry/register.hpp>
#endif

namespace {

const char* kUsage = R"(mapf - multi-agent path finding (Stern et al. 2019 model) on grids and roadmaps

usage: mapf COMMAND [options]     (mapf COMMAND --help for each command's options)

commands:
  solve      solve a problem (MovingAI map + scen, or an instance file) and write a plan
  validate   check a plan with the independent validator; print conflicts and costs
  bench      run the benchmark protocol of Stern et al. 2019 over scenarios; CSV + table
  roadmap    roadmap build SCENE: an OMPL probabilistic roadmap for a geometric scene
  render     an SVG picture (optionally animated) of a map or scene, roadmap and plan
  demo       a bundled scene end to end: roadmap, ccbs plan, validation, pictures
  help       this text
)";

int dispatch(const std::string& cmd, int argc, char** argv) {
  using namespace mapf::cli;
  if (cmd == "solve") return runSolve(argc, argv, 2);
  if (cmd == "validate") return runValidate(argc, argv, 2);
  if (cmd == "bench") return runBench(argc, argv, 2);
  if (cmd == "roadmap") return runRoadmap(argc, argv, 2);
  if (cmd == "render") return runRender(argc, argv, 2);
  if (cmd == "demo") return runDemo(argc, argv, 2);
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "mapf: unknown command '" << mapf::oneLine(cmd) << "' (try mapf help)\n";
  return 2;
}

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string cmd = argv[1];
#ifdef MAPF_HAVE_GEOMETRY
  mapf::geometry::registerShapedAgents();  // CCBS, CBS, PP and the validator with shaped agents
#endif
  try {
    return dispatch(cmd, argc, argv);
  } catch (const mapf::InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::exception& e) {  // UsageError and the rest: the input they echo escaped
    std::cerr << "mapf " << mapf::oneLine(cmd) << ": " << mapf::oneLine(e.what()) << "\n";
  }
  return 2;
}

}  // namespace

// The output is written when run() returns: the process ends without freeing what the
// command built (tools/process_exit.hpp).
int main(int argc, char** argv) { mapf::cli::exitWithoutCleanup(run(argc, argv)); }
