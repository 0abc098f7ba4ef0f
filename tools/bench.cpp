#include "bench.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>

#include "bench_csv.hpp"
#include "bench_run.hpp"
#include "bench_scenarios.hpp"
#include "bench_table.hpp"
#include "cli.hpp"
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/output_file.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/solvers/solver.hpp>
#include <mapf/util/input_error.hpp>

namespace {

using namespace mapf;
using namespace mapf::bench;

const char* kBenchHelp =
    R"(usage: mapf bench --map M (--scen S1 [S2 ...] | --scen-dir D) --solver X --time-limit SEC
                  [--max-agents N] [--jobs J] [--shard I/N] [--out FILE] [--force]
                  [--clock cpu|wall] [--no-validate]
                  [--param k=v ...] [--neighborhood 4|8|16|32] [--forbid LIST]
                  [--at-target stay|disappear] [--objective soc|makespan|fuel]
       mapf bench merge A.csv B.csv ... [--out FILE] [--force] [--map-dir D ...]

The benchmark protocol of Stern et al. 2019: for each scenario, solve its first 2 agents,
then its first 3, ..., and stop at the first instance not solved within the time limit
(timeout, infeasible or error), at --max-agents, or at the scenario's number of agents.

Each instance runs in its own child process: a crash loses only that instance (status
error), a solver that overruns its time limit is stopped (status timeout), and the child's
peak resident memory is recorded. A solver that returns a plan after the time limit counts
as timeout. Every returned plan is checked by the independent validator (as in mapf
validate): a plan it rejects, or costs that differ from the validator's, make the instance
an error; the CSV's costs are the validator's.

Options:
  -m, --map M            the MovingAI .map file
      --scen S1 [S2 ...] scenario files; the paths after --scen up to the next option (and
                         any repeated --scen) are all taken
      --scen-dir D       every .scen in D whose name is the map's name followed by '-' or
                         '.', e.g. random-32-32-10-random-1.scen for random-32-32-10.map
  -s, --solver X         a registered solver (see the list below)
  -t, --time-limit SEC   time limit per instance, in seconds (required)
      --clock C          cpu (default): the time limit and runtime_s are the child's CPU
                         time (user + system), as CBSH2-RTC measures it with clock();
                         results then barely depend on other load on the machine.
                         The kernel stops a child 0.5 s + 10% of the limit past it
                         (rounded up to a whole CPU second), and one that sleeps is killed
                         after 5 times the limit + 0.5 s + 10%.
                         wall: wall-clock time; a child still running 0.5 s + 10% of the
                         limit past it is killed
      --max-agents N     try at most N agents per scenario (N >= 2)
  -j, --jobs J           solve J scenarios in parallel (J child processes); default 1
      --shard I/N        take only the scenarios at positions I-1, I-1+N, I-1+2N, ... of the
                         naturally sorted list (-random-2 before -random-10); I is 1-based
  -o, --out FILE         the CSV file; default results.csv (results-shardIofN.csv with
                         --shard) in the current directory. The summary table is written
                         beside it (FILE with .md instead of .csv).
      --force            overwrite FILE and its .md; without it an existing file is an error
      --no-validate      trust the solver: skip the validator (costs are the solver's)
      --param k=v        set a solver parameter (repeatable)
      --neighborhood K   grid neighbourhood 4, 8, 16 or 32 (default 4)
      --forbid LIST      forbidden conflicts, comma-separated from vertex, edge, following,
                         cycle, swapping (default vertex,edge,swapping)
      --at-target A      stay (default) or disappear
      --objective O      soc (default), makespan or fuel
  -h, --help             this text

Output: one CSV row per attempted instance, rows ordered by scenario then agents:
  map,scen,agents,solver,status,soc,makespan,runtime_s,expanded,peak_memory_mb
map is the .map path as given, scen the scenario's file name, status one of solved,
timeout, infeasible, error; soc and makespan are empty unless solved; runtime_s is the
time of the solver's solve call (wall-clock or CPU, see --clock); peak_memory_mb is the
child's peak resident set (ru_maxrss / 1024), including the few MB the benchmark process
itself holds.

At the end a Markdown table like Table 1 of the paper is printed and written beside the
CSV: per map, its size (WxH), problems (scenarios attempted), solved (instances solved),
min and max (over the scenarios, the largest agent count solved in a scenario; 0 when not
even 2 agents were solved). Progress goes to stderr: a bar on a terminal, and one line per
finished scenario.

merge: reads the CSV files of a sharded sweep (checking their header and every row; a
malformed or duplicated row is an error naming FILE:LINE), sorts the rows (map, scenario in
natural order, agents, solver) and prints the table one run over all scenarios would print.
With --out it also writes the merged CSV and its .md. The map size comes from the map
path in the CSV, or from a file of that name in a --map-dir; "?" when neither is readable.

Exit status: 0 when the run completed, 2 on bad usage or bad input (FILE:LINE: message).
)";

bool fileExists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

/// The table's file beside a CSV: results.csv -> results.md.
std::string tablePathFor(const std::string& csvPath) {
  const std::string ext = ".csv";
  if (csvPath.size() > ext.size() &&
      csvPath.compare(csvPath.size() - ext.size(), ext.size(), ext) == 0)
    return csvPath.substr(0, csvPath.size() - ext.size()) + ".md";
  return csvPath + ".md";
}

/// Refuses to overwrite unless forced (UsageError, exit 2).
void checkWritable(const std::string& csv, const std::string& md, bool force) {
  if (force) return;
  for (const std::string& p : {csv, md})
    if (fileExists(p))
      throw cli::UsageError(
          p + " already exists; pass --out to choose another file or --force to overwrite it");
}

void writeFile(const std::string& path, const std::string& text) { writeOutputFile(path, text); }

std::string tableFromCsv(const std::string& csvPath, const std::vector<std::string>& mapDirs) {
  return renderMarkdown(summarize(readBenchCsv(csvPath), mapFileSizes(mapDirs)));
}

std::pair<std::string, std::string> parseParam(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw cli::UsageError("--param needs key=value, not '" + kv + "'");
  return {kv.substr(0, eq), kv.substr(eq + 1)};
}

Rules rulesFrom(const cli::Args& args) {
  Rules rules;
  try {
    if (auto f = args.get("--forbid")) rules.forbidden = ConflictSet::parse(*f);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--forbid: ") + e.what());
  }
  if (auto a = args.get("--at-target")) {
    auto v = parseAtTarget(*a);
    if (!v) throw cli::UsageError("--at-target must be stay or disappear, not '" + *a + "'");
    rules.atTarget = *v;
  }
  if (auto o = args.get("--objective")) {
    auto v = parseObjective(*o);
    if (!v) throw cli::UsageError("--objective must be soc, makespan or fuel, not '" + *o + "'");
    rules.objective = *v;
  }
  return rules;
}

std::string solverList() {
  std::string s;
  for (const std::string& n : solverNames()) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none registered)" : s;
}

