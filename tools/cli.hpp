#pragma once
// A small command-line parser shared by the subcommands: long flags (--name value or
// --name=value), short aliases, boolean switches, repeated flags, positional arguments.
// Errors throw UsageError; the tool prints "mapf SUBCOMMAND: message" and exits 2.
//
// Why not CLI11 (tried): every --help text and error message here is a contract users'
// scripts read, so CLI11's help and messages would be switched off and it would only split
// words; Args on CLI11 took 148 lines against these 95, compiling the file went from 2 s to
// 22 s, the binary grew by 350 KB, and six corner cases parsed differently (-k3, -k=3,
// --json=true, ...). The same edge-case tests (tests/test_tool_args.cpp) pass on this parser.
#include <cctype>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mapf::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// Declare a flag that takes a value; `shortName` like "-m" (optional).
  void option(const std::string& name, const std::string& shortName = "");
  /// Declare a switch without a value (e.g. --json).
  void flag(const std::string& name, const std::string& shortName = "");
  /// Parses argv[first..]; throws UsageError for unknown flags or missing values.
  void parse(int argc, char** argv, int first);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;  // last occurrence
  std::vector<std::string> all(const std::string& name) const;     // every occurrence
  std::string getOr(const std::string& name, const std::string& dflt) const;
  int intOr(const std::string& name, int dflt) const;        // throws UsageError if not an int
  double doubleOr(const std::string& name, double dflt) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, bool> takesValue_;       // long name -> needs a value
  std::map<std::string, std::string> aliases_;   // short -> long
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace mapf::cli
