#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

namespace mapf::fuzz {

namespace fs = std::filesystem;

void checkMessage(const InputError& e) {
  const std::string msg = e.what();
  if (e.file().empty() || msg.rfind(e.file(), 0) != 0)
    throw ContractBreach("InputError without its file: " + msg);
  if (msg.find_first_of("\r\n") != std::string::npos)
    throw ContractBreach("InputError message of more than one line: " + msg);
}

namespace {
struct ProcessDir {
  // The process id keeps parallel test processes (ctest) and fuzzers apart.
  fs::path root = fs::temp_directory_path() / ("mapf_fuzz_" + std::to_string(::getpid()));
  fs::path inputs = root / "inputs";
  ProcessDir() { fs::create_directories(inputs); }
  ~ProcessDir() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};
const ProcessDir& processDir() {
  static const ProcessDir dir;
  return dir;
}
}  // namespace

const std::string& inputDir() {
  static const std::string dir = processDir().inputs.string();
  return dir;
}

std::string writeInput(const std::string& name, const std::string& data) {
  const std::string path = inputDir() + "/" + name;
  // A new file, not the old one truncated: ext4 writes a truncated and rewritten file through
  // to the disk when it is closed, which made a run twenty times slower.
  std::remove(path.c_str());
  std::ofstream out(path, std::ios::binary);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

std::string sourceFile(const std::string& relative) { return std::string(MAPF_SOURCE_DIR) + "/" + relative; }

void copyFixture(const std::string& relative, const std::string& to) {
  static std::set<std::string> copied;
  if (!copied.insert(to).second) return;
  const fs::path target = (fs::path(inputDir()) / to).lexically_normal();
  fs::create_directories(target.parent_path());
  fs::copy_file(sourceFile(relative), target, fs::copy_options::overwrite_existing);
}

}  // namespace mapf::fuzz
