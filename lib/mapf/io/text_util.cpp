#include <mapf/io/text_util.hpp>

#include <charconv>
#include <cmath>

namespace mapf {

std::string trimBlanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::optional<double> parseFiniteNumber(const std::string& text) {
  const std::string t = trimBlanks(text);
  if (t.empty()) return std::nullopt;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (*begin == '+') ++begin;  // from_chars does not take a leading '+'
  if (begin == end || *begin == '+' || (*begin == '-' && begin != t.data())) return std::nullopt;
  double d = 0;
  const auto r = std::from_chars(begin, end, d);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(d)) return std::nullopt;
  return d;
}

std::string oneLine(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 0x20 && c != 0x7f) || c == '\t') {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string fileBaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace mapf
