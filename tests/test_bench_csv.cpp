#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench_csv.hpp"
#include <mapf/util/input_error.hpp>

using namespace mapf;
using namespace mapf::bench;
namespace fs = std::filesystem;

namespace {

BenchRow solvedRow() {
  BenchRow r;
  r.map = "maps/random-32-32-10.map";
  r.scen = "random-32-32-10-random-1.scen";
  r.agents = 3;
  r.solver = "cbs";
  r.status = "solved";
  r.soc = 41;
  r.makespan = 17;
  r.runtimeSeconds = 0.01234;
  r.expanded = 9;
  r.peakMemoryMb = 3.5;
  return r;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("mapf_bench_csv_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

/// The InputError message of reading `text` as a bench CSV (empty when it reads).
std::string readError(const std::string& text) {
  const std::string path = writeTemp("bad.csv", text);
  try {
    readBenchCsv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BenchCsv, HeaderHasThePaperColumnsInOrder) {
  EXPECT_EQ(csvHeader(),
            "map,scen,agents,solver,status,soc,makespan,runtime_s,expanded,peak_memory_mb");
}

TEST(BenchCsv, SolvedRowFormat) {
  EXPECT_EQ(
      formatRow(solvedRow()),
      "maps/random-32-32-10.map,random-32-32-10-random-1.scen,3,cbs,solved,41,17,0.0123,9,3.5");
}

TEST(BenchCsv, UnsolvedRowLeavesCostsEmpty) {
  BenchRow r = solvedRow();
  r.status = "timeout";
  r.soc.reset();
  r.makespan.reset();
  EXPECT_EQ(formatRow(r),
            "maps/random-32-32-10.map,random-32-32-10-random-1.scen,3,cbs,timeout,,,0.0123,9,3.5");
}

TEST(BenchCsv, NonIntegerCostsKeepTheirDecimals) {
  EXPECT_EQ(formatNumber(12), "12");
  EXPECT_EQ(formatNumber(12.5), "12.5");
  EXPECT_EQ(formatNumber(1.4142135623), "1.414214");
}

TEST(BenchCsv, RoundTripIncludingQuotedField) {
  BenchRow a = solvedRow();
  a.map = "dir, with comma/x.map";
  BenchRow b = solvedRow();
  b.status = "error";
  b.soc.reset();
  b.makespan.reset();
  const std::string path =
      writeTemp("rt.csv", csvHeader() + "\n" + formatRow(a) + "\n" + formatRow(b) + "\n");
  const auto rows = readBenchCsv(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].map, a.map);
  EXPECT_EQ(rows[0].soc, 41);
  EXPECT_EQ(rows[0].makespan, 17);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[1].status, "error");
  EXPECT_FALSE(rows[1].soc.has_value());
  EXPECT_EQ(formatRow(rows[0]), formatRow(a));
}

TEST(BenchCsv, MalformedRowsNameFileAndLine) {
  const std::string good = formatRow(solvedRow());
  const std::string h = csvHeader() + "\n";
  EXPECT_EQ(readError(h + good + "\n"), "");
  EXPECT_NE(readError(h + good + "\nm.map,s.scen,3,cbs,solved,1,2,0.1,5\n")
                .find("bad.csv:3: expected 10 columns"),
            std::string::npos);
  EXPECT_NE(readError(h + "m.map,s.scen,x,cbs,solved,1,2,0.1,5,1\n").find(":2: agents"),
            std::string::npos);
  // 2^32 + 1 agents were read as 1 (cut down to an int); found reviewing the bench_csv fuzz target.
  EXPECT_NE(readError(h + "m.map,s.scen,4294967297,cbs,solved,1,2,0.1,5,1\n").find(":2: agents must be at most"),
            std::string::npos);
  EXPECT_NE(readError(h + "m.map,s.scen,3,cbs,done,1,2,0.1,5,1\n").find(":2: status"),
            std::string::npos);
  EXPECT_NE(readError(h + "m.map,s.scen,3,cbs,timeout,4,,0.1,5,1\n")
                .find(":2: soc and makespan must be empty"),
            std::string::npos);
  EXPECT_NE(readError(h + "m.map,s.scen,3,cbs,solved,,2,0.1,5,1\n").find(":2: soc"),
            std::string::npos);
  EXPECT_NE(readError(h + "m.map,s.scen,3,cbs,solved,1,2,-1,5,1\n").find(":2: runtime_s"),
            std::string::npos);
  EXPECT_NE(readError("map,scen\n" + good + "\n").find(":1: not a mapf bench CSV"),
            std::string::npos);
  EXPECT_NE(readError("").find("no CSV header"), std::string::npos);
}

TEST(BenchCsv, NaturalOrder) {
  EXPECT_TRUE(naturalLess("m-random-2.scen", "m-random-10.scen"));
  EXPECT_FALSE(naturalLess("m-random-10.scen", "m-random-2.scen"));
  EXPECT_TRUE(naturalLess("a", "b"));
  EXPECT_TRUE(naturalLess("m-1", "m-1-x"));
  EXPECT_FALSE(naturalLess("m-3", "m-3"));
}

TEST(BenchCsv, SortRowsByScenarioThenAgents) {
  std::vector<BenchRow> rows;
  for (auto [scen, agents] : std::vector<std::pair<std::string, int>>{
           {"m-random-10.scen", 2}, {"m-random-2.scen", 3}, {"m-random-2.scen", 2}}) {
    BenchRow r = solvedRow();
    r.scen = scen;
    r.agents = agents;
    rows.push_back(r);
  }
  sortRows(rows);
  EXPECT_EQ(rows[0].scen, "m-random-2.scen");
  EXPECT_EQ(rows[0].agents, 2);
  EXPECT_EQ(rows[1].agents, 3);
  EXPECT_EQ(rows[2].scen, "m-random-10.scen");
}

TEST(BenchCsv, MapNameDropsDirectoryAndExtension) {
  EXPECT_EQ(mapName("data/benchmarks/movingai/maps/random-32-32-10.map"), "random-32-32-10");
  EXPECT_EQ(mapName("den520d"), "den520d");
}
