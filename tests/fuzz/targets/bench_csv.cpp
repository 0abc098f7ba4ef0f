// tools/bench_csv: a result file of `mapf bench`, as `mapf bench merge` sorts it and
// `mapf bench table` summarizes it (the maps' sizes are not read: they come from other files).
#include "bench_csv.hpp"
#include "bench_table.hpp"

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

void benchCsv(const std::string& data) {
  const std::string path = writeInput("input.csv", data);
  readCleanly([&] {
    std::vector<bench::BenchRow> rows = bench::readBenchCsv(path);
    bench::sortRows(rows);
    bench::renderMarkdown(bench::summarize(rows, [](const std::string&) { return std::string("8x8"); }));
  });
}

}  // namespace mapf::fuzz