/// The scenario files of the run, sorted, before sharding.
std::vector<std::string> scenarioPaths(const cli::Args& args, const std::string& mapPath) {
  std::vector<std::string> paths = args.all("--scen");
  const bool fromDir = args.has("--scen-dir");
  if (!paths.empty()) {
    for (const std::string& p : args.positional()) paths.push_back(p);
  } else if (!args.positional().empty()) {
    throw cli::UsageError("unexpected argument '" + args.positional().front() +
                          "' (scenario files go after --scen)");
  }
  if (fromDir && !paths.empty())
    throw cli::UsageError("give either --scen or --scen-dir, not both");
  if (fromDir) {
    paths = scenariosInDir(*args.get("--scen-dir"), mapPath);
    if (paths.empty())
      throw cli::UsageError("no " + mapName(mapPath) + "-*.scen in " + *args.get("--scen-dir"));
  }
  if (paths.empty()) throw cli::UsageError("give the scenarios with --scen or --scen-dir");
  sortScenarios(paths);
  std::set<std::string> names;
  for (const std::string& p : paths)
    if (!names.insert(fileBaseName(p)).second)
      throw cli::UsageError("two scenarios named " + fileBaseName(p) +
                            " (the CSV names scenarios by file name)");
  return paths;
}

/// Reads every scenario and checks the agents the run may use against the map, so that
/// bad input stops the run before any solving.
std::vector<ScenarioInput> loadScenarios(const std::vector<std::string>& paths, const Grid& grid,
                                         const std::string& mapPath, int maxAgents) {
  std::vector<ScenarioInput> out;
  for (const std::string& p : paths) {
    const std::vector<ScenarioTask> tasks = readMovingAiScenario(p);
    ScenarioInput s;
    s.path = p;
    s.name = fileBaseName(p);
    int limit = static_cast<int>(tasks.size());
    if (maxAgents > 0 && maxAgents < limit) {
      limit = maxAgents;
      s.limitIsMaxAgents = true;
    }
    s.agents = agentsFromScenario(grid, tasks, p, limit);
    if (!tasks.empty() && tasks.front().mapName != fileBaseName(mapPath))
      std::cerr << "mapf bench: warning: " << oneLine(p) << " is for map " << oneLine(tasks.front().mapName)
                << ", not " << fileBaseName(mapPath) << "\n";
    out.push_back(std::move(s));
  }
  return out;
}

