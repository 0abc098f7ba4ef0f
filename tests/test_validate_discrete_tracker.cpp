// The discrete validator on published plans: MAPF Tracker solutions for random-32-32-20
// (data/benchmarks/reference/mapf-tracker-samples), written by other solvers, with their
// published sums of costs. Plans are move strings per agent: u = row+1, d = row-1,
// l = column-1, r = column+1, w = wait.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <mapf/io/grid_problem.hpp>
#include <mapf/validate/discrete_validator.hpp>
#include "io_test_util.hpp"

using namespace mapf;

namespace {

const std::string kData = mapf::testing::benchmarkData("");
const std::string kMap = kData + "movingai/maps/random-32-32-20.map";
const std::string kScen = kData + "movingai/scen-random/random-32-32-20-random-1.scen";
const std::string kTracker = kData + "reference/mapf-tracker-samples/";

// A CSV file as rows of fields; quoted fields may hold commas and newlines.
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // byte order mark
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false;
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c == '"' && k + 1 < text.size() && text[k + 1] == '"') field += text[++k];
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field);
      field.clear();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && k + 1 < text.size() && text[k + 1] == '\n') ++k;
      rows.back().push_back(field);
      field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (!field.empty() || !rows.back().empty()) rows.back().push_back(field);
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

// Agent i's path from its source, one step per move letter.
DiscretePlan planFromMoves(const Problem& problem, const std::string& moves) {
  DiscretePlan plan;
  std::istringstream lines(moves);
  std::string line;
  for (int i = 0; std::getline(lines, line); ++i) {
    Cell c = problem.grid->cellOf(problem.agents.at(i).start);
    DiscretePath p{problem.agents[i].start};
    for (char m : line) {
      c.x += m == 'r' ? 1 : m == 'l' ? -1 : 0;
      c.y += m == 'u' ? 1 : m == 'd' ? -1 : 0;
      p.push_back(problem.grid->vertexAt(c.x, c.y));
    }
    plan.paths.push_back(p);
  }
  return plan;
}

}  // namespace

TEST(ValidateDiscreteTracker, SmallPublishedPlansAreValidWithTheirCost) {
  const auto rows = readCsv(kTracker + "random-32-32-20.csv");
  ASSERT_EQ(rows[0][0], "map_name");
  int checked = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    const auto& r = rows[k];
    if (r[1] != "random" || r[2] != "1") continue;  // only the random-1 scenario is stored
    const Problem problem = loadGridProblem(kMap, kScen, std::stoi(r[3]));
    const ValidationReport report = validateDiscretePlan(problem, planFromMoves(problem, r[6]));
    EXPECT_TRUE(report.valid) << validationReportText(report, problem);
    EXPECT_EQ(report.soc, std::stod(r[5])) << r[3] << " agents";
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(ValidateDiscreteTracker, ThreeHundredAgentPlanIsValidWithItsCost) {
  const auto rows = readCsv(kTracker + "random-32-32-20_random_1_300.csv");
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0][0], "agents");
  const Problem problem = loadGridProblem(kMap, kScen, std::stoi(rows[1][0]));
  const DiscretePlan plan = planFromMoves(problem, rows[1][5]);
  const ValidationReport report = validateDiscretePlan(problem, plan);
  EXPECT_TRUE(report.valid) << validationReportText(report, problem);
  EXPECT_EQ(report.soc, std::stod(rows[1][3]));

  // Agent 1 given agent 0's task and path: the two share every vertex up to the horizon
  // (both stay at the common target) and make every move of it together.
  Problem twin = problem;
  twin.agents[1] = twin.agents[0];
  DiscretePlan twinPlan = plan;
  twinPlan.paths[1] = plan.paths[0];
  size_t horizon = 0;
  for (const DiscretePath& q : plan.paths) horizon = std::max(horizon, q.size() - 1);
  int vertex = 0, edge = 0;
  for (const ConflictReport& c : validateDiscretePlan(twin, twinPlan).conflicts) {
    if (c.agents != std::vector<int>{0, 1}) continue;
    vertex += c.kind == ConflictKind::Vertex;
    edge += c.kind == ConflictKind::Edge;
  }
  EXPECT_EQ(vertex, int(horizon) + 1);
  int moves = 0;
  const DiscretePath& p0 = plan.paths[0];
  for (size_t t = 1; t < p0.size(); ++t) moves += p0[t] != p0[t - 1];
  EXPECT_EQ(edge, moves);
}
