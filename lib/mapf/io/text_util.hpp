#pragma once
// Small text helpers shared by the line-based and XML readers and the error messages.
#include <optional>
#include <string>

namespace mapf {

/// `s` without leading and trailing blanks (space, tab, CR, LF).
std::string trimBlanks(const std::string& s);

/// The whole text (blanks around it allowed) as a finite decimal number, else nullopt.
/// Locale-independent; accepts a leading '+'.
std::optional<double> parseFiniteNumber(const std::string& text);

/// `text` with each control character but the tab (a byte below 0x20, or 0x7f) written as
/// \n, \r or \xHH (ESC as \x1b), so that input echoed into a message keeps the message on one
/// line. Other bytes (tabs, UTF-8) are kept; escaping twice changes nothing more.
std::string oneLine(const std::string& text);

/// The file name of a path (what follows its last '/'), for Problem::mapName and tables.
std::string fileBaseName(const std::string& path);

}  // namespace mapf
