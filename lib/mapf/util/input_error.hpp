#pragma once
// Errors in user input: they always name the file and the line, so the tool can print
// "FILE:LINE: what is wrong" and exit with code 2.
#include <stdexcept>
#include <string>

namespace mapf {

/// Malformed or inconsistent input; what() is "FILE:LINE: what is wrong" ("FILE: ..." when
/// no line applies).
class InputError : public std::runtime_error {
 public:
  /// An error at `line` of `file` (0: the whole file).
  InputError(std::string file, int line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }  ///< the file named in the message
  int line() const { return line_; }  ///< 1-based; 0 when the whole file is meant

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
  }
  std::string file_;
  int line_;
};

}  // namespace mapf
