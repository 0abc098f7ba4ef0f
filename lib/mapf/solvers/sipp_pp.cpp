#include <mapf/solvers/sipp_pp.hpp>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include <mapf/solvers/sipp_pp_search.hpp>

namespace mapf {

namespace {

SippPpOrder orderOf(const std::string& v) {
  if (v == "given") return SippPpOrder::Given;
  if (v == "longest-first") return SippPpOrder::LongestFirst;
  if (v == "random") return SippPpOrder::Random;
  return SippPpOrder::ShortestFirst;
}

class SippPpSolver : public Solver {
 public:
  SippPpSolver() {
    declareParam("order", "shortest-first",
                 ParamDomain::oneOf({"given", "shortest-first", "longest-first", "random"}),
                 "priority order: given (agent 0 first), shortest-first or longest-first (by "
                 "single-agent shortest time), random (from seed)");
    declareParam("seed", "0", ParamDomain::integer(0, 9007199254740992.0),  // 2^53: exact
                 "seed of the random order and of the restarts' orders");
    declareParam("restarts", "on", ParamDomain::onOff(),
                 "when an order fails, plan again in new random orders (the agents that failed "
                 "first) until the time limit");
  }
  std::string name() const override { return "sipp-pp"; }
  std::string description() const override {
    return "prioritized planning in continuous time: each agent by SIPP around the exact "
           "reservations of the earlier ones (discs of any radius and speed, point agents, "
           "shapes with the geometry module); fast, suboptimal, incomplete";
  }
  bool optimal() const override { return false; }

  SolveResult solve(const Problem& problem, const Deadline& deadline) override {
    SippPpOptions o;  // (the values were checked when they were set)
    o.order = orderOf(param("order"));
    o.restarts = boolParam("restarts");
    o.seed = static_cast<unsigned long long>(doubleParam("seed"));
    if (std::string why = sippPpRefusal(problem, "sipp-pp"); !why.empty()) return mapf::refusal(why);
    const auto t0 = std::chrono::steady_clock::now();
    SolveResult res = keep(std::make_unique<SippPpSearch>(problem, o, deadline)).run();
    res.stats.runtimeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

};

}  // namespace

void registerSippPp() {
  registerSolver("sipp-pp", [] { return std::make_unique<SippPpSolver>(); });
}

}  // namespace mapf
