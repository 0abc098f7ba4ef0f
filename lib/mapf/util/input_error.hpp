#pragma once
// Errors in user input: they always name the file and the line, so the tool can print
// "FILE:LINE: what is wrong" and exit with code 2.
#include <stdexcept>
#include <string>

namespace mapf {

/// Malformed or inconsistent input; what() is "FILE:LINE: what is wrong" ("FILE: ..." when
/// no line applies), on one line.
class InputError : public std::runtime_error {
 public:
  /// An error at `line` of `file` (0: the whole file).
  InputError(std::string file, int line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }  ///< the file named in the message
  int line() const { return line_; }  ///< 1-based; 0 when the whole file is meant

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    return (line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ") + oneLine(what);
  }
  /// `what` with line breaks and other control characters written as escapes (a line break
  /// as \n, ESC as \x1b): messages quote the input, which may hold them, and stay one line.
  static std::string oneLine(const std::string& what) {
    std::string out;
    for (const char c : what) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '\n') {
        out += "\\n";
      } else if (c == '\r') {
        out += "\\r";
      } else if ((u < 0x20 && c != '\t') || u == 0x7f) {
        out += "\\x";
        out += "0123456789abcdef"[u >> 4];
        out += "0123456789abcdef"[u & 15];
      } else {
        out += c;
      }
    }
    return out;
  }
  std::string file_;
  int line_;
};

}  // namespace mapf
