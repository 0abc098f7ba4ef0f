#pragma once
// The result file of `mapf bench`: one CSV row per attempted instance, with the columns
//   map,scen,agents,solver,status,soc,makespan,runtime_s,expanded,peak_memory_mb
// `map` is the .map path as given to --map (the table reads the map's size from it),
// `scen` the scenario's file name. soc and makespan are empty unless status is solved.
#include <optional>
#include <string>
#include <vector>

#include <mapf/io/text_util.hpp>

namespace mapf::bench {

struct BenchRow {
  std::string map;   // .map path as given on the command line
  std::string scen;  // scenario file name (no directory)
  int agents = 0;    // the first `agents` rows of the scenario
  std::string solver;
  std::string status;  // solved | timeout | infeasible | error
  std::optional<double> soc, makespan;
  double runtimeSeconds = 0;
  long long expanded = 0;
  double peakMemoryMb = 0;
  // Where the row was read from (for messages); not written.
  std::string file;
  int line = 0;
};

/// The header line, without a newline.
const std::string& csvHeader();
/// One row as a CSV line, without a newline (fields quoted only when they need it).
std::string formatRow(const BenchRow& row);
/// A number as written in the CSV: integers without a decimal point, others with up to
/// `decimals` digits after the point and no trailing zeros.
std::string formatNumber(double value, int decimals = 6);

/// Reads a bench CSV; throws mapf::InputError(file, line, ...) on a wrong header or a
/// malformed row.
std::vector<BenchRow> readBenchCsv(const std::string& path);

/// The map's name: its file name without directory and without ".map".
std::string mapName(const std::string& mapPath);

/// "Natural" order: digit runs compare as numbers, so "-random-2" < "-random-10".
bool naturalLess(const std::string& a, const std::string& b);
/// The deterministic row order: map name, scenario (natural order), agents, solver.
void sortRows(std::vector<BenchRow>& rows);
/// Whether two rows describe the same instance (same map name, scenario, agents, solver).
bool sameInstance(const BenchRow& a, const BenchRow& b);

}  // namespace mapf::bench