int runSweep(int argc, char** argv, int first) {
  cli::Args args;
  for (const char* o : {"--scen", "--scen-dir", "--max-agents", "--shard", "--param", "--clock",
                        "--neighborhood", "--forbid", "--at-target", "--objective"})
    args.option(o);
  args.option("--map", "-m");
  args.option("--solver", "-s");
  args.option("--time-limit", "-t");
  args.option("--jobs", "-j");
  args.option("--out", "-o");
  args.flag("--force");
  args.flag("--no-validate");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << kBenchHelp << "\nsolvers: " << solverList() << "\n";
    return 0;
  }

  const auto mapPath = args.get("--map");
  if (!mapPath) throw cli::UsageError("--map is required");
  const auto solverName = args.get("--solver");
  if (!solverName) throw cli::UsageError("--solver is required (one of: " + solverList() + ")");
  if (!args.has("--time-limit")) throw cli::UsageError("--time-limit is required");
  const double timeLimit = args.doubleOr("--time-limit", 0);
  if (!(timeLimit > 0) || timeLimit > 1e6)
    throw cli::UsageError("--time-limit must be a positive number of seconds");
  const int maxAgents = args.intOr("--max-agents", 0);
  if (args.has("--max-agents") && maxAgents < kFirstAgentCount)
    throw cli::UsageError("--max-agents must be at least " + std::to_string(kFirstAgentCount));
  const int jobs = args.intOr("--jobs", 1);
  if (jobs < 1) throw cli::UsageError("--jobs must be at least 1");
  const int neighborhood = args.intOr("--neighborhood", 4);
  if (!validNeighborhood(neighborhood))
    throw cli::UsageError("--neighborhood must be 4, 8, 16 or 32");
  Shard shard;
  if (auto s = args.get("--shard")) {
    try {
      shard = parseShard(*s);
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(e.what());
    }
  }

  BenchSetup setup;
  setup.mapPath = *mapPath;
  setup.solver = *solverName;
  setup.timeLimit = timeLimit;
  setup.grace = gracePeriod(timeLimit);
  setup.jobs = jobs;
  const std::string clock = args.getOr("--clock", "cpu");
  if (clock != "wall" && clock != "cpu")
    throw cli::UsageError("--clock must be cpu or wall, not '" + clock + "'");
  setup.cpuClock = clock == "cpu";
  setup.validate = !args.has("--no-validate");
  setup.rules = rulesFrom(args);
  for (const std::string& kv : args.all("--param")) setup.params.push_back(parseParam(kv));
  {  // the solver and its parameters, checked once here rather than in every child
    auto solver = makeSolver(setup.solver);
    if (!solver)
      throw cli::UsageError("unknown solver '" + setup.solver + "' (one of: " + solverList() + ")");
    try {
      for (const auto& [k, v] : setup.params) solver->setParam(k, v);
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(e.what());
    }
  }

  const std::string csvPath =
      args.getOr("--out", shard.count > 1 ? "results-shard" + std::to_string(shard.index) + "of" +
                                                std::to_string(shard.count) + ".csv"
                                          : "results.csv");
  const std::string mdPath = tablePathFor(csvPath);
  checkWritable(csvPath, mdPath, args.has("--force"));

  const std::vector<std::string> all = scenarioPaths(args, setup.mapPath);
  const std::vector<std::string> mine = selectShard(all, shard);
  setup.grid = loadGrid(setup.mapPath, neighborhood);
  setup.scenarios = loadScenarios(mine, *setup.grid, setup.mapPath, maxAgents);

  std::ofstream csv(csvPath, std::ios::trunc);
  if (!csv) throw InputError(csvPath, 0, "cannot write file");
  csv << csvHeader() << "\n" << std::flush;
  std::cerr << "mapf bench: " << setup.scenarios.size() << " scenario(s)";
  if (shard.count > 1)
    std::cerr << " (shard " << shard.index << "/" << shard.count << " of " << all.size() << ")";
  std::cerr << ", solver " << setup.solver << ", time limit " << timeLimit << " s (" << clock
            << " clock), " << jobs << " job(s); writing " << csvPath << " and " << mdPath << "\n";

  Progress progress(static_cast<int>(setup.scenarios.size()), isatty(STDERR_FILENO) == 1);
  int errors = 0;
  runProtocol(
      setup,
      [&](const std::vector<BenchRow>& rows) {
        for (const BenchRow& r : rows) {
          csv << formatRow(r) << "\n";
          if (r.status == "error") ++errors;
        }
        csv << std::flush;
      },
      progress);
  csv.close();
  if (!csv) throw InputError(csvPath, 0, "write failed");

  // The table is computed from the CSV file, exactly as `mapf bench merge` computes it.
  const std::string table = tableFromCsv(csvPath, {});
  writeFile(mdPath, table);
  std::cout << table << std::flush;
  if (errors > 0)
    std::cerr << "mapf bench: " << errors << " instance(s) ended with status error (see " << csvPath
              << ")\n";
  std::cerr << "mapf bench: wrote " << csvPath << " and " << mdPath << "\n";
  return 0;
}

