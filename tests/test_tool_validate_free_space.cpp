// `mapf validate --scene S --plan P` without --roadmap: no roadmap is built; the plan's own
// positions define the motions (straight segments at the agents' speed), which are checked
// against the scene's obstacles and bounds and against each other with the agents' shapes,
// and each path must start and end at its agent's start and goal.
//
// The scene is data/scenes/crossing_corridors.yaml: corridors 2.4 wide, x and y in [3.8, 6.2],
// four discs of radius 0.3. In the clean plan agent 0 crosses first, then agent 1, then agents
// 2 and 3 pass each other in two lanes 1 apart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "scratch_path.hpp"
#include "tool_runner.hpp"

using mapf::testing::runTool;

namespace {

const std::string kScene = "data/scenes/crossing_corridors.yaml";

struct P {
  double x, y;
};

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// An agent's path at speed 1 through `points`, after waiting at the first until `start`.
struct Route {
  double start = 0;
  std::vector<P> points;
  double end() const {
    double t = start;
    for (size_t k = 1; k < points.size(); ++k)
      t += std::hypot(points[k].x - points[k - 1].x, points[k].y - points[k - 1].y);
    return t;
  }
};

std::string waypoint(double t, const P& p) {
  return "{\"t\": " + num(t) + ", \"x\": " + num(p.x) + ", \"y\": " + num(p.y) + "}";
}

std::string planJson(const std::vector<Route>& routes) {
  std::string out = "{\"agents\": [\n";
  for (size_t i = 0; i < routes.size(); ++i) {
    const Route& r = routes[i];
    out += std::string(i ? ",\n" : "") + "  {\"id\": " + std::to_string(i) + ", \"path\": [" + waypoint(0, r.points[0]);
    double t = r.start;
    if (t > 0) out += ", " + waypoint(t, r.points[0]);
    for (size_t k = 1; k < r.points.size(); ++k) {
      t += std::hypot(r.points[k].x - r.points[k - 1].x, r.points[k].y - r.points[k - 1].y);
      out += ", " + waypoint(t, r.points[k]);
    }
    out += "]}";
  }
  return out + "\n]}\n";
}

// Agents 0, 1, then 2 and 3 together; agent 0's route as given.
std::vector<Route> crossingRoutes(std::vector<P> first) {
  std::vector<Route> r(4);
  r[0] = {0, std::move(first)};
  r[1] = {r[0].end(), {{9.5, 4.5}, {0.5, 5.5}}};
  r[2] = {r[1].end(), {{5.5, 0.5}, {5.5, 9.5}, {4.5, 9.5}}};
  r[3] = {r[1].end(), {{4.5, 9.5}, {4.5, 0.5}, {5.5, 0.5}}};
  return r;
}

std::vector<Route> cleanRoutes() { return crossingRoutes({{0.5, 4.5}, {9.5, 5.5}}); }

std::string writePlan(const std::string& name, const std::string& text) {
  const std::string path = mapf::testing::scratchPath("free_space_" + name);
  std::ofstream(path) << text;
  return path;
}

mapf::testing::ToolRun validateWithoutRoadmap(const std::string& plan, const std::string& extra = "") {
  return runTool("validate --scene " + kScene + " --plan " + plan + extra, "free_space");
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(ToolValidateFreeSpace, ACleanCoordinatePlanIsValidAndNoRoadmapIsBuilt) {
  const auto r = validateWithoutRoadmap(writePlan("clean.json", planJson(cleanRoutes())));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "valid: yes")) << r.out;
  EXPECT_FALSE(has(r.err, "built one")) << r.err;  // no roadmap is built
  // soc: agent 0 arrives at L = sqrt(82), agent 1 at 2L, agents 2 and 3 at 2L + 10.
  const double L = std::sqrt(82.0);
  EXPECT_TRUE(has(r.out, "makespan " + num(2 * L + 10).substr(0, 8))) << r.out;
}

TEST(ToolValidateFreeSpace, AgentsThatMeetCollide) {
  std::vector<Route> routes = cleanRoutes();
  routes[1].start = 0;  // agent 1 no longer waits for agent 0: they meet at the crossing
  const auto r = validateWithoutRoadmap(writePlan("meet.json", planJson(routes)), " --json");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "\"kind\": \"edge-edge\", \"agents\": [0, 1]")) << r.out;
  EXPECT_TRUE(has(r.out, "\"errors\": []")) << r.out;  // paths, starts, goals and speeds are fine
}

