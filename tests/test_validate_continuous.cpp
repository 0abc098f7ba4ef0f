// The continuous validator on hand-computed cases, and its closed-form disc overlap
// cross-checked by dense time sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/continuous_validator.hpp>

using namespace mapf;

namespace {

constexpr double kEps = 1e-9;
const double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<const Grid> emptyGrid(int w, int h, int neighborhood = 4,
                                      std::vector<Cell> blocked = {}) {
  GridMap map(w, h);
  for (Cell c : blocked) map.setBlocked(c.x, c.y, true);
  return std::make_shared<const Grid>(map, neighborhood);
}

VertexId at(const Problem& p, int x, int y) { return p.grid->vertexAt(x, y); }

// A path that waits at cells[0] until t0, then moves through `cells` at `speed`.
TimedPath run(const Problem& p, const std::vector<Cell>& cells, double t0, double speed) {
  TimedPath path{{0, at(p, cells[0].x, cells[0].y)}};
  if (t0 > 0) path.push_back({t0, path[0].v});
  double t = t0;
  for (size_t k = 1; k < cells.size(); ++k) {
    const double dx = cells[k].x - cells[k - 1].x, dy = cells[k].y - cells[k - 1].y;
    t += std::hypot(dx, dy) / speed;
    path.push_back({t, at(p, cells[k].x, cells[k].y)});
  }
  return path;
}

std::vector<Cell> row(int y, int from, int to) {
  std::vector<Cell> cells;
  for (int x = from;; x += from < to ? 1 : -1) {
    cells.push_back({x, y});
    if (x == to) break;
  }
  return cells;
}

Problem gridProblem(std::shared_ptr<const Grid> grid, const std::vector<Cell>& starts,
                    const std::vector<Cell>& goals, const std::vector<double>& radii,
                    const std::vector<double>& speeds = {}) {
  std::vector<Agent> agents;
  for (size_t i = 0; i < starts.size(); ++i) {
    Agent a;
    a.start = grid->vertexAt(starts[i].x, starts[i].y);
    a.goal = grid->vertexAt(goals[i].x, goals[i].y);
    a.radius = radii[i];
    if (!speeds.empty()) a.speed = speeds[i];
    agents.push_back(a);
  }
  return makeGridProblem(std::move(grid), agents);
}

bool hasErrorContaining(const ValidationReport& r, const std::string& s) {
  for (const std::string& e : r.errors)
    if (e.find(s) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(ContinuousValidator, HeadOnInCorridorEntersAtExactTime) {
  Problem p = gridProblem(emptyGrid(5, 1), {{0, 0}, {4, 0}}, {{4, 0}, {0, 0}}, {0.5, 0.5});
  Plan plan{{run(p, row(0, 0, 4), 0, 1), run(p, row(0, 4, 0), 0, 1)}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.errors.empty()) << r.errors[0];  // touching the map's border is allowed
  ASSERT_EQ(r.collisions.size(), 1u);            // merged across the segments at t = 2
  const CollisionReport& c = r.collisions[0];
  EXPECT_EQ(c.kind, "edge-edge");
  EXPECT_EQ(c.agents, (std::vector<int>{0, 1}));
  // x_A = t, x_B = 4 - t: |4 - 2t| < 1 for t in (1.5, 2.5).
  EXPECT_NEAR(c.tEnter, 1.5, kEps);
  EXPECT_NEAR(c.tExit, 2.5, kEps);
  EXPECT_FALSE(r.valid);
}

TEST(ContinuousValidator, CrossingAtJunction) {
  Problem p = gridProblem(emptyGrid(3, 3), {{0, 1}, {1, 0}}, {{2, 1}, {1, 2}}, {0.25, 0.25});
  Plan plan{{run(p, row(1, 0, 2), 0, 1), run(p, {{1, 0}, {1, 1}, {1, 2}}, 0, 1)}};
  ValidationReport r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  // Relative position (1 - t, t - 1): sqrt(2)|1 - t| < 0.5.
  const double h = 0.5 / std::sqrt(2.0);
  EXPECT_NEAR(r.collisions[0].tEnter, 1 - h, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 1 + h, kEps);
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");

  // One second later the junction is free again: no collision.
  plan.paths[1] = run(p, {{1, 0}, {1, 1}, {1, 2}}, 1, 1);
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);
}

TEST(ContinuousValidator, OvertakingAtDifferentSpeeds) {
  Problem p =
      gridProblem(emptyGrid(10, 1), {{0, 0}, {2, 0}}, {{9, 0}, {8, 0}}, {0.25, 0.25}, {2.0, 1.0});
  // A waits until t = 1 and then runs at speed 2; B walks at speed 1 from x = 2.
  Plan plan{{run(p, row(0, 0, 9), 1, 2), run(p, row(0, 2, 8), 0, 1)}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.errors.empty());
  ASSERT_EQ(r.collisions.size(), 1u);
  // x_A - x_B = 2(t - 1) - (2 + t) = t - 4: |t - 4| < 0.5.
  EXPECT_NEAR(r.collisions[0].tEnter, 3.5, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 4.5, kEps);
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");
  EXPECT_NEAR(r.soc, 5.5 + 6.0, kEps);
  EXPECT_NEAR(r.makespan, 6.0, kEps);
  EXPECT_NEAR(r.fuel, 9.0 + 6.0, kEps);
}

TEST(ContinuousValidator, ParallelTouchingIsNoCollisionSlightlyCloserIs) {
  // Two lanes one unit apart on a roadmap; discs of radius 0.5 touch exactly.
  auto g = std::make_shared<Graph>(2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) g->addVertex(Point{double(x), double(y), 0});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x + 1 < 4; ++x) {
      g->addEdge(y * 4 + x, y * 4 + x + 1);
      g->addEdge(y * 4 + x + 1, y * 4 + x);
    }
  std::vector<Agent> agents(2);
  agents[0] = Agent{0, 3, 0.5, 1};
  agents[1] = Agent{4, 7, 0.5, 1};
  Problem p = makeGraphProblem(g, agents);
  Plan plan{{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {{0, 4}, {1, 5}, {2, 6}, {3, 7}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.collisions.empty());

  p.agents[0].radius = p.agents[1].radius = 0.5 + 1e-6;
  r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);  // all the time, and forever at the targets
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");
  EXPECT_EQ(r.collisions[0].tEnter, 0);
  EXPECT_EQ(r.collisions[0].tExit, kInf);
}

TEST(ContinuousValidator, PassingAWaitingAgentWithDifferentRadii) {
  // A rests at (2, 2); B moves along row 1 from (1, 1) to (3, 1).
  Problem p = gridProblem(emptyGrid(5, 5), {{2, 2}, {1, 1}}, {{2, 2}, {3, 1}}, {0.5, 0.5});
  Plan plan{{{{0, at(p, 2, 2)}}, run(p, row(1, 1, 3), 0, 1)}};
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);  // distance 1 at t = 1: touching

  p.agents[1].radius = 0.6;  // R = 1.1: (t - 1)^2 + 1 < 1.21
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.errors.empty());
  ASSERT_EQ(r.collisions.size(), 1u);
  const double h = std::sqrt(0.21);
  EXPECT_EQ(r.collisions[0].kind, "edge-vertex");
  EXPECT_NEAR(r.collisions[0].tEnter, 1 - h, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 1 + h, kEps);
}

