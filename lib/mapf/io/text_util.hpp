#pragma once
// Small text helpers shared by the line-based and XML readers.
#include <optional>
#include <string>

namespace mapf {

/// `s` without leading and trailing blanks (space, tab, CR, LF).
std::string trimBlanks(const std::string& s);

/// The whole text (blanks around it allowed) as a finite decimal number, else nullopt.
/// Locale-independent; accepts a leading '+'.
std::optional<double> parseFiniteNumber(const std::string& text);

/// The file name of a path (what follows its last '/'), for Problem::mapName and tables.
std::string fileBaseName(const std::string& path);

}  // namespace mapf
