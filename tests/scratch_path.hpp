#pragma once
// A path in the temporary folder that no other test process uses: ctest runs the tests of
// one binary in parallel processes that share that folder, so names carry the process id.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

namespace mapf::testing {

inline std::string scratchPath(const std::string& name) {
  return ::testing::TempDir() + "mapf_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace mapf::testing
