#include <gtest/gtest.h>

#include <mapf/model/rules.hpp>

using namespace mapf;

TEST(Rules, DefaultIsIcbsSetting) {
  Rules r;
  EXPECT_EQ(r.forbidden.toString(), "vertex,edge,swapping");
  EXPECT_EQ(r.atTarget, AtTarget::Stay);
  EXPECT_EQ(r.objective, Objective::SumOfCosts);
}

TEST(Rules, DominanceClosure) {
  EXPECT_EQ(ConflictSet::parse("following").toString(), "following,cycle,swapping");
  EXPECT_EQ(ConflictSet::parse("cycle").toString(), "cycle,swapping");
  EXPECT_EQ(ConflictSet::parse("vertex").toString(), "vertex,edge");
  EXPECT_EQ(ConflictSet::parse("edge").toString(), "edge");
  EXPECT_EQ(ConflictSet::parse("swapping").toString(), "swapping");
  EXPECT_EQ(ConflictSet::parse("vertex, following").toString(),
            "vertex,edge,following,cycle,swapping");
  EXPECT_THROW(ConflictSet::parse("vertx"), std::invalid_argument);
}
