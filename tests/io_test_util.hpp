#pragma once
// Helpers for the file-format tests: fixture and benchmark-sample paths, scratch files, and
// checking that a reader rejects a file with an InputError naming the right file:line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <mapf/util/input_error.hpp>

namespace mapf::testing {

inline std::string sourceDir() { return MAPF_SOURCE_DIR; }
inline std::string fixture(const std::string& name) { return sourceDir() + "/tests/data/io/" + name; }
/// A file of the benchmark sample bundled under data/benchmarks/, which has the layout of the
/// full sets (bench/fetch-data.sh): benchmarkData("movingai/maps/den520d.map").
inline std::string benchmarkData(const std::string& rel) { return sourceDir() + "/data/benchmarks/" + rel; }

/// A scratch directory for this test process (tests may run in parallel processes),
/// removed when the process ends.
inline std::string scratchDir() {
  struct Dir {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("mapf_io_tests_" + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path.string();
}

/// Writes `content` to a scratch file and returns its path.
inline std::string writeScratch(const std::string& name, const std::string& content) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

/// Copies a fixture next to scratch files (so relative paths inside them resolve there).
inline void copyFixtureToScratch(const std::string& name) {
  std::filesystem::copy_file(fixture(name), scratchDir() + "/" + name,
                             std::filesystem::copy_options::overwrite_existing);
}

/// Runs `f`, which must throw InputError whose message contains `where` (e.g. "x.json:7:")
/// and `what`; returns the message.
inline std::string expectInputError(const std::function<void()>& f, const std::string& where,
                                    const std::string& what = "") {
  try {
    f();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(where), std::string::npos) << "message: " << msg << "\nexpected: " << where;
    EXPECT_NE(msg.find(what), std::string::npos) << "message: " << msg << "\nexpected: " << what;
    return msg;
  }
  ADD_FAILURE() << "no InputError (expected " << where << " " << what << ")";
  return "";
}

}  // namespace mapf::testing
