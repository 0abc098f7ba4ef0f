#include <mapf/solvers/param_domain.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <mapf/io/json.hpp>
#include <mapf/io/text_util.hpp>

namespace mapf {

bool parseOnOff(const std::string& value, bool& out) {
  if (value == "on" || value == "true" || value == "yes" || value == "1") {
    out = true;
    return true;
  }
  if (value == "off" || value == "false" || value == "no" || value == "0") {
    out = false;
    return true;
  }
  return false;
}

ParamDomain ParamDomain::onOff() { return oneOf({}, true); }

ParamDomain ParamDomain::oneOf(std::vector<std::string> words, bool orOnOff) {
  ParamDomain d;
  d.kind_ = Kind::Words;
  d.words_ = std::move(words);
  d.onOff_ = orOnOff;
  return d;
}

ParamDomain ParamDomain::integer(double min, double max) {
  ParamDomain d;
  d.kind_ = Kind::Integer;
  d.min_ = min;
  d.max_ = max;
  return d;
}

ParamDomain ParamDomain::real(double min, double max) {
  ParamDomain d;
  d.kind_ = Kind::Real;
  d.min_ = min;
  d.max_ = max;
  return d;
}

bool ParamDomain::accepts(const std::string& value) const {
  if (kind_ == Kind::Words) {
    bool ignored;
    return (onOff_ && parseOnOff(value, ignored)) ||
           std::find(words_.begin(), words_.end(), value) != words_.end();
  }
  const std::optional<double> v = parseFiniteNumber(value);
  if (!v || *v < min_ || *v > max_) return false;
  return kind_ == Kind::Real || *v == std::floor(*v);
}

namespace {
// Whole bounds in full ("9007199254740992", not "9.007199254740992e+15").
std::string bound(double d) {
  if (d != std::floor(d) || std::fabs(d) >= 1e18) return json::formatNumber(d);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", d);
  return buf;
}

// "a, b or c"
std::string alternatives(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}
}  // namespace

std::string ParamDomain::describe() const {
  const std::string lo = bound(min_), hi = bound(max_);
  switch (kind_) {
    case Kind::Words: {
      std::vector<std::string> words;
      if (onOff_) words = {"on", "off"};
      words.insert(words.end(), words_.begin(), words_.end());
      return alternatives(words);
    }
    case Kind::Integer: return "an integer from " + lo + " to " + hi;
    case Kind::Real:
      return std::isinf(max_) ? "a finite number >= " + lo : "a number from " + lo + " to " + hi;
  }
  return "";
}

}  // namespace mapf