TEST(ContinuousValidator, BothWaitingIsVertexVertexAndKindIsTheKindAtEntry) {
  // B arrives next to A's resting place and stays: the overlap starts while B moves.
  Problem p = gridProblem(emptyGrid(6, 5), {{3, 2}, {1, 2}}, {{3, 2}, {2, 2}}, {0.5, 0.6});
  Plan plan{{{{0, at(p, 3, 2)}}, run(p, row(2, 1, 2), 0, 1)}};
  ValidationReport r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].kind, "edge-vertex");
  EXPECT_NEAR(r.collisions[0].tEnter, 0.9, kEps);  // distance 2 - t < 1.1
  EXPECT_EQ(r.collisions[0].tExit, kInf);

  // Starting next to each other: both waiting from the start.
  plan.paths[1] = {{0, at(p, 2, 2)}};
  p.agents[1].start = at(p, 2, 2);
  r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].kind, "vertex-vertex");
  EXPECT_EQ(r.collisions[0].tEnter, 0);
}

// Point agents keep the headway kPointHeadway (model/point_agents.hpp): at any point they
// share, their times there must be at least that far apart; exactly that far is valid.
TEST(ContinuousValidator, PointAgentsKeepTheHeadwayAtAJunction) {
  const double h = kPointHeadway;
  Problem p = gridProblem(emptyGrid(3, 3), {{0, 1}, {1, 0}}, {{2, 1}, {1, 2}}, {0, 0});
  Plan plan{{run(p, row(1, 0, 2), 0, 1), run(p, {{1, 0}, {1, 1}, {1, 2}}, 0, 1)}};
  ValidationReport r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);  // both at the junction at t = 1
  EXPECT_NEAR(r.collisions[0].tEnter, 1, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 1, kEps);
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");

  plan.paths[1] = run(p, {{1, 0}, {1, 1}, {1, 2}}, 0.5, 1);  // half the headway later
  r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_NEAR(r.collisions[0].tEnter, 1, kEps);  // the two passages of the junction
  EXPECT_NEAR(r.collisions[0].tExit, 1.5, kEps);

  plan.paths[1] = run(p, {{1, 0}, {1, 1}, {1, 2}}, h - 1e-6, 1);  // just short of it
  EXPECT_FALSE(validateTimedPlan(p, plan).valid);
  plan.paths[1] = run(p, {{1, 0}, {1, 1}, {1, 2}}, h, 1);  // exactly the headway
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);
  plan.paths[1] = run(p, {{1, 0}, {1, 1}, {1, 2}}, h - 1e-10, 1);  // within the tolerance
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);
}

