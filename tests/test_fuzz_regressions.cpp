// The fuzz targets' reproducers, replayed in the normal suite (and under ASan/UBSan in
// build-asan): every input in tests/fuzz/regressions/<target>/ once crashed, hung, leaked or
// broke the bad-input contract; each goes through its target again (tests/fuzz/targets/),
// which must read it or reject it with a one-line InputError "FILE:LINE: what". The targets'
// hand-made seeds (tests/fuzz/seeds/) go through them too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.hpp"
#include "fuzz/fuzz_targets.hpp"

namespace mapf::fuzz {
// Test names and ctest's list show the target's name, not its bytes.
void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }
}  // namespace mapf::fuzz

namespace {

namespace fs = std::filesystem;
using mapf::fuzz::ContractBreach;

const fs::path kFuzzDir = fs::path(MAPF_SOURCE_DIR) / "tests" / "fuzz";

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// Runs every file of tests/fuzz/<folder>/<target>/ through its target; returns how many.
int replay(const std::string& folder, const mapf::fuzz::Target& target) {
  int n = 0;
  for (const fs::path& f : filesIn(kFuzzDir / folder / target.name)) {
    SCOPED_TRACE(f.string());
    try {
      target.run(contents(f));
    } catch (const ContractBreach& e) {
      ADD_FAILURE() << e.what();
    }
    ++n;
  }
  return n;
}

/// The targets with reproducers or hand-made seeds: only they get a replay test, so that no
/// test is there that has nothing to check.
std::vector<mapf::fuzz::Target> targetsWithFiles() {
  std::vector<mapf::fuzz::Target> out;
  for (const mapf::fuzz::Target& t : mapf::fuzz::kTargets)
    if (!filesIn(kFuzzDir / "regressions" / t.name).empty() ||
        !filesIn(kFuzzDir / "seeds" / t.name).empty())
      out.push_back(t);
  return out;
}

class FuzzTarget : public ::testing::TestWithParam<mapf::fuzz::Target> {};

TEST_P(FuzzTarget, ReadsEveryReproducerAndSeedCleanly) {
  EXPECT_GT(replay("regressions", GetParam()) + replay("seeds", GetParam()), 0);
}

INSTANTIATE_TEST_SUITE_P(, FuzzTarget, ::testing::ValuesIn(targetsWithFiles()),
                         [](const ::testing::TestParamInfo<mapf::fuzz::Target>& info) {
                           return std::string(info.param.name);
                         });

TEST(FuzzRegressions, EveryFolderBelongsToATarget) {
  for (const char* folder : {"regressions", "seeds"}) {
    if (!fs::is_directory(kFuzzDir / folder)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(kFuzzDir / folder))
      EXPECT_NE(mapf::fuzz::findTarget(e.path().filename().string()), nullptr)
          << e.path() << " is not named after a target of tests/fuzz/fuzz_targets.hpp";
  }
}

// The check the reproducers are held to fails on what the tool could not print as
// "FILE:LINE: what": another exception, or a message without its file. (A message of several
// lines it also rejects; InputError no longer makes one, see below.)
TEST(FuzzRegressions, TheContractCheckRejectsOtherExceptionsAndBadMessages) {
  using mapf::InputError;
  using mapf::fuzz::readCleanly;
  EXPECT_NO_THROW(readCleanly([] {}));
  EXPECT_NO_THROW(readCleanly([] { throw InputError("f.map", 3, "bad row"); }));
  EXPECT_THROW(readCleanly([] { throw std::out_of_range("vector"); }), ContractBreach);
  EXPECT_THROW(readCleanly([] { throw InputError("", 3, "no file"); }), ContractBreach);
}

}  // namespace

namespace {

// Found by fuzzing (shape_spec, then every text reader): messages quote the input, and a
// line break or control character in it split the one-line message or reached the terminal.
TEST(FuzzRegressions, InputErrorMessagesStayOnOneLine) {
  const mapf::InputError e("f.json", 2, "unknown key \"a\nb\r\x1b[31m\tc\x7f\"");
  EXPECT_EQ(std::string(e.what()), "f.json:2: unknown key \"a\\nb\\r\\x1b[31m\tc\\x7f\"");
  EXPECT_EQ(std::string(mapf::InputError("f.map", 0, "caf\xc3\xa9").what()), "f.map: caf\xc3\xa9");
}

}  // namespace
