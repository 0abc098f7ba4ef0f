// A GraphML weight is its edge's length (docs/formats.md): at least the Euclidean distance
// between the nodes, and > 0 between two points. Weights of 0 between points one unit apart
// used to be read, and ccbs then "solved" a swap with sum of costs 0.
#include <gtest/gtest.h>

#include <string>

#include <mapf/io/graphml.hpp>
#include <mapf/model/graph.hpp>
#include "io_test_util.hpp"
#include "tool_runner.hpp"

using namespace mapf;
using mapf::testing::expectInputError;
using mapf::testing::writeScratch;

namespace {

// Nodes a at (0, 0), b at (1, 0) and c at (1, 0) again; edges a-b and b-c with these
// weights ("" for none), each on its own line: a-b on line 7, b-c on line 8.
std::string twoEdges(const std::string& ab, const std::string& bc) {
  const auto edge = [](const std::string& s, const std::string& t, const std::string& w) {
    return "<edge source=\"" + s + "\" target=\"" + t + "\">" +
           (w.empty() ? "" : "<data key=\"w\">" + w + "</data>") + "</edge>\n";
  };
  return "<graphml>\n"                                                           // 1
         "<key id=\"c\" for=\"node\" attr.name=\"coords\" attr.type=\"string\"/>\n"  // 2
         "<key id=\"w\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>\n"  // 3
         "<graph edgedefault=\"undirected\">\n"                                  // 4
         "<node id=\"a\"><data key=\"c\">0,0</data></node><node id=\"b\"><data key=\"c\">1,0</data></node>\n"
         "<node id=\"c\"><data key=\"c\">1,0</data></node>\n" +  // 6
         edge("a", "b", ab) + edge("b", "c", bc) + "</graph>\n</graphml>\n";
}

}  // namespace

TEST(IoGraphMlWeights, AWeightIsTheEdgesLength) {
  const std::string zero = writeScratch("zero.graphml", twoEdges("0", ""));
  expectInputError([&] { readGraphMl(zero); }, "zero.graphml:7:",
                   "edge a -> b: weight 0 would make the move between two points free");
  const std::string short_ = writeScratch("short.graphml", twoEdges("0.5", ""));
  expectInputError([&] { readGraphMl(short_); }, "short.graphml:7:",
                   "weight 0.5 is below the distance 1 between its vertices");
  // Longer than the straight line, and 0 between two nodes at one point, are lengths.
  const Graph g = readGraphMl(writeScratch("fine.graphml", twoEdges("2.5", "0")));
  EXPECT_EQ(g.edgeWeight(0, 1), 2.5);
  EXPECT_EQ(g.edgeWeight(2, 1), 0.0);
  // The file's weights are not used for Euclidean lengths: they need only be numbers >= 0.
  const Graph len = readGraphMl(zero, EdgeWeights::Euclidean);
  EXPECT_EQ(len.edgeWeight(0, 1), 1.0);
}

TEST(IoGraphMlWeights, CoordinatesRoundedToSixDigitsAreAllowedFor) {
  Graph g(2);
  g.addVertex({100.123, 0});
  g.addVertex({100.124, 2.5e-4});  // 0.00103078 apart; rounded coordinates shift it by 5e-4
  EXPECT_EQ(edgeWeightRefusal(g, 0, 1, 0.0005), "");
  EXPECT_NE(edgeWeightRefusal(g, 0, 1, 0), "");
  g.addVertex({0, 0});
  g.addVertex({1, 0});
  EXPECT_EQ(edgeWeightRefusal(g, 2, 3, 0.99999), "");
  EXPECT_NE(edgeWeightRefusal(g, 2, 3, 0.999), "");
  EXPECT_NE(edgeWeightRefusal(g, 2, 3, -1), "");
}

TEST(IoGraphMlWeights, ZeroWeightsNeverMakeFreeSwaps) {
  // Two agents swapping the ends of an edge one unit long whose file weight is 0: bad input,
  // not a plan of sum of costs 0.
  writeScratch("swap.graphml", twoEdges("0", ""));
  const std::string instance = writeScratch(
      "swap.json", R"({"roadmap": "swap.graphml", "agents": [{"start": 0, "goal": 1}, {"start": 1, "goal": 0}]})");
  for (const std::string solver : {"ccbs", "cbs"}) {
    const auto r = mapf::testing::runTool("solve --instance " + instance + " -s " + solver, "swap");
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("swap.graphml:7: edge a -> b: weight 0"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
}
