#pragma once
// Tiny helpers for the JSON the tool prints (stats objects): one flat object, keys in order.
#include <string>

#include <mapf/io/json.hpp>

namespace mapf::cli {

inline std::string jsonString(const std::string& s) { return json::quote(s); }
inline std::string jsonNumber(double v) { return json::formatNumber(v); }

class JsonObject {
 public:
  JsonObject& add(const std::string& k, const std::string& v) { return raw(k, jsonString(v)); }
  JsonObject& add(const std::string& k, const char* v) { return raw(k, jsonString(v)); }
  JsonObject& add(const std::string& k, bool v) { return raw(k, v ? "true" : "false"); }
  JsonObject& add(const std::string& k, double v) { return raw(k, jsonNumber(v)); }
  JsonObject& add(const std::string& k, long long v) { return raw(k, std::to_string(v)); }
  JsonObject& add(const std::string& k, int v) { return raw(k, std::to_string(v)); }
  JsonObject& null(const std::string& k) { return raw(k, "null"); }
  JsonObject& raw(const std::string& k, const std::string& v) {
    body_ += (body_.empty() ? "" : ", ") + jsonString(k) + ": " + v;
    return *this;
  }
  std::string str() const { return "{" + body_ + "}"; }

 private:
  std::string body_;
};

}  // namespace mapf::cli