TEST(ContinuousValidator, PointAgentsKeepTheHeadwayOnEdges) {
  // Swapping along one edge: they meet in its middle, whatever the delay below one traversal
  // plus the headway.
  Problem q = gridProblem(emptyGrid(2, 1), {{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}, {0, 0});
  Plan swap{{run(q, row(0, 0, 1), 0, 1), run(q, row(0, 1, 0), 0, 1)}};
  ValidationReport r = validateTimedPlan(q, swap);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_NEAR(r.collisions[0].tEnter, 0.5, kEps);
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");

  // Following along a row, agent 1 one cell behind agent 0 and starting `lead` after it
  // (agent 0 starting -lead after agent 1 when lead < 0): at every point of the row they share
  // their times differ by 1 + lead, so with h = 1 it is valid from lead = 0 on.
  static_assert(kPointHeadway == 1, "the cases below are worked out for a headway of 1");
  Problem f = gridProblem(emptyGrid(5, 1), {{1, 0}, {0, 0}}, {{4, 0}, {3, 0}}, {0, 0});
  for (auto [lead, valid] : {std::pair{0.0, true}, {0.5, true}, {-0.5, false}, {-1e-6, false}}) {
    Plan follow{{run(f, row(0, 1, 4), std::max(0.0, -lead), 1),
                 run(f, row(0, 0, 3), std::max(0.0, lead), 1)}};
    EXPECT_EQ(validateTimedPlan(f, follow).valid, valid) << lead;
  }
  // A faster follower closes in: at speed 1.25 it is at x at 0.8 x, the leader at x - 1, so
  // the gap 1 - 0.2 x falls below the headway at once.
  f.agents[1].speed = 1.25;
  Plan faster{{run(f, row(0, 1, 4), 0, 1), run(f, row(0, 0, 3), 0, 1.25)}};
  r = validateTimedPlan(f, faster);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.collisions[0].kind, "edge-edge");
}

TEST(ContinuousValidator, PointAgentsKeepTheHeadwayAtTargetsAndCrossings) {
  const double h = kPointHeadway;
  // Agent 0 passes (1, 0) at t = 1; agent 1 comes down from (1, 1) to rest there for ever,
  // so it may arrive there h after agent 0's passage, not sooner.
  Problem p = gridProblem(emptyGrid(3, 2), {{0, 0}, {1, 1}}, {{2, 0}, {1, 0}}, {0, 0});
  Plan plan{{run(p, row(0, 0, 2), 0, 1), run(p, {{1, 1}, {1, 0}}, h, 1)}};  // arrives at 1 + h
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);
  plan.paths[1] = run(p, {{1, 1}, {1, 0}}, h - 0.25, 1);  // arrives 0.25 too soon
  ValidationReport r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_NEAR(r.collisions[0].tEnter, 1, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 1 + h - 0.25, kEps);

  // Two points waiting on one vertex: from the later arrival for ever.
  Problem w = gridProblem(emptyGrid(2, 1), {{0, 0}, {1, 0}}, {{0, 0}, {0, 0}}, {0, 0});
  Plan same{{{{0, at(w, 0, 0)}}, {{0, at(w, 1, 0)}, {1, at(w, 0, 0)}}}};
  r = validateTimedPlan(w, same);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_NEAR(r.collisions[0].tEnter, 1, kEps);
  EXPECT_EQ(r.collisions[0].tExit, kInf);
  EXPECT_EQ(r.collisions[0].kind, "edge-vertex");

  // Diagonals of one cell cross at its centre, at no vertex: (0, 0) -> (1, 1) and
  // (1, 0) -> (0, 1) are there at sqrt2 / 2 after their starts.
  Problem x = gridProblem(emptyGrid(2, 2, 8), {{0, 0}, {1, 0}}, {{1, 1}, {0, 1}}, {0, 0});
  for (auto [delay, valid] : {std::pair{0.0, false}, {h - 1e-6, false}, {h, true}}) {
    Plan cross{{run(x, {{0, 0}, {1, 1}}, 0, 1), run(x, {{1, 0}, {0, 1}}, delay, 1)}};
    r = validateTimedPlan(x, cross);
    EXPECT_EQ(r.valid, valid) << delay;
    if (!valid) {
      ASSERT_EQ(r.collisions.size(), 1u);
      EXPECT_NEAR(r.collisions[0].tEnter, std::sqrt(0.5), kEps);
      EXPECT_NEAR(r.collisions[0].tExit, std::sqrt(0.5) + delay, kEps);
    }
  }
}

