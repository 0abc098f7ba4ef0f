#include "process_exit.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace mapf::cli {

namespace {
std::vector<std::shared_ptr<void>>& kept() {
  static std::vector<std::shared_ptr<void>> objects;
  return objects;
}
}  // namespace

void keepUntilExit(std::shared_ptr<void> object) { kept().push_back(std::move(object)); }

void exitWithoutCleanup(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace mapf::cli