int runMerge(int argc, char** argv, int first) {
  cli::Args args;
  args.option("--out", "-o");
  args.option("--map-dir");
  args.flag("--force");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << kBenchHelp;
    return 0;
  }
  if (args.positional().empty()) throw cli::UsageError("merge needs the CSV files to merge");
  const auto out = args.get("--out");
  if (out) checkWritable(*out, tablePathFor(*out), args.has("--force"));

  std::vector<BenchRow> rows;
  for (const std::string& path : args.positional()) {
    std::vector<BenchRow> part = readBenchCsv(path);
    rows.insert(rows.end(), part.begin(), part.end());
  }
  sortRows(rows);
  for (size_t i = 1; i < rows.size(); ++i)
    if (sameInstance(rows[i - 1], rows[i]))
      throw InputError(rows[i].file, rows[i].line,
                       "duplicate row: " + rows[i].scen + " with " +
                           std::to_string(rows[i].agents) + " agents, solver " + rows[i].solver +
                           " is also at " + rows[i - 1].file + ":" +
                           std::to_string(rows[i - 1].line));

  const std::string table = renderMarkdown(summarize(rows, mapFileSizes(args.all("--map-dir"))));
  if (out) {
    std::string text = csvHeader() + "\n";
    for (const BenchRow& r : rows) text += formatRow(r) + "\n";
    writeFile(*out, text);
    writeFile(tablePathFor(*out), table);
    std::cerr << "mapf bench merge: " << rows.size() << " rows from " << args.positional().size()
              << " file(s); wrote " << *out << " and " << tablePathFor(*out) << "\n";
  }
  std::cout << table << std::flush;
  return 0;
}

}  // namespace

int runBench(int argc, char** argv, int first) {
  const bool merge = first < argc && std::string(argv[first]) == "merge";
  const char* command = merge ? "mapf bench merge" : "mapf bench";
  try {
    registerBuiltinSolvers();
    return merge ? runMerge(argc, argv, first + 1) : runSweep(argc, argv, first);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::exception& e) {  // UsageError and the rest: the input they echo escaped
    std::cerr << command << ": " << oneLine(e.what()) << "\n";
  }
  return 2;
}