TEST(ContinuousValidator, SeparateCollisionsOfOnePairAreReportedSeparately) {
  // B passes A's resting place twice (there and back).
  Problem p = gridProblem(emptyGrid(5, 5), {{2, 2}, {0, 1}}, {{2, 2}, {0, 1}}, {0.6, 0.5});
  std::vector<Cell> there = row(1, 0, 4), back = row(1, 3, 0);
  there.insert(there.end(), back.begin(), back.end());
  Plan plan{{{{0, at(p, 2, 2)}}, run(p, there, 0, 1)}};
  ValidationReport r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 2u);
  const double h = std::sqrt(0.21);
  EXPECT_NEAR(r.collisions[0].tEnter, 2 - h, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 2 + h, kEps);
  EXPECT_NEAR(r.collisions[1].tEnter, 6 - h, kEps);
  EXPECT_NEAR(r.collisions[1].tExit, 6 + h, kEps);
}

// ---- Closed form against dense sampling ----

namespace {

Point lerp(const MovingDisc& m, double t) {
  if (m.from.x == m.to.x && m.from.y == m.to.y) return m.from;
  const double s = (t - m.t0) / (m.t1 - m.t0);
  return Point{m.from.x + s * (m.to.x - m.from.x), m.from.y + s * (m.to.y - m.from.y), 0};
}

}  // namespace

TEST(DiscCollision, ClosedFormAgreesWithDenseSampling) {
  std::mt19937 rng(20260513);
  std::uniform_real_distribution<double> coord(0, 4), start(0, 2), dur(0.2, 3), rad(0, 0.8);
  std::bernoulli_distribution wait(0.2);
  int colliding = 0, free = 0;
  for (int pair = 0; pair < 300; ++pair) {
    MovingDisc m[2];
    for (MovingDisc& x : m) {
      x.t0 = start(rng);
      x.t1 = x.t0 + dur(rng);
      x.from = Point{coord(rng), coord(rng), 0};
      x.to = wait(rng) ? x.from : Point{coord(rng), coord(rng), 0};
      x.radius = rad(rng);
    }
    m[1].radius += 0.05;  // never two points: their collisions are instants
    const double lo = std::max(m[0].t0, m[1].t0), hi = std::min(m[0].t1, m[1].t1);
    const std::optional<OverlapTimes> got = discCollisionInterval(m[0], m[1]);
    if (lo > hi) {
      EXPECT_FALSE(got);
      continue;
    }
    const int samples = 10000;
    const double step = (hi - lo) / (samples - 1);
    const double R = m[0].radius + m[1].radius;
    bool sawOverlap = false;
    for (int k = 0; k < samples; ++k) {
      const double t = lo + k * step;
      const Point a = lerp(m[0], t), b = lerp(m[1], t);
      const bool overlap = std::hypot(a.x - b.x, a.y - b.y) < R;
      sawOverlap |= overlap;
      if (overlap) {
        ASSERT_TRUE(got) << "pair " << pair << " overlaps at t = " << t;
        EXPECT_GE(t, got->enter - step) << "pair " << pair;
        EXPECT_LE(t, got->exit + step) << "pair " << pair;
      } else if (got) {
        EXPECT_FALSE(t > got->enter + step && t < got->exit - step)
            << "pair " << pair << " has no overlap at t = " << t;
      }
    }
    if (got) {
      EXPECT_GE(got->enter, lo);
      EXPECT_LE(got->exit, hi);
      if (got->exit - got->enter > 2 * step) {
        EXPECT_TRUE(sawOverlap) << "pair " << pair;
      }
    }
    (got ? colliding : free)++;
  }
  // The random set exercises both outcomes.
  EXPECT_GT(colliding, 50);
  EXPECT_GT(free, 50);
}

