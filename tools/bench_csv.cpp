#include "bench_csv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

#include <mapf/io/input_file.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::bench {

namespace {

constexpr int kNumColumns = 10;

std::string quoteIfNeeded(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string q = "\"";
  for (char c : field) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

/// Splits one CSV line (RFC 4180 quoting, no line breaks inside fields).
std::vector<std::string> splitCsvLine(const std::string& line, const std::string& file,
                                      int lineNo) {
  std::vector<std::string> fields;
  std::string cur;
  bool quoted = false, wasQuoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == ',') {
      fields.push_back(cur);
      cur.clear();
      wasQuoted = false;
    } else if (c == '"' && cur.empty() && !wasQuoted) {
      quoted = wasQuoted = true;
    } else if (wasQuoted) {
      throw InputError(file, lineNo,
                       "text after a closing quote in column " + std::to_string(fields.size() + 1));
    } else {
      cur += c;
    }
  }
  if (quoted) throw InputError(file, lineNo, "unterminated quote");
  fields.push_back(cur);
  return fields;
}

double parseNumber(const std::string& text, const char* column, const std::string& file, int line) {
  try {
    size_t used = 0;
    const double d = std::stod(text, &used);
    if (used == text.size() && std::isfinite(d) && d >= 0) return d;
  } catch (const std::exception&) {
  }
  throw InputError(file, line,
                   std::string(column) + " must be a non-negative number, not '" + text + "'");
}

long long parseInteger(const std::string& text, const char* column, long long minimum,
                       const std::string& file, int line) {
  try {
    size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size() && v >= minimum) return v;
  } catch (const std::exception&) {
  }
  throw InputError(file, line,
                   std::string(column) + " must be an integer >= " + std::to_string(minimum) +
                       ", not '" + text + "'");
}

bool knownStatus(const std::string& s) {
  return s == "solved" || s == "timeout" || s == "infeasible" || s == "error";
}

BenchRow parseRow(const std::vector<std::string>& f, const std::string& file, int line) {
  if (static_cast<int>(f.size()) != kNumColumns)
    throw InputError(
        file, line,
        "expected " + std::to_string(kNumColumns) + " columns, found " + std::to_string(f.size()));
  BenchRow r;
  r.file = file;
  r.line = line;
  r.map = f[0];
  r.scen = f[1];
  if (r.map.empty()) throw InputError(file, line, "map is empty");
  if (r.scen.empty()) throw InputError(file, line, "scen is empty");
  const long long agents = parseInteger(f[2], "agents", 1, file, line);
  if (agents > std::numeric_limits<int>::max())  // not cut down to an int silently
    throw InputError(file, line, "agents must be at most " + std::to_string(std::numeric_limits<int>::max()) +
                                     ", not '" + f[2] + "'");
  r.agents = static_cast<int>(agents);
  r.solver = f[3];
  if (r.solver.empty()) throw InputError(file, line, "solver is empty");
  r.status = f[4];
  if (!knownStatus(r.status))
    throw InputError(file, line,
                     "status must be solved, timeout, infeasible or error, not '" + r.status + "'");
  const bool solved = r.status == "solved";
  if (solved) {
    r.soc = parseNumber(f[5], "soc", file, line);
    r.makespan = parseNumber(f[6], "makespan", file, line);
  } else if (!f[5].empty() || !f[6].empty()) {
    throw InputError(file, line, "soc and makespan must be empty when status is " + r.status);
  }
  r.runtimeSeconds = parseNumber(f[7], "runtime_s", file, line);
  r.expanded = parseInteger(f[8], "expanded", 0, file, line);
  r.peakMemoryMb = parseNumber(f[9], "peak_memory_mb", file, line);
  return r;
}

}  // namespace

const std::string& csvHeader() {
  static const std::string h =
      "map,scen,agents,solver,status,soc,makespan,runtime_s,expanded,peak_memory_mb";
  return h;
}

std::string formatNumber(double value, int decimals) {
  if (std::nearbyint(value) == value && std::fabs(value) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(value));
    return buf;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string formatRow(const BenchRow& r) {
  auto opt = [](const std::optional<double>& v) { return v ? formatNumber(*v) : std::string(); };
  char runtime[32], memory[32];
  std::snprintf(runtime, sizeof runtime, "%.4f", r.runtimeSeconds);
  std::snprintf(memory, sizeof memory, "%.1f", r.peakMemoryMb);
  return quoteIfNeeded(r.map) + "," + quoteIfNeeded(r.scen) + "," + std::to_string(r.agents) + "," +
         quoteIfNeeded(r.solver) + "," + r.status + "," + opt(r.soc) + "," + opt(r.makespan) + "," +
         runtime + "," + std::to_string(r.expanded) + "," + memory;
}

std::vector<BenchRow> readBenchCsv(const std::string& path) {
  std::istringstream in(readInputFile(path));
  std::vector<BenchRow> rows;
  std::string line;
  int lineNo = 0;
  bool sawHeader = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!sawHeader) {
      if (line != csvHeader())
        throw InputError(path, lineNo,
                         "not a mapf bench CSV: the header must be '" + csvHeader() + "'");
      sawHeader = true;
      continue;
    }
    if (line.empty()) continue;  // a trailing blank line
    rows.push_back(parseRow(splitCsvLine(line, path, lineNo), path, lineNo));
  }
  if (!sawHeader) throw InputError(path, 0, "empty file (no CSV header)");
  return rows;
}

std::string mapName(const std::string& mapPath) {
  std::string n = fileBaseName(mapPath);
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".map") == 0) n.resize(n.size() - 4);
  return n;
}

bool naturalLess(const std::string& a, const std::string& b) {
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      size_t ei = i, ej = j;
      while (ei < a.size() && digit(a[ei])) ++ei;
      while (ej < b.size() && digit(b[ej])) ++ej;
      // Compare the runs as numbers: skip leading zeros, then longer is larger.
      size_t si = i, sj = j;
      while (si + 1 < ei && a[si] == '0') ++si;
      while (sj + 1 < ej && b[sj] == '0') ++sj;
      const std::string na = a.substr(si, ei - si), nb = b.substr(sj, ej - sj);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei;
      j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return j < b.size();
  return a < b;  // equal up to leading zeros: fall back to plain order
}

void sortRows(std::vector<BenchRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const BenchRow& x, const BenchRow& y) {
    const std::string mx = mapName(x.map), my = mapName(y.map);
    if (mx != my) return naturalLess(mx, my);
    if (x.scen != y.scen) return naturalLess(x.scen, y.scen);
    if (x.agents != y.agents) return x.agents < y.agents;
    return x.solver < y.solver;
  });
}

bool sameInstance(const BenchRow& a, const BenchRow& b) {
  return mapName(a.map) == mapName(b.map) && a.scen == b.scen && a.agents == b.agents &&
         a.solver == b.solver;
}

}  // namespace mapf::bench