TEST(ToolValidateFreeSpace, AShapeThatCutsAnObstacleTouchesIt) {
  // Agent 0 dips to y = 3.6: its disc of radius 0.3 reaches into the box below y = 3.8.
  const auto r = validateWithoutRoadmap(
      writePlan("dip.json", planJson(crossingRoutes({{0.5, 4.5}, {2, 3.6}, {9.5, 5.5}}))));
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "error: agent 0: touches obstacle 0 (box)")) << r.out;
  EXPECT_FALSE(has(r.out, "agent 1: touches")) << r.out;
  EXPECT_FALSE(has(r.out, "collision")) << r.out;
}

TEST(ToolValidateFreeSpace, ShapeAndRadiusOverridesAreTheShapesChecked) {
  const std::string plan = writePlan("override.json", planJson(cleanRoutes()));
  // Discs 3 wide do not fit the corridors 2.4 wide.
  for (const char* o : {" --shape disc:1.5", " --radius 1.5"}) {
    const auto r = validateWithoutRoadmap(plan, o);
    EXPECT_EQ(r.exitCode, 1) << o << r.out << r.err;
    EXPECT_TRUE(has(r.out, "touches obstacle")) << o << r.out;
  }
  // A box 0.5 x 0.5 fits where the scene's discs do.
  const auto box = validateWithoutRoadmap(plan, " --shape box:0.5x0.5");
  EXPECT_EQ(box.exitCode, 0) << box.out << box.err;
}

TEST(ToolValidateFreeSpace, PathsMustStartAndEndAtTheAgentsStartsAndGoals) {
  const auto wrongGoal =
      validateWithoutRoadmap(writePlan("goal.json", planJson(crossingRoutes({{0.5, 4.5}, {9.0, 5.5}}))));
  EXPECT_EQ(wrongGoal.exitCode, 1) << wrongGoal.out << wrongGoal.err;
  EXPECT_TRUE(has(wrongGoal.out, "agent 0: path does not end at its target")) << wrongGoal.out;
  const auto wrongStart =
      validateWithoutRoadmap(writePlan("start.json", planJson(crossingRoutes({{0.6, 4.5}, {9.5, 5.5}}))));
  EXPECT_EQ(wrongStart.exitCode, 1) << wrongStart.out << wrongStart.err;
  EXPECT_TRUE(has(wrongStart.out, "agent 0: path does not start at its source")) << wrongStart.out;
  // Within the plan readers' tolerance (1e-9, relative) the goal is the goal.
  const auto close =
      validateWithoutRoadmap(writePlan("close.json", planJson(crossingRoutes({{0.5, 4.5}, {9.5 + 1e-12, 5.5}}))));
  EXPECT_EQ(close.exitCode, 0) << close.out << close.err;
}

TEST(ToolValidateFreeSpace, MovesMustTakeTheirLengthAtTheAgentsSpeed) {
  std::string text = planJson(cleanRoutes());
  // Agent 0 arrives at t = 4 instead of sqrt(82) = 9.06: faster than its speed 1.
  const std::string arrival = "{\"t\": " + num(std::sqrt(82.0)) + ", \"x\": 9.5";
  ASSERT_TRUE(has(text, arrival));
  text.replace(text.find(arrival), arrival.size(), "{\"t\": 4, \"x\": 9.5");
  const auto r = validateWithoutRoadmap(writePlan("fast.json", text));
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "takes 4, but the edge")) << r.out;
}

TEST(ToolValidateFreeSpace, PointAgentsInWholeTimeStepsMoveAtTheirSpeedToo) {
  // With --radius 0 and times 0, 1, ... the plan looks discrete, but without a roadmap a step
  // is no edge: agent 0 may not cross the scene in one time unit.
  const std::string plan = writePlan("jump.json",
                                     "{\"agents\": [{\"id\": 0, \"path\": [{\"t\": 0, \"x\": 0.5, \"y\": 4.5}, "
                                     "{\"t\": 1, \"x\": 9.5, \"y\": 5.5}]}]}\n");
  const auto r = validateWithoutRoadmap(plan, " -k 1 --radius 0");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "takes 1, but the edge (weight 9.055385138) takes 9.055385138 at speed 1")) << r.out;
}

