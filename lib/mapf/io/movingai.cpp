#include <mapf/io/movingai.hpp>

#include <fstream>
#include <limits>
#include <sstream>

#include <mapf/io/input_file.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {

std::istringstream openText(const std::string& path) {
  return std::istringstream(readInputFile(path));
}

void stripCarriageReturn(std::string& s) {
  if (!s.empty() && s.back() == '\r') s.pop_back();
}

int parseHeaderInt(const std::string& path, int lineNo, const std::string& line,
                   const std::string& key) {
  std::istringstream ss(line);
  std::string k;
  long long value = -1;
  std::string rest;
  if (!(ss >> k >> value) || k != key || (ss >> rest) || value <= 0 || value > 100000)
    throw InputError(path, lineNo, "expected '" + key + " N' with a positive N, got '" + line + "'");
  return static_cast<int>(value);
}

}  // namespace

GridMap readMovingAiMap(const std::string& path) {
  std::istringstream in = openText(path);
  std::string line;
  int lineNo = 0;
  int height = -1, width = -1;
  bool sawType = false;
  // Header: "type ...", "height H", "width W" in any order, then "map".
  while (true) {
    if (!std::getline(in, line))
      throw InputError(path, lineNo, "file ends before the 'map' line of the header");
    ++lineNo;
    stripCarriageReturn(line);
    if (line.empty()) continue;
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "type") {
      sawType = true;
    } else if (key == "height") {
      height = parseHeaderInt(path, lineNo, line, "height");
    } else if (key == "width") {
      width = parseHeaderInt(path, lineNo, line, "width");
    } else if (key == "map") {
      break;
    } else {
      throw InputError(path, lineNo, "unexpected header line '" + line +
                                         "' (expected type, height, width, map)");
    }
  }
  if (!sawType) throw InputError(path, lineNo, "header has no 'type' line");
  if (height < 0) throw InputError(path, lineNo, "header has no 'height' line");
  if (width < 0) throw InputError(path, lineNo, "header has no 'width' line");
  // The rows are read before the grid is made, so a header that declares a huge map costs
  // only what the file holds.
  std::vector<std::string> rows;
  for (int y = 0; y < height; ++y) {
    if (!std::getline(in, line))
      throw InputError(path, lineNo, "map has " + std::to_string(y) + " rows, header says " +
                                         std::to_string(height));
    ++lineNo;
    stripCarriageReturn(line);
    if (line.size() != static_cast<std::size_t>(width))
      throw InputError(path, lineNo, "row has " + std::to_string(line.size()) +
                                         " cells, header says width " + std::to_string(width));
    rows.push_back(std::move(line));
  }
  if (static_cast<long long>(width) * height > std::numeric_limits<int>::max())
    throw InputError(path, lineNo, "a map of " + std::to_string(width) + " x " + std::to_string(height) +
                                       " cells is too large");
  GridMap map(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const char c = rows[y][x];
      map.setBlocked(x, y, !(c == '.' || c == 'G' || c == 'S'));
    }
  rows.clear();
  while (std::getline(in, line)) {
    ++lineNo;
    stripCarriageReturn(line);
    if (line.find_first_not_of(" \t") != std::string::npos)
      throw InputError(path, lineNo, "extra text after the " + std::to_string(height) + " map rows");
  }
  map.setName(fileBaseName(path));
  return map;
}

std::vector<ScenarioTask> readMovingAiScenario(const std::string& path) {
  std::istringstream in = openText(path);
  std::string line;
  int lineNo = 0;
  std::vector<ScenarioTask> tasks;
  while (std::getline(in, line)) {
    ++lineNo;
    stripCarriageReturn(line);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (lineNo == 1 && line.rfind("version", 0) == 0) continue;
    // Map names may contain spaces only if tab-separated; split on tabs when present.
    std::vector<std::string> fields;
    if (line.find('\t') != std::string::npos) {
      std::stringstream ss(line);
      std::string f;
      while (std::getline(ss, f, '\t')) fields.push_back(f);
    } else {
      std::istringstream ss(line);
      std::string f;
      while (ss >> f) fields.push_back(f);
    }
    if (fields.size() != 9)
      throw InputError(path, lineNo, "expected 9 fields (bucket map width height sx sy gx gy "
                                     "optimal_length), got " + std::to_string(fields.size()));
    ScenarioTask t;
    t.line = lineNo;
    t.mapName = fields[1];
    try {
      size_t used = 0;
      auto toInt = [&](const std::string& s) {
        int v = std::stoi(s, &used);
        if (used != s.size()) throw std::invalid_argument(s);
        return v;
      };
      t.bucket = toInt(fields[0]);
      t.width = toInt(fields[2]);
      t.height = toInt(fields[3]);
      t.startX = toInt(fields[4]);
      t.startY = toInt(fields[5]);
      t.goalX = toInt(fields[6]);
      t.goalY = toInt(fields[7]);
      t.optimalLength = std::stod(fields[8], &used);
      if (used != fields[8].size()) throw std::invalid_argument(fields[8]);
    } catch (const std::exception&) {
      throw InputError(path, lineNo, "a field that should be a number is not: '" + line + "'");
    }
    tasks.push_back(t);
  }
  if (tasks.empty())
    throw InputError(path, 0, "no agents: a scenario has one line per agent after its 'version' line");
  return tasks;
}

}  // namespace mapf
