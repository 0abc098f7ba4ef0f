#pragma once
// What every fuzz target checks (tests/fuzz/README.md). A reader given any bytes may return,
// or throw the InputError whose message ("FILE:LINE: what is wrong", one line) the tool
// prints before it exits with code 2. Anything else is a finding: another exception (the
// tool would print it without file and line), a crash, undefined behaviour, a hang or a leak
// (the last four are the sanitizers' and libFuzzer's to report).
#include <stdexcept>
#include <string>
#include <typeinfo>

#include <mapf/util/input_error.hpp>

namespace mapf::fuzz {

/// A reader broke the bad-input contract.
struct ContractBreach : std::logic_error {
  using std::logic_error::logic_error;
};

/// Throws ContractBreach unless the message is "FILE..." on one line (no line breaks).
void checkMessage(const InputError& e);

/// Runs `read`. Returns when it returns or throws a well-formed InputError; throws
/// ContractBreach for any other exception.
template <typename Read>
void readCleanly(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    checkMessage(e);
  } catch (const ContractBreach&) {
    throw;
  } catch (const std::exception& e) {
    throw ContractBreach(std::string("not an InputError but ") + typeid(e).name() + ": " + e.what());
  }
}

/// This process's folder for the inputs written to files (removed when the process ends).
/// The fixture files that inputs refer to by relative path (maps, roadmaps, mesh files) are
/// copied next to them by copyFixture.
const std::string& inputDir();
/// Writes `data` to inputDir()/name and returns the path.
std::string writeInput(const std::string& name, const std::string& data);
/// A file of the source tree, e.g. sourceFile("tests/data/io/small.map").
std::string sourceFile(const std::string& relative);
/// Copies sourceFile(relative) to inputDir()/to (folders made as needed), once per process.
void copyFixture(const std::string& relative, const std::string& to);

}  // namespace mapf::fuzz
