// Maps whose header declares a size the file does not hold are refused at once with file:line,
// before anything of that size is allocated, and sizes whose cell count overflows a vertex id
// never reach arithmetic that would overflow.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/model/grid_map.hpp>

#include "io_test_util.hpp"

using mapf::testing::expectInputError;
using mapf::testing::writeScratch;

namespace {

std::string movingAiHeader(long long height, long long width) {
  return "type octile\nheight " + std::to_string(height) + "\nwidth " + std::to_string(width) + "\nmap\n";
}

std::string ccbsMap(int width, int height, const std::string& rows) {
  return "<?xml version=\"1.0\" ?>\n<root>\n<map>\n<width>" + std::to_string(width) + "</width>\n<height>" +
         std::to_string(height) + "</height>\n<grid>\n" + rows + "</grid>\n</map>\n</root>\n";
}

}  // namespace

TEST(HostileSizes, AMovingAiHeaderLargerThanTheFileIsRefusedQuickly) {
  const auto start = std::chrono::steady_clock::now();
  const std::string p = writeScratch("huge.map", movingAiHeader(30000, 100000) + "....\n");
  expectInputError([&] { mapf::readMovingAiMap(p); }, p + ":5:", "row has 4 cells");
  // Cells 42950 x 100000 overflow an int: still the row-width error, not a crash.
  const std::string q = writeScratch("overflow.map", movingAiHeader(42950, 100000) + "....\n");
  expectInputError([&] { mapf::readMovingAiMap(q); }, q + ":5:", "row has 4 cells");
  const std::string r = writeScratch("short.map", movingAiHeader(42950, 4) + "....\n");
  expectInputError([&] { mapf::readMovingAiMap(r); }, r + ":5:", "map has 1 rows, header says 42950");
  // No allocation of the declared size happened (that took seconds and gigabytes).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
}

TEST(HostileSizes, AContinuousCbsMapLargerThanItsRowsIsRefused) {
  const std::string p = writeScratch("huge_ccbs.xml", ccbsMap(100000, 100000, "<row>0</row>\n"));
  expectInputError([&] { mapf::readCcbsMap(p); }, p + ":6:", "has 1 rows, expected height 100000");
}

TEST(HostileSizes, GridMapRefusesCellCountsBeyondAVertexId) {
  EXPECT_THROW(mapf::GridMap(100000, 42950), std::invalid_argument);
  EXPECT_THROW(mapf::GridMap(-1, 3), std::invalid_argument);
  const mapf::GridMap ok(3, 2);
  EXPECT_TRUE(ok.passable(2, 1));
  EXPECT_TRUE(ok.blocked(3, 1));
}
