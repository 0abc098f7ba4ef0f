#pragma once
// Runs the `mapf` binary from tests and captures its exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace mapf::testing {

struct ToolRun {
  int exitCode = -1;
  std::string out, err;
};

inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `mapf ARGS` from the repository root; ARGS is passed to the shell as written.
/// The captured output goes to files named by the process id as well as TAG: ctest runs
/// tests in parallel processes that share the temporary folder.
inline ToolRun runTool(const std::string& args, const std::string& tag = "run") {
  const std::string base = ::testing::TempDir() + "mapf_tool_" + std::to_string(::getpid()) +
                           "_" + tag;
  const std::string cmd = std::string("cd ") + MAPF_SOURCE_DIR + " && " + MAPF_BINARY + " " +
                          args + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  ToolRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readWholeFile(base + ".out");
  r.err = readWholeFile(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace mapf::testing
