#include "bench_table.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <sstream>

#include <mapf/io/movingai.hpp>
#include <mapf/io/text_util.hpp>

namespace mapf::bench {

std::vector<SummaryRow> summarize(const std::vector<BenchRow>& rows, const MapSizeLookup& sizeOf) {
  struct Group {
    std::string mapField;                // a map path seen in the group (for the size)
    std::map<std::string, int> largest;  // scenario -> largest agent count solved
    int solved = 0;
  };
  std::map<std::pair<std::string, std::string>, Group> groups;  // (solver, map name)
  for (const BenchRow& r : rows) {
    Group& g = groups[{r.solver, mapName(r.map)}];
    if (g.mapField.empty()) g.mapField = r.map;
    int& best = g.largest[r.scen];  // creates the scenario with 0 when first seen
    if (r.status == "solved") {
      ++g.solved;
      best = std::max(best, r.agents);
    }
  }
  std::vector<SummaryRow> out;
  for (const auto& [key, g] : groups) {
    SummaryRow s;
    s.solver = key.first;
    s.map = key.second;
    s.size = sizeOf ? sizeOf(g.mapField) : "?";
    s.problems = static_cast<int>(g.largest.size());
    s.solved = g.solved;
    bool first = true;
    for (const auto& [scen, best] : g.largest) {
      s.minAgents = first ? best : std::min(s.minAgents, best);
      s.maxAgents = first ? best : std::max(s.maxAgents, best);
      first = false;
    }
    out.push_back(s);
  }
  std::stable_sort(out.begin(), out.end(), [](const SummaryRow& a, const SummaryRow& b) {
    if (a.solver != b.solver) return a.solver < b.solver;
    return naturalLess(a.map, b.map);
  });
  return out;
}

std::string renderMarkdown(const std::vector<SummaryRow>& summary) {
  std::ostringstream md;
  if (summary.empty()) {
    md << "(no instances attempted)\n";
    return md.str();
  }
  std::string solver;
  for (size_t i = 0; i < summary.size(); ++i) {
    const SummaryRow& s = summary[i];
    if (i == 0 || s.solver != solver) {
      solver = s.solver;
      if (i > 0) md << "\n";
      md << "solver: " << solver << "\n\n";
      md << "| map | size | problems | solved | min | max |\n";
      md << "|:----|:-----|---------:|-------:|----:|----:|\n";
    }
    md << "| " << s.map << " | " << s.size << " | " << s.problems << " | " << s.solved << " | "
       << s.minAgents << " | " << s.maxAgents << " |\n";
  }
  return md.str();
}

MapSizeLookup mapFileSizes(std::vector<std::string> mapDirs) {
  auto cache = std::make_shared<std::map<std::string, std::string>>();
  return [mapDirs = std::move(mapDirs), cache](const std::string& mapField) {
    auto it = cache->find(mapField);
    if (it != cache->end()) return it->second;
    std::vector<std::string> candidates{mapField};
    for (const std::string& d : mapDirs)
      candidates.push_back(d + (d.empty() || d.back() == '/' ? "" : "/") + fileBaseName(mapField));
    std::string size = "?";
    for (const std::string& path : candidates) {
      try {
        const GridMap m = readMovingAiMap(path);
        size = std::to_string(m.width()) + "x" + std::to_string(m.height());
        break;
      } catch (const std::exception&) {
        // not readable there; try the next place
      }
    }
    (*cache)[mapField] = size;
    return size;
  };
}

}  // namespace mapf::bench