TEST(DiscCollision, WaitUntilInfinity) {
  MovingDisc rest{2, kInf, {0, 0, 0}, {0, 0, 0}, 0.5};
  MovingDisc pass{0, 4, {-2, 0.5, 0}, {2, 0.5, 0}, 0.5};  // x = t - 2 at y = 0.5
  std::optional<OverlapTimes> got = discCollisionInterval(rest, pass);
  ASSERT_TRUE(got);
  // x^2 + 0.25 < 1 for |x| < sqrt(0.75), clipped to the window start t = 2.
  EXPECT_NEAR(got->enter, 2, kEps);
  EXPECT_NEAR(got->exit, 2 + std::sqrt(0.75), kEps);
}

// Regression: the depth test must use the closest approach within the shared window. Here the
// lines of motion pass through each other only after the window ends; within it the discs
// come no deeper than 1e-10 (below the 1e-9 tolerance), which is not a collision.
TEST(DiscCollision, DepthIsMeasuredWithinTheWindow) {
  const double r = 0.5;
  MovingDisc mover{0, 1, {0, 0, 0}, {1, 0, 0}, r};
  MovingDisc shallow{0, 1, {1 + 2 * r - 1e-10, 0, 0}, {1 + 2 * r - 1e-10, 0, 0}, r};
  EXPECT_FALSE(discCollisionInterval(mover, shallow));
  // Both moving: they approach head-on and the window ends just before a 1e-10 overlap.
  MovingDisc left{3, 4, {0, 0, 0}, {1, 0, 0}, r};
  MovingDisc right{3, 4, {3 - 1e-10, 0, 0}, {2, 0, 0}, r};
  EXPECT_FALSE(discCollisionInterval(left, right));
  // A deeper overlap at the window's end (1e-6) is still reported, from its entry to the end.
  MovingDisc deep{0, 1, {1 + 2 * r - 1e-6, 0, 0}, {1 + 2 * r - 1e-6, 0, 0}, r};
  std::optional<OverlapTimes> got = discCollisionInterval(mover, deep);
  ASSERT_TRUE(got);
  EXPECT_NEAR(got->enter, 1 - 1e-6, 1e-9);
  EXPECT_EQ(got->exit, 1);
}

TEST(DiscCollision, SegmentBoxDistance) {
  const Point lo{0.5, -0.5, 0}, hi{1.5, 0.5, 0};
  EXPECT_NEAR(segmentBoxDistance({0, 0, 0}, {0, 2, 0}, lo, hi), 0.5, kEps);
  EXPECT_NEAR(segmentBoxDistance({0, 0, 0}, {1, 2, 0}, lo, hi), 0.5 / std::sqrt(5.0), kEps);
  EXPECT_EQ(segmentBoxDistance({0, 0, 0}, {2, 0, 0}, lo, hi), 0);
  EXPECT_EQ(segmentBoxDistance({1, 0, 0}, {1, 0, 0}, lo, hi), 0);
  EXPECT_NEAR(segmentBoxDistance({3, 3, 0}, {3, 3, 0}, lo, hi), std::hypot(1.5, 2.5), kEps);
}

// ---- Path errors ----