TEST(ToolValidateFreeSpace, APlanOfVertexIdsWithoutARoadmapIsBadInputInOneLine) {
  const std::string plan = writePlan("ids.json",
                                     "{\"agents\": [{\"id\": 0, \"path\": [{\"t\": 0, \"v\": 200}]},\n"
                                     "  {\"id\": 1, \"path\": [{\"t\": 0, \"v\": 201}]},\n"
                                     "  {\"id\": 2, \"path\": [{\"t\": 0, \"v\": 202}]},\n"
                                     "  {\"id\": 3, \"path\": [{\"t\": 0, \"v\": 203}]}]}\n");
  const auto r = validateWithoutRoadmap(plan);
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(r.err, plan + ": the plan names vertices (\"v\" without x, y; first on line 1) but no --roadmap was "
                          "given; give the roadmap it was made on (--roadmap R.graphml) or write each position "
                          "as x, y\n");
  EXPECT_EQ(r.out, "");
}

TEST(ToolValidateFreeSpace, APlanMadeOnARoadmapValidatesWithoutIt) {
  // solve writes x, y (z in 3D) and the roadmap's "v"; without the roadmap the coordinates
  // are used, and the verdict is the same.
  for (const std::string& scene : {kScene, std::string("data/scenes/shelves_3d.yaml")}) {
    SCOPED_TRACE(scene);
    const std::string roadmap = mapf::testing::scratchPath("free_space_roadmap.graphml");
    const std::string plan = mapf::testing::scratchPath("free_space_solved.json");
    ASSERT_EQ(runTool("roadmap build " + scene + " --seed 1 -o " + roadmap, "fs_roadmap").exitCode, 0);
    const auto solved = runTool("solve --scene " + scene + " --roadmap " + roadmap + " -s ccbs -o " + plan, "fs_solve");
    ASSERT_EQ(solved.exitCode, 0) << solved.out << solved.err;
    const auto with = runTool("validate --scene " + scene + " --roadmap " + roadmap + " --plan " + plan, "fs_with");
    const auto without = runTool("validate --scene " + scene + " --plan " + plan, "fs_without");
    EXPECT_EQ(without.exitCode, 0) << without.out << without.err;
    EXPECT_EQ(without.out, with.out);
    EXPECT_EQ(without.err, "");
    // Larger agents than the roadmap was built for touch the obstacles.
    const std::string big = scene == kScene ? " --shape disc:0.6" : " --shape sphere:1";
    const auto bigger = runTool("validate --scene " + scene + " --plan " + plan + big, "fs_big");
    EXPECT_EQ(bigger.exitCode, 1) << bigger.out << bigger.err;
    EXPECT_TRUE(has(bigger.out, "touches obstacle")) << bigger.out;
  }
}

TEST(ToolValidateFreeSpace, ATextPlanIsReadInFreeSpaceToo) {
  // The clean plan in unit steps along the axes (LaCAM text: one line per time step).
  const auto steps = [](P from, std::vector<std::pair<int, int>> moves, int wait, int total) {
    std::vector<P> out(wait + 1, from);
    for (auto [dx, dy] : moves) out.push_back(from = {from.x + dx, from.y + dy});
    while (static_cast<int>(out.size()) < total) out.push_back(out.back());
    return out;
  };
  const auto repeat = [](std::pair<int, int> m, int n) { return std::vector<std::pair<int, int>>(n, m); };
  const auto concat = [](std::vector<std::pair<int, int>> a, const std::vector<std::pair<int, int>>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const int total = 31;
  const std::vector<std::vector<P>> paths = {
      steps({0.5, 4.5}, concat({{0, 1}}, repeat({1, 0}, 9)), 0, total),
      steps({9.5, 4.5}, concat(repeat({-1, 0}, 9), {{0, 1}}), 10, total),
      steps({5.5, 0.5}, concat(repeat({0, 1}, 9), {{-1, 0}}), 20, total),
      steps({4.5, 9.5}, concat(repeat({0, -1}, 9), {{1, 0}}), 20, total)};
  std::string text = "agents=4\nsolution=\n";
  for (int t = 0; t < total; ++t) {
    text += std::to_string(t) + ":";
    for (const auto& p : paths) text += "(" + num(p[t].x) + "," + num(p[t].y) + "),";
    text += "\n";
  }
  const auto r = validateWithoutRoadmap(writePlan("clean.txt", text));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "valid: yes, soc 90, makespan 30")) << r.out;
}
