// Every plan mapf::solve returns has passed the independent validator: a solver's plan that
// collides, leaves the graph or misstates its costs comes back as status error.
#include <gtest/gtest.h>

#include <mapf/mapf.hpp>

namespace {

// A 1x3 corridor a-b-c.
struct Corridor {
  std::shared_ptr<const mapf::Grid> grid =
      std::make_shared<const mapf::Grid>(mapf::GridMap(3, 1), 4);
  mapf::VertexId a = grid->vertexAt(0, 0), b = grid->vertexAt(1, 0), c = grid->vertexAt(2, 0);
};

mapf::SolveResult solvedWith(mapf::Plan plan, mapf::PlanCosts costs) {
  mapf::SolveResult r;
  r.status = mapf::SolveStatus::Solved;
  r.plan = std::move(plan);
  r.costs = costs;
  return r;
}

}  // namespace

TEST(ApiConfirm, APlanTheValidatorRejectsBecomesAnError) {
  const Corridor k;
  const mapf::Problem p = mapf::makeGridProblem(k.grid, {{k.a, k.b}, {k.b, k.a}});
  mapf::Plan swap;
  swap.paths = {{{0, k.a}, {1, k.b}}, {{0, k.b}, {1, k.a}}};
  mapf::SolveResult r = solvedWith(swap, {2, 1, 2});
  mapf::confirmWithValidator(r, mapf::validate(p, swap));
  EXPECT_EQ(r.status, mapf::SolveStatus::Error);
  EXPECT_FALSE(r.validated);
  EXPECT_NE(r.message.find("the validator rejects the solver's plan"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("swapping conflict at step 1: agents 0, 1"), std::string::npos) << r.message;
}

TEST(ApiConfirm, CostsOtherThanTheValidatorsAreAnError) {
  const Corridor k;
  const mapf::Problem p = mapf::makeGridProblem(k.grid, {{k.a, k.c}});
  mapf::Plan plan;
  plan.paths = {{{0, k.a}, {1, k.b}, {2, k.c}}};
  mapf::SolveResult right = solvedWith(plan, {2, 2, 2});
  mapf::confirmWithValidator(right, mapf::validate(p, plan));
  EXPECT_EQ(right.status, mapf::SolveStatus::Solved) << right.message;
  EXPECT_TRUE(right.validated);
  mapf::SolveResult wrong = solvedWith(plan, {1, 2, 2});
  mapf::confirmWithValidator(wrong, mapf::validate(p, plan));
  EXPECT_EQ(wrong.status, mapf::SolveStatus::Error);
  EXPECT_NE(wrong.message.find("the solver reports soc 1, the validator computes 2"),
            std::string::npos)
      << wrong.message;
}

TEST(ApiConfirm, ResultsThatAreNotSolvedAreLeftAlone) {
  const Corridor k;
  const mapf::Problem p = mapf::makeGridProblem(k.grid, {{k.a, k.c}});
  mapf::SolveResult timeout;
  timeout.status = mapf::SolveStatus::Timeout;
  mapf::confirmWithValidator(timeout, mapf::validate(p, mapf::Plan{}));
  EXPECT_EQ(timeout.status, mapf::SolveStatus::Timeout);
  EXPECT_TRUE(timeout.message.empty());
}

TEST(ApiConfirm, SolveReturnsValidatedPlans) {
  const std::string dir = std::string(MAPF_SOURCE_DIR) + "/data/";
  const mapf::Problem p = mapf::loadGridProblem(dir + "maps/empty-8-8.map",
                                                dir + "scen/empty-8-8-random-1.scen", 5);
  for (const std::string solver : {"cbs", "cbsh", "icts", "pp", "ccbs"}) {
    const mapf::SolveResult r = mapf::solve(p, solver, 10);
    ASSERT_EQ(r.status, mapf::SolveStatus::Solved) << solver << ": " << r.message;
    EXPECT_TRUE(r.validated) << solver;
  }
  // A solver called directly is not held to the validator: its result says so.
  auto cbs = mapf::makeSolver("cbs", {});
  const mapf::SolveResult direct = mapf::runSolver(*cbs, p, mapf::Deadline::in(10));
  EXPECT_EQ(direct.status, mapf::SolveStatus::Solved);
  EXPECT_FALSE(direct.validated);
}
