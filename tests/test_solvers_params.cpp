// Solver parameters are checked when they are set: every parameter of every solver refuses
// values outside what it declares (with a message naming the parameter, the value and what
// it accepts), before anything is solved.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include <mapf/api/solve.hpp>
#include <mapf/solvers/param_domain.hpp>
#include "tiny_grids.hpp"

using namespace mapf;

namespace {

// The message of the std::invalid_argument that setting key=value throws, or "" if none.
std::string refusal(const std::string& solver, const std::string& key, const std::string& value) {
  try {
    makeSolver(solver, {{key, value}});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SolverParams, EveryParameterRefusesValuesItDoesNotDeclare) {
  int checked = 0;
  for (const SolverInfo& s : solvers())
    for (const ParamSpec& p : s.params) {
      EXPECT_EQ(refusal(s.name, p.name, p.defaultValue), "") << s.name << " " << p.name;
      ASSERT_FALSE(p.accepts.empty()) << s.name << " " << p.name;
      for (const std::string bad : {"", "maybe", "abc", "nan", "inf", "-5", "1e400", "on\n"}) {
        const std::string why = refusal(s.name, p.name, bad);
        EXPECT_NE(why, "") << s.name << " accepts " << p.name << "='" << bad << "'";
        EXPECT_NE(why.find(p.name), std::string::npos) << why;
        EXPECT_NE(why.find(p.accepts), std::string::npos) << why;
        EXPECT_EQ(why.find('\n'), std::string::npos) << why;
        ++checked;
      }
    }
  EXPECT_GT(checked, 100);
}

TEST(SolverParams, TheIssuesBadValuesAreRefusedBeforeSolving) {
  const Problem p = test::gridProblem({"A.a", "B.b"});
  const std::pair<const char*, SolverParams> cases[] = {
      {"pp", {{"seed", "abc"}}},          {"pp", {{"seed", "2.5"}}},
      {"pp", {{"order", "backwards"}}},   {"cbsh", {{"heuristic", "xyz"}}},
      {"cbsh", {{"wdg_budget", "-1"}}},   {"cbsh", {{"wdg_budget", "1e7"}}},
      {"joint-astar", {{"max_states", "-5"}}}, {"joint-astar", {{"max_states", "0"}}},
      {"ccbs", {{"cardinal", "maybe"}}},  {"ccbs", {{"precision", "nan"}}},
      {"ccbs", {{"precision", "-1"}}},    {"icbs", {{"rectangle", "diagonal"}}},
  };
  for (const auto& [solver, params] : cases) {
    const auto& [key, value] = *params.begin();
    try {
      solve(p, solver, 5, params);
      ADD_FAILURE() << solver << " took " << key << "=" << value;
    } catch (const std::invalid_argument& e) {
      const std::string why = e.what();
      EXPECT_NE(why.find("parameter " + key), std::string::npos) << why;
      EXPECT_NE(why.find("'" + value + "'"), std::string::npos) << why;
    }
  }
}

TEST(SolverParams, TheValuesEachKindAccepts) {
  const Problem p = test::gridProblem({"A.a", "B.b"});
  for (const std::pair<const char*, SolverParams>& ok : {
           std::pair<const char*, SolverParams>{"pp", {{"order", "random"}, {"seed", "7"}}},
           {"pp", {{"order", "random"}, {"seed", "1e3"}}},
           {"cbsh", {{"heuristic", "cg"}, {"wdg_budget", "4.0"}, {"triples", "false"}}},
           {"icbs", {{"rectangle", "generalized"}, {"bypass", "no"}}},
           {"icbs", {{"rectangle", "start-goal"}, {"target", "1"}}},
           {"joint-astar", {{"max_states", "1000"}}},
           {"ccbs", {{"precision", "0.001"}, {"cardinal", "yes"}}}})
    EXPECT_EQ(solve(p, ok.first, 10, ok.second).status, SolveStatus::Solved) << ok.first;
}

TEST(SolverParams, DomainsInWords) {
  EXPECT_EQ(ParamDomain::onOff().describe(), "on or off");
  EXPECT_EQ(ParamDomain::oneOf({"cg", "dg", "wdg"}).describe(), "cg, dg or wdg");
  EXPECT_EQ(ParamDomain::oneOf({"generalized"}, true).describe(), "on, off or generalized");
  EXPECT_EQ(ParamDomain::integer(0, 9007199254740992.0).describe(),
            "an integer from 0 to 9007199254740992");
  EXPECT_EQ(ParamDomain::real(0, std::numeric_limits<double>::infinity()).describe(), "a finite number >= 0");
  EXPECT_TRUE(ParamDomain::integer(1, 10).accepts("1e1"));
  EXPECT_FALSE(ParamDomain::integer(1, 10).accepts("11"));
  EXPECT_FALSE(ParamDomain::integer(1, 10).accepts("0x5"));
}
