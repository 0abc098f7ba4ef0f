#include <mapf/solvers/builtin_solvers.hpp>

#include <mapf/solvers/cbs.hpp>
#include <mapf/solvers/cbsh.hpp>
#include <mapf/solvers/ccbs.hpp>
#include <mapf/solvers/icbs.hpp>
#include <mapf/solvers/icts.hpp>
#include <mapf/solvers/joint_state_search.hpp>
#include <mapf/solvers/prioritized.hpp>
#include <mapf/solvers/sipp_lns.hpp>
#include <mapf/solvers/sipp_pp.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

// Each solver's file defines its own registration function; they are listed here once.
void registerBuiltinSolvers() {
  static bool done = false;
  if (done) return;
  done = true;
  registerCbs();
  registerPrioritized();
  registerJointState();
  registerCcbs();
  registerIcbs();
  registerCbsh();
  registerIcts();
  registerSippPp();
  registerSippLns();
}

}  // namespace mapf
