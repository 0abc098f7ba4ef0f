#pragma once
// Every reader of user files (maps, scenarios, instances, plans, roadmaps, scenes) takes the
// file's text through readInputFile, which refuses what could never end or would not fit:
// devices (/dev/zero, /dev/urandom, a terminal) and anything larger than kMaxInputBytes.
// Pipes are read, up to that size.
#include <string>

namespace mapf {

/// The largest input file read (1 GiB); far beyond any map or instance of the benchmarks.
constexpr long long kMaxInputBytes = 1LL << 30;

/// The whole text of the file at `path`. Throws InputError ("FILE: what is wrong") when it
/// cannot be opened or read, is a directory or a device, or is larger than kMaxInputBytes
/// ("FILE: larger than 1 GiB").
std::string readInputFile(const std::string& path);

}  // namespace mapf
