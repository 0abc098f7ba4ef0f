#pragma once
// How the mapf tool ends: once its output is written, the process exits without destroying
// what a command built. Freeing a solver's search (millions of nodes, one allocation each)
// takes up to seconds after the result is printed; the operating system reclaims the memory
// at once. The library itself always frees its memory (solvers free their last search when
// destroyed); only the tool skips that, at exit.
#include <memory>

namespace mapf::cli {

/// Keeps `object` alive until the process ends (it is not destroyed when main() ends with
/// exitWithoutCleanup; a normal exit destroys it with the other static objects).
void keepUntilExit(std::shared_ptr<void> object);

/// Flushes stdout and stderr and ends the process with `code`, without running destructors
/// or exit handlers.
[[noreturn]] void exitWithoutCleanup(int code);

}  // namespace mapf::cli
