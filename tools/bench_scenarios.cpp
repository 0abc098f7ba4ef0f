#include "bench_scenarios.hpp"

#include <dirent.h>

#include <algorithm>
#include <stdexcept>

#include "bench_csv.hpp"
#include <mapf/util/input_error.hpp>

namespace mapf::bench {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::vector<std::string> scenariosInDir(const std::string& dir, const std::string& mapPath) {
  DIR* d = opendir(dir.c_str());
  if (!d) throw InputError(dir, 0, "cannot read the scenario folder");
  const std::string prefix = mapName(mapPath);
  std::vector<std::string> found;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (!endsWith(name, ".scen") || name.size() <= prefix.size() ||
        name.compare(0, prefix.size(), prefix) != 0)
      continue;
    const char next = name[prefix.size()];
    if (next != '-' && next != '.') continue;
    found.push_back(dir + (endsWith(dir, "/") ? "" : "/") + name);
  }
  closedir(d);
  sortScenarios(found);
  return found;
}

void sortScenarios(std::vector<std::string>& paths) {
  std::stable_sort(paths.begin(), paths.end(), [](const std::string& a, const std::string& b) {
    return naturalLess(fileBaseName(a), fileBaseName(b));
  });
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  bool ok = slash != std::string::npos;
  if (ok) {
    try {
      size_t u1 = 0, u2 = 0;
      const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
      s.index = std::stoi(a, &u1);
      s.count = std::stoi(b, &u2);
      ok = u1 == a.size() && u2 == b.size() && s.count >= 1 && s.index >= 1 && s.index <= s.count;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok)
    throw std::invalid_argument("--shard needs I/N with 1 <= I <= N (e.g. 2/4), not '" + text +
                                "'");
  return s;
}

std::vector<std::string> selectShard(const std::vector<std::string>& sorted, Shard shard) {
  std::vector<std::string> out;
  for (size_t i = 0; i < sorted.size(); ++i)
    if (static_cast<int>(i % shard.count) == shard.index - 1) out.push_back(sorted[i]);
  return out;
}

}  // namespace mapf::bench