TEST(ContinuousValidator, WrongDurationIsAnError) {
  Problem p = gridProblem(emptyGrid(3, 1), {{0, 0}}, {{2, 0}}, {0});
  Plan plan{{{{0, at(p, 0, 0)}, {1, at(p, 1, 0)}, {3, at(p, 2, 0)}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(hasErrorContaining(r, "takes 2")) << r.errors[0];

  plan.paths[0][2].t = 2 + 1e-9;  // within the tolerance
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);

  p.agents[0].speed = 0.5;  // now every edge takes 2
  plan.paths[0] = {{0, at(p, 0, 0)}, {2, at(p, 1, 0)}, {4, at(p, 2, 0)}};
  r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR(r.soc, 4, kEps);
  EXPECT_NEAR(r.fuel, 2, kEps);
}

TEST(ContinuousValidator, AnEdgeThatNoFiniteTimeTraversesIsAnError) {
  // Points this far apart are an infinite distance apart in doubles: no move along the edge
  // takes its weight / speed, however long it lasts.
  auto g = std::make_shared<Graph>(2);
  g->addVertex({0, 0, 0});
  g->addVertex({1e308, -1e308, 0});
  g->addEdge(0, 1);
  ASSERT_TRUE(std::isinf(*g->edgeWeight(0, 1)));
  std::vector<Agent> agents(1);
  agents[0].start = 0;
  agents[0].goal = 1;
  agents[0].radius = 0.5;
  const Problem p = makeGraphProblem(g, agents);
  const ValidationReport r = validateTimedPlan(p, Plan{{{{0, 0}, {1e308, 1}}}});
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(hasErrorContaining(r, "takes 1e+308, but the edge (weight inf) takes inf"))
      << (r.errors.empty() ? "" : r.errors[0]);
}

TEST(ContinuousValidator, NonEdgeMoveIsAnError) {
  Problem p = gridProblem(emptyGrid(2, 2, 4), {{0, 0}}, {{1, 1}}, {0});
  Plan plan{{{{0, at(p, 0, 0)}, {std::sqrt(2.0), at(p, 1, 1)}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(hasErrorContaining(r, "not an edge")) << (r.errors.empty() ? "" : r.errors[0]);

  Problem q = gridProblem(emptyGrid(2, 2, 8), {{0, 0}}, {{1, 1}}, {0});
  EXPECT_TRUE(validateTimedPlan(q, plan).valid);
}

TEST(ContinuousValidator, WideDiscWaitingNextToBlockedCell) {
  Problem p = gridProblem(emptyGrid(3, 3, 4, {{2, 1}}), {{1, 1}}, {{1, 1}}, {0.6});
  Plan plan{{{{0, at(p, 1, 1)}, {5, at(p, 1, 1)}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(hasErrorContaining(r, "overlaps blocked cell (2, 1)"))
      << (r.errors.empty() ? "" : r.errors[0]);
  p.agents[0].radius = 0.5;  // touches the blocked cell: allowed
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);
}

TEST(ContinuousValidator, MoveCuttingNearBlockedCorner) {
  // Knight move (0,0) -> (1,2) of the 16-neighbourhood passes the corner (0.5, 0.5) of the
  // blocked cell (1, 0) at distance 0.5 / sqrt(5) = 0.224: the edge exists (the segment does
  // not meet the cell), but a disc of radius 0.4 sweeps into it.
  Problem p = gridProblem(emptyGrid(3, 3, 16, {{1, 0}}), {{0, 0}}, {{1, 2}}, {0.4});
  ASSERT_TRUE(p.g().hasEdge(at(p, 0, 0), at(p, 1, 2)));
  Plan plan{{{{0, at(p, 0, 0)}, {std::sqrt(5.0), at(p, 1, 2)}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(hasErrorContaining(r, "sweeps its disc of radius 0.4 over blocked cell (1, 0)"))
      << (r.errors.empty() ? "" : r.errors[0]);
  p.agents[0].radius = 0.2;
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);

  // A diagonal move of the 8-neighbourhood stays sqrt(0.5) from the blocked cell (3, 1).
  Problem q = gridProblem(emptyGrid(5, 5, 8, {{3, 1}}), {{1, 1}}, {{2, 2}}, {0.4});
  Plan diag{{{{0, at(q, 1, 1)}, {std::sqrt(2.0), at(q, 2, 2)}}}};
  EXPECT_TRUE(validateTimedPlan(q, diag).valid);
  q.agents[0].radius = 0.75;
  EXPECT_TRUE(hasErrorContaining(validateTimedPlan(q, diag), "over blocked cell (3, 1)"));
}

TEST(ContinuousValidator, StructuralPathErrors) {
  Problem p = gridProblem(emptyGrid(3, 1), {{0, 0}, {2, 0}}, {{1, 0}, {2, 0}}, {0, 0});
  const VertexId a = at(p, 0, 0), b = at(p, 1, 0), c = at(p, 2, 0);
  auto errorsOf = [&](Plan plan) { return validateTimedPlan(p, plan); };
  EXPECT_TRUE(hasErrorContaining(errorsOf(Plan{{{}, {{0, c}}}}), "agent 0: path is empty"));
  EXPECT_TRUE(hasErrorContaining(errorsOf(Plan{{{{0, a}, {1, b}}}}), "plan has 1 paths"));
  EXPECT_TRUE(hasErrorContaining(errorsOf(Plan{{{{0.5, a}, {1.5, b}}, {{0, c}}}}), "not at t = 0"));
  EXPECT_TRUE(hasErrorContaining(errorsOf(Plan{{{{0, b}}, {{0, c}}}}), "does not start"));
  EXPECT_TRUE(hasErrorContaining(errorsOf(Plan{{{{0, a}}, {{0, c}}}}), "does not end"));
  EXPECT_TRUE(
      hasErrorContaining(errorsOf(Plan{{{{0, a}, {2, a}, {1, b}}, {{0, c}}}}), "earlier than"));
  EXPECT_TRUE(
      hasErrorContaining(errorsOf(Plan{{{{0, a}, {1, 99}}, {{0, c}}}}), "99 is not a vertex"));
  ValidationReport ok = errorsOf(Plan{{{{0, a}, {3, a}, {4, b}}, {{0, c}}}});
  EXPECT_TRUE(ok.valid);
  EXPECT_NEAR(ok.soc, 4, kEps);
  EXPECT_NEAR(ok.makespan, 4, kEps);
}

TEST(ContinuousValidator, ArrivalIsTheFinalArrival) {
  Problem p = gridProblem(emptyGrid(3, 1), {{0, 0}}, {{1, 0}}, {0});
  const VertexId a = at(p, 0, 0), b = at(p, 1, 0), c = at(p, 2, 0);
  // Reaches the target at t = 1, leaves, comes back at t = 3 and waits until t = 5.
  Plan plan{{{{0, a}, {1, b}, {2, c}, {3, b}, {5, b}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR(r.soc, 3, kEps);
  EXPECT_NEAR(r.fuel, 3, kEps);
}

TEST(ContinuousValidator, DisappearAtTargetEndsTheAgent) {
  Problem p = gridProblem(emptyGrid(3, 1), {{0, 0}, {2, 0}}, {{1, 0}, {2, 0}}, {0, 0});
  p.rules.atTarget = AtTarget::Disappear;
  const VertexId a = at(p, 0, 0), b = at(p, 1, 0), c = at(p, 2, 0);
  // Agent 0 arrives at b at t = 1; agent 1 visits b at t = 2 and returns to its target.
  Plan plan{{{{0, a}, {1, b}}, {{0, c}, {1, c}, {2, b}, {3, c}}}};
  EXPECT_TRUE(validateTimedPlan(p, plan).valid);  // agent 0 is gone from t = 1 on
  p.rules.atTarget = AtTarget::Stay;
  ValidationReport r = validateTimedPlan(p, plan);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_NEAR(r.collisions[0].tEnter, 2, kEps);
  EXPECT_NEAR(r.collisions[0].tExit, 2, kEps);
  EXPECT_EQ(r.collisions[0].kind, "edge-vertex");
}

TEST(ContinuousValidator, HundredAgentsWithLongPlans) {
  // 100 lanes one unit apart; each agent shuttles 800 times along its lane. Radius 0.5:
  // neighbours touch and never collide, until a disc is added between two lanes.
  auto g = std::make_shared<Graph>(2);
  std::vector<Agent> agents;
  Plan plan;
  for (int i = 0; i < 100; ++i) {
    const double y = i;
    const VertexId u = g->addVertex(Point{0, y, 0}), v = g->addVertex(Point{1, y, 0});
    g->addEdge(u, v);
    g->addEdge(v, u);
    agents.push_back(Agent{u, u, 0.5, 1});
    TimedPath path;
    for (int k = 0; k <= 800; ++k) path.push_back({double(k), k % 2 ? v : u});
    plan.paths.push_back(path);
  }
  Problem p = makeGraphProblem(g, agents);
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_TRUE(r.valid) << r.collisions.size();

  g->addVertex(Point{0, 56.5, 0});  // a new lane between 56 and 57, run in phase
  g->addVertex(Point{1, 56.5, 0});
  g->addEdge(200, 201);
  g->addEdge(201, 200);
  p.agents.push_back(Agent{200, 200, 0.1, 1});
  TimedPath extra;
  for (int k = 0; k <= 800; ++k) extra.push_back({double(k), k % 2 ? 201 : 200});
  plan.paths.push_back(extra);
  r = validateTimedPlan(p, plan);
  // The new disc overlaps lanes 56 and 57 all the time (distance 0.5 < 0.6).
  ASSERT_EQ(r.collisions.size(), 2u);
  EXPECT_EQ(r.collisions[0].agents, (std::vector<int>{56, 100}));
  EXPECT_EQ(r.collisions[1].agents, (std::vector<int>{57, 100}));
  EXPECT_EQ(r.collisions[0].tExit, kInf);
}

namespace {

// Position of agent i at time t by direct interpolation of its waypoints (stays at the end).
Point positionAt(const Problem& p, const TimedPath& path, double t) {
  if (t >= path.back().t) return p.g().position(path.back().v);
  size_t k = 1;
  while (path[k].t <= t) ++k;
  const Point& a = p.g().position(path[k - 1].v);
  const Point& b = p.g().position(path[k].v);
  const double s = (t - path[k - 1].t) / (path[k].t - path[k - 1].t);
  return Point{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), 0};
}

}  // namespace

TEST(ContinuousValidator, WholePlansAgreeWithDenseSampling) {
  // Random walks with random waits, radii and speeds on an empty 8-neighbour grid: the union
  // of the reported collision intervals of each pair is the sampled overlap set (up to the
  // sample step), so merging across segments and the broad phase lose nothing.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.1, 0.5), speed(0.5, 2), waitTime(0, 1.5);
  auto grid = emptyGrid(6, 6, 8);
  int collisions = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Agent> agents;
    Plan plan;
    double horizon = 0;
    for (int i = 0; i < 4; ++i) {
      Agent a;
      a.radius = radius(rng);
      a.speed = speed(rng);
      VertexId v = std::uniform_int_distribution<int>(0, grid->graph().numVertices() - 1)(rng);
      a.start = v;
      TimedPath path{{0, v}};
      for (int step = 0; step < 12; ++step) {
        if (rng() % 4 == 0) {
          path.push_back({path.back().t + waitTime(rng), v});
          continue;
        }
        const auto& out = grid->graph().neighbors(v);
        const Edge e = out[rng() % out.size()];
        path.push_back({path.back().t + e.weight / a.speed, e.to});
        v = e.to;
      }
      a.goal = v;
      horizon = std::max(horizon, path.back().t);
      agents.push_back(a);
      plan.paths.push_back(path);
    }
    Problem p = makeGridProblem(grid, agents);
    const ValidationReport r = validateTimedPlan(p, plan);
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    collisions += static_cast<int>(r.collisions.size());
    const int samples = 20000;
    const double step = (horizon + 1) / samples;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        std::vector<OverlapTimes> mine;
        for (const CollisionReport& c : r.collisions)
          if (c.agents == std::vector<int>{i, j}) mine.push_back({c.tEnter, c.tExit});
        for (size_t k = 1; k < mine.size(); ++k)  // separate and in time order
          EXPECT_GT(mine[k].enter, mine[k - 1].exit);
        const double R = agents[i].radius + agents[j].radius;
        for (int k = 0; k <= samples; ++k) {
          const double t = k * step;
          const Point a = positionAt(p, plan.paths[i], t), b = positionAt(p, plan.paths[j], t);
          const bool overlap = std::hypot(a.x - b.x, a.y - b.y) < R;
          bool near = false, deep = false;  // within an interval (with / without slack)
          for (const OverlapTimes& c : mine) {
            near |= t >= c.enter - step && t <= c.exit + step;
            deep |= t > c.enter + step && t < c.exit - step;
          }
          if (overlap) {
            EXPECT_TRUE(near) << "trial " << trial << " agents " << i << "," << j << " t " << t;
          } else {
            EXPECT_FALSE(deep) << "trial " << trial << " agents " << i << "," << j << " t " << t;
          }
        }
      }
  }
  EXPECT_GT(collisions, 10);  // the random plans do collide
}

TEST(ContinuousValidator, AgentWithoutValidSourceIsAnErrorNotACrash) {
  Problem p = gridProblem(emptyGrid(2, 1), {{0, 0}}, {{1, 0}}, {0});
  p.agents[0].start = kNoVertex;
  p.agents[0].speed = 0;
  Plan plan{{{{0, at(p, 0, 0)}, {1, at(p, 1, 0)}}}};
  ValidationReport r = validateTimedPlan(p, plan);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(hasErrorContaining(r, "speed 0 is not a positive number"));
  p.agents[0].speed = 1;
  r = validateTimedPlan(p, plan);
  EXPECT_TRUE(hasErrorContaining(r, "does not start at its source vertex -1 (not in the graph)"))
      << r.errors[0];
}
