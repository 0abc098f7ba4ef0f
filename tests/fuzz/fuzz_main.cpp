// One libFuzzer executable per target: compiled once per target with MAPF_FUZZ_TARGET set
// to its name (tests/fuzz/CMakeLists.txt). A breach of the bad-input contract aborts, which
// libFuzzer reports as a crash and saves the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"

namespace {
const mapf::fuzz::Target* target = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  target = mapf::fuzz::findTarget(MAPF_FUZZ_TARGET);
  if (!target) {
    std::fprintf(stderr, "fuzz: no target named %s in fuzz_targets.hpp\n", MAPF_FUZZ_TARGET);
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    target->run(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const mapf::fuzz::ContractBreach& e) {
    std::fprintf(stderr, "fuzz %s: %s\n", target->name, e.what());
    std::abort();
  }
  return 0;
}
