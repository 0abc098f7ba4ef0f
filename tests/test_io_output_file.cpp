// Output files: a regular file is replaced atomically with its permissions kept, a symbolic
// link's target is replaced and the link stays, devices are written in place, folders and
// missing folders are refused with the path the user gave, a user's own OUT.tmp is never
// touched; `mapf solve` refuses a bad output before it solves and writes nothing then.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <mapf/io/output_file.hpp>
#include <mapf/util/input_error.hpp>

#include "io_test_util.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using mapf::testing::readWholeFile;
using mapf::testing::runTool;
using mapf::testing::scratchDir;

namespace {

std::string freshDir(const std::string& name) {
  const std::string d = scratchDir() + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int entries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

void expectInputErrorNaming(const std::string& path, const std::string& text) {
  try {
    mapf::writeOutputFile(path, text);
    FAIL() << "no error for " << path;
  } catch (const mapf::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

}  // namespace

TEST(OutputFile, ReplacesARegularFileAndKeepsItsPermissions) {
  const std::string d = freshDir("regular");
  const std::string out = d + "/plan.json";
  std::ofstream(out) << "old";
  ::chmod(out.c_str(), 0640);
  std::ofstream(d + "/plan.json.tmp") << "the user's own file";
  mapf::writeOutputFile(out, "new");
  EXPECT_EQ(readWholeFile(out), "new");
  struct stat st;
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(readWholeFile(d + "/plan.json.tmp"), "the user's own file");
  EXPECT_EQ(entries(d), 2);  // no temporary file left behind
}

TEST(OutputFile, ANewFileGetsTheUsualPermissions) {
  const std::string d = freshDir("fresh");
  const mode_t mask = ::umask(022);
  mapf::writeOutputFile(d + "/a.txt", "x");
  ::umask(mask);
  struct stat st;
  ASSERT_EQ(::stat((d + "/a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(OutputFile, FollowsASymbolicLinkAndKeepsTheLink) {
  const std::string d = freshDir("link");
  std::ofstream(d + "/target.json") << "old";
  fs::create_symlink("target.json", d + "/link.json");
  mapf::writeOutputFile(d + "/link.json", "new");
  EXPECT_TRUE(fs::is_symlink(d + "/link.json"));
  EXPECT_EQ(readWholeFile(d + "/target.json"), "new");
  // A dangling link creates its target.
  fs::create_symlink("later.json", d + "/dangling.json");
  mapf::writeOutputFile(d + "/dangling.json", "made");
  EXPECT_TRUE(fs::is_symlink(d + "/dangling.json"));
  EXPECT_EQ(readWholeFile(d + "/later.json"), "made");
}

TEST(OutputFile, WritesDevicesInPlace) {
  mapf::writeOutputFile("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  expectInputErrorNaming("/dev/full", "no space");  // the write fails: ENOSPC
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(OutputFile, RefusesFoldersAndMissingFolders) {
  const std::string d = freshDir("folder");
  fs::create_directories(d + "/sub");
  expectInputErrorNaming(d + "/sub", "x");
  EXPECT_TRUE(fs::is_directory(d + "/sub"));
  EXPECT_EQ(entries(d), 1);  // nothing like sub.tmp left
  expectInputErrorNaming(d + "/missing/plan.json", "x");
  EXPECT_THROW(mapf::checkOutputPath(d + "/missing/plan.json"), mapf::InputError);
  EXPECT_THROW(mapf::checkOutputPath(d + "/sub"), mapf::InputError);
  EXPECT_NO_THROW(mapf::checkOutputPath(d + "/new.json"));
  EXPECT_NO_THROW(mapf::checkOutputPath("/dev/null"));
}

TEST(OutputFile, SolveRefusesABadSecondOutputBeforeWritingTheFirst) {
  const std::string d = freshDir("solve");
  const std::string plan = d + "/plan.json";
  const auto r = runTool("solve --instance data/example.json -k 2 -o " + plan + " --ccbs-log " + d +
                             "/no/such/folder/log.xml",
                         "badlog");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(d + "/no/such/folder/log.xml: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(plan));
  EXPECT_TRUE(r.out.empty()) << r.out;  // refused before solving
}

TEST(OutputFile, SolveToAFolderLeavesNothingBehind) {
  const std::string d = freshDir("solvedir");
  fs::create_directories(d + "/out");
  const auto r = runTool("solve --instance data/example.json -k 2 -o " + d + "/out", "dirout");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(d + "/out: is a folder"), std::string::npos) << r.err;
  EXPECT_EQ(entries(d), 1);
}

TEST(OutputFile, SolveToDevNullKeepsTheDevice) {
  const auto r = runTool("solve --instance data/example.json -k 2 -o /dev/null", "devnull");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const auto full = runTool("solve --instance data/example.json -k 2 -o /dev/full", "devfull");
  EXPECT_EQ(full.exitCode, 2) << full.out << full.err;
  EXPECT_NE(full.err.find("/dev/full: cannot write"), std::string::npos) << full.err;
}
