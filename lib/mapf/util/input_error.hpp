#pragma once
// Errors in user input: they always name the file and the line, so the tool can print
// "FILE:LINE: what is wrong" and exit with code 2. The message is one line whatever it
// echoes: control characters in the file name or the text are escaped (oneLine).
#include <stdexcept>
#include <string>

#include <mapf/io/text_util.hpp>

namespace mapf {

/// Malformed or inconsistent input; what() is "FILE:LINE: what is wrong" ("FILE: ..." when
/// no line applies), on one line (control characters escaped as \n, \xHH, ...).
class InputError : public std::runtime_error {
 public:
  /// An error at `line` of `file` (0: the whole file).
  InputError(std::string file, int line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }  ///< the file named in the message
  int line() const { return line_; }  ///< 1-based; 0 when the whole file is meant

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    const std::string where = oneLine(file) + (line > 0 ? ":" + std::to_string(line) : "");
    return where + ": " + oneLine(what);
  }
  std::string file_;
  int line_;
};

}  // namespace mapf
