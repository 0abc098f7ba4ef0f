#include <gtest/gtest.h>

#include <stdexcept>

#include "bench_csv.hpp"
#include "bench_scenarios.hpp"
#include <mapf/util/input_error.hpp>

using namespace mapf::bench;

TEST(BenchShard, Parse) {
  EXPECT_EQ(parseShard("1/2").index, 1);
  EXPECT_EQ(parseShard("2/2").count, 2);
  for (const char* bad : {"0/2", "3/2", "2", "a/b", "1/0", "1/2x", "-1/2", ""})
    EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

TEST(BenchShard, ShardsPartitionTheSortedList) {
  const std::vector<std::string> all = {"s1", "s2", "s3", "s4", "s5"};
  EXPECT_EQ(selectShard(all, {1, 2}), (std::vector<std::string>{"s1", "s3", "s5"}));
  EXPECT_EQ(selectShard(all, {2, 2}), (std::vector<std::string>{"s2", "s4"}));
  EXPECT_EQ(selectShard(all, {3, 3}), (std::vector<std::string>{"s3"}));
  EXPECT_EQ(selectShard(all, {1, 1}), all);
  EXPECT_TRUE(selectShard(all, {7, 7}).empty());
}

TEST(BenchScenarios, DirTakesTheMapsScenariosInNaturalOrder) {
  const std::string dir = std::string(MAPF_SOURCE_DIR) + "/tests/data/bench";
  const auto found = scenariosInDir(dir, "somewhere/tiny-8-8.map");
  ASSERT_EQ(found.size(), 3u);  // not tiny-8-80-random-1.scen, not bad/
  EXPECT_EQ(mapf::fileBaseName(found[0]), "tiny-8-8-random-1.scen");
  EXPECT_EQ(mapf::fileBaseName(found[1]), "tiny-8-8-random-2.scen");
  EXPECT_EQ(mapf::fileBaseName(found[2]), "tiny-8-8-random-10.scen");
  EXPECT_EQ(found[0], dir + "/tiny-8-8-random-1.scen");
}

TEST(BenchScenarios, MissingDirIsInputError) {
  EXPECT_THROW(scenariosInDir("/nonexistent/dir", "a.map"), mapf::InputError);
}

TEST(BenchScenarios, SortByFileName) {
  std::vector<std::string> p = {"z/m-random-10.scen", "a/m-random-9.scen", "m-random-1.scen"};
  sortScenarios(p);
  EXPECT_EQ(
      p, (std::vector<std::string>{"m-random-1.scen", "a/m-random-9.scen", "z/m-random-10.scen"}));
}
