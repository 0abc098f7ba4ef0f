// The mapf tool's limits: input files that never end are refused, --memory-limit, and the
// process ends as soon as its result is written (it does not free a large search first).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tool_runner.hpp"
#include "scratch_path.hpp"

using mapf::testing::runTool;

namespace {

std::string tempPath(const std::string& name) { return mapf::testing::scratchPath(name); }

void expectRefused(const std::string& args, const std::string& file, const std::string& why) {
  const auto r = runTool(args, "refused");
  EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out << r.err;
  EXPECT_NE(r.err.find(file + ": " + why), std::string::npos) << args << "\n" << r.err;
}

const std::string kMap = "data/maps/empty-8-8.map";
const std::string kScen = "data/scen/empty-8-8-random-1.scen";

}  // namespace

TEST(ToolLimits, DevicesThatNeverEndAreRefused) {
  const std::string dev = "not a regular file but a device";
  expectRefused("solve --instance /dev/zero", "/dev/zero", dev);
  expectRefused("solve -m /dev/zero -a " + kScen, "/dev/zero", dev);
  expectRefused("solve -m " + kMap + " -a /dev/zero", "/dev/zero", dev);
  expectRefused("solve --scene /dev/zero -s ccbs", "/dev/zero", dev);
  expectRefused("solve --roadmap /dev/zero --tasks tests/data/ccbs/task_small.xml -s ccbs",
                "/dev/zero", dev);
  expectRefused("solve --ccbs-map /dev/zero --ccbs-task tests/data/ccbs/task_small.xml",
                "/dev/zero", dev);
  expectRefused("validate -m " + kMap + " -a " + kScen + " -k 2 --plan /dev/zero", "/dev/zero",
                dev);
  expectRefused("solve -m " + kMap + " -a /dev/urandom", "/dev/urandom", dev);
}

TEST(ToolLimits, FilesLargerThanOneGibibyteAreRefusedUnread) {
  // A sparse file: its size is 1 GiB + 1 byte, none of it on disk.
  const std::string big = tempPath("big.json");
  {
    std::ofstream(big) << "";
  }
  std::filesystem::resize_file(big, (1ull << 30) + 1);
  expectRefused("solve --instance " + big, big, "larger than 1 GiB");
  std::filesystem::remove(big);
}

TEST(ToolLimits, DirectoriesAreRefused) {
  expectRefused("solve -m data -a " + kScen, "data", "is a directory");
}

TEST(ToolLimits, MemoryLimitStopsWithStatusOutOfMemory) {
  // Eight agents, fuel objective: joint-astar would hold millions of joint states.
  const auto r = runTool("solve -m " + kMap + " -a " + kScen +
                             " -k 8 --objective fuel -s joint-astar -t 60 --memory-limit 64 "
                             "--stats-json",
                         "oom");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("\"status\": \"out_of_memory\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"solved\": false"), std::string::npos) << r.out;
  const auto text = runTool("solve -m " + kMap + " -a " + kScen +
                                " -k 8 --objective fuel -s joint-astar -t 60 --memory-limit 64",
                            "oom_text");
  EXPECT_EQ(text.exitCode, 1);
  EXPECT_NE(text.out.find("joint-astar: out_of_memory after"), std::string::npos) << text.out;
}

TEST(ToolLimits, MemoryLimitMustBePositive) {
  for (const std::string v : {"0", "-5", "abc", "inf"}) {
    const auto r = runTool("solve -m " + kMap + " -a " + kScen + " -k 2 --memory-limit " + v,
                           "oom_bad");
    EXPECT_EQ(r.exitCode, 2) << v << r.err;
  }
  const auto ok = runTool("solve -m " + kMap + " -a " + kScen + " -k 2 --memory-limit 100000",
                          "oom_ok");
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
}

TEST(ToolLimits, HelpNamesTheMemoryLimitAndEveryStatus) {
  const auto r = runTool("solve --help", "help_limits");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* s : {"--memory-limit MB", "out_of_memory", "timeout", "infeasible", "error"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(ToolLimits, HugeShapesDoNotHang) {
  // The tool refuses footprints that do not fit at their sources (bad input, exit 2) before
  // any solver runs; the solvers themselves, through the library, prove them infeasible.
  for (const std::string solver : {"cbs", "pp", "ccbs", "sipp-pp"})
    for (const std::string agents : {"--radius 1e9", "--shape box:1e9x1e9"}) {
      const auto r = runTool("solve -m " + kMap + " -a " + kScen + " -k 2 -t 0.5 -s " + solver +
                                 " " + agents + " --stats-json",
                             "huge");
      EXPECT_EQ(r.exitCode, 2) << solver << " " << agents << r.err;
      EXPECT_NE(r.err.find("is not free for its footprint"), std::string::npos) << r.err;
    }
}

TEST(ToolLimits, TheProcessEndsWhenTheResultIsWritten) {
  // Four agents reversing their order in a corridor with one side pocket: no plan, which
  // cbs and icbs cannot prove, so they search until the limit and hold a large constraint
  // tree. The process must end right after printing its result, not free that tree first
  // (which took more than a second).
  const std::string map = tempPath("pocket.map"), scen = tempPath("pocket.scen");
  std::ofstream(map) << "type octile\nheight 2\nwidth 6\nmap\n......\n@@.@@@\n";
  {
    std::ofstream s(scen);
    s << "version 1\n";
    for (int i = 0; i < 4; ++i)
      s << "0\tpocket.map\t6\t2\t" << i << "\t0\t" << 5 - i << "\t0\t1\n";
  }
  for (const std::string solver : {"cbs", "icbs"}) {
    const std::string cmd = std::string("cd ") + MAPF_SOURCE_DIR + " && " + MAPF_BINARY +
                            " solve -m " + map + " -a " + scen + " -s " + solver + " -t 6";
    FILE* out = popen(cmd.c_str(), "r");
    ASSERT_NE(out, nullptr);
    char line[1024] = {0};
    ASSERT_NE(std::fgets(line, sizeof line, out), nullptr);
    const auto printed = std::chrono::steady_clock::now();
    const int status = pclose(out);
    const double after =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - printed).count();
    EXPECT_NE(std::string(line).find(solver + ": timeout after"), std::string::npos) << line;
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_LT(after, 1.0) << solver << " ended " << after << " s after printing its result";
  }
}
