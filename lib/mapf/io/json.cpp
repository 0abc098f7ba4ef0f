#include <mapf/io/json.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <mapf/io/input_file.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::json {

const char* typeName(Type t) {
  switch (t) {
    case Type::Null: return "null";
    case Type::Bool: return "a boolean";
    case Type::Number: return "a number";
    case Type::String: return "a string";
    case Type::Array: return "a list";
    case Type::Object: return "an object";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------
// Value

namespace {
[[noreturn]] void wrongType(Type want, Type have) {
  throw std::logic_error(std::string("JSON value is ") + typeName(have) + ", not " +
                         typeName(want));
}
}  // namespace

bool Value::isInteger() const {
  if (!isNumber()) return false;
  const double d = std::get<double>(data_);
  return std::isfinite(d) && std::floor(d) == d && std::fabs(d) <= 9007199254740992.0;
}

bool Value::asBool() const {
  if (!isBool()) wrongType(Type::Bool, type());
  return std::get<bool>(data_);
}
double Value::asNumber() const {
  if (!isNumber()) wrongType(Type::Number, type());
  return std::get<double>(data_);
}
const std::string& Value::asString() const {
  if (!isString()) wrongType(Type::String, type());
  return std::get<std::string>(data_);
}
const Array& Value::items() const {
  if (!isArray()) wrongType(Type::Array, type());
  return std::get<Array>(data_);
}
Array& Value::items() {
  if (!isArray()) wrongType(Type::Array, type());
  return std::get<Array>(data_);
}
const Object& Value::members() const {
  if (!isObject()) wrongType(Type::Object, type());
  return std::get<Object>(data_);
}
Object& Value::members() {
  if (!isObject()) wrongType(Type::Object, type());
  return std::get<Object>(data_);
}

const Value* Value::find(const std::string& key) const {
  if (!isObject()) return nullptr;
  for (const Member& m : std::get<Object>(data_))
    if (m.first == key) return &m.second;
  return nullptr;
}

Value& Value::operator[](const std::string& key) {
  Object& obj = members();
  for (Member& m : obj)
    if (m.first == key) return m.second;
  obj.emplace_back(key, Value());
  return obj.back().second;
}

// ---------------------------------------------------------------------------------------
// Parser: recursive descent over the text, counting lines.

namespace {

constexpr int kMaxDepth = 256;  // deeper nesting is rejected instead of exhausting the stack

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  Value document() {
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // UTF-8 byte order mark
    skipBlanks();
    if (atEnd()) fail(line_, "file is empty (expected a JSON value)");
    Value v = value(0);
    skipBlanks();
    if (!atEnd()) fail(line_, "extra text after the JSON value: " + shown());
    return v;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw InputError(file_, line, msg);
  }
  bool atEnd() const { return pos_ >= s_.size(); }
  char peek() const { return s_[pos_]; }

  /// The next character, described for an error message.
  std::string shown() const {
    if (atEnd()) return "end of file";
    const unsigned char c = static_cast<unsigned char>(peek());
    if (c < 0x20 || c >= 0x7f) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "byte 0x%02x", c);
      return buf;
    }
    return std::string("'") + peek() + "'";
  }

  void skipBlanks() {
    while (!atEnd()) {
      const char c = peek();
      if (c == '\n') ++line_;
      else if (c != ' ' && c != '\t' && c != '\r') break;
      ++pos_;
    }
  }

  void expectLiteral(const char* word) {
    const std::string w(word);
    if (s_.compare(pos_, w.size(), w) != 0) fail(line_, "unexpected text " + shown() + " (expected a JSON value)");
    pos_ += w.size();
  }

  Value value(int depth) {
    if (depth > kMaxDepth) fail(line_, "lists and objects nested too deeply");
    if (atEnd()) fail(line_, "unexpected end of file (expected a value)");
    const int line = line_;
    Value v;
    switch (peek()) {
      case '{': v = object(depth); break;
      case '[': v = array(depth); break;
      case '"': v = Value(string()); break;
      case 't': expectLiteral("true"); v = Value(true); break;
      case 'f': expectLiteral("false"); v = Value(false); break;
      case 'n': expectLiteral("null"); break;
      case '/': fail(line_, "comments are not allowed in JSON");
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9')) {
          v = Value(number());
          break;
        }
        fail(line_, "unexpected " + shown() + " (expected a value)");
    }
    v.setLine(line);
    return v;
  }

  Value object(int depth) {
    const int openLine = line_;
    ++pos_;  // '{'
    Object members;
    members.reserve(4);
    std::set<std::string> seen;  // used only for large objects (linear check otherwise)
    skipBlanks();
    if (!atEnd() && peek() == '}') {
      ++pos_;
      return Value(std::move(members));
    }
    while (true) {
      skipBlanks();
      if (atEnd()) fail(openLine, "object opened here is never closed");
      if (peek() != '"') fail(line_, "expected a key in double quotes, got " + shown());
      const int keyLine = line_;
      std::string key = string();
      if (isDuplicate(members, seen, key)) fail(keyLine, "duplicate key \"" + key + "\"");
      skipBlanks();
      if (atEnd() || peek() != ':') fail(line_, "expected ':' after key \"" + key + "\", got " + shown());
      ++pos_;
      skipBlanks();
      Value v = value(depth + 1);
      members.emplace_back(std::move(key), std::move(v));
      skipBlanks();
      if (atEnd()) fail(openLine, "object opened here is never closed");
      if (peek() == ',') {
        ++pos_;
        skipBlanks();
        if (!atEnd() && peek() == '}') fail(line_, "trailing comma before '}'");
        continue;
      }
      if (peek() == '}') {
        ++pos_;
        return Value(std::move(members));
      }
      fail(line_, "expected ',' or '}' in object, got " + shown());
    }
  }

  static bool isDuplicate(const Object& members, std::set<std::string>& seen,
                          const std::string& key) {
    constexpr size_t kLinear = 32;
    if (members.size() < kLinear) {
      for (const Member& m : members)
        if (m.first == key) return true;
      return false;
    }
    if (seen.empty())
      for (const Member& m : members) seen.insert(m.first);
    return !seen.insert(key).second;
  }

  Value array(int depth) {
    const int openLine = line_;
    ++pos_;  // '['
    Array items;
    skipBlanks();
    if (!atEnd() && peek() == ']') {
      ++pos_;
      return Value(std::move(items));
    }
    while (true) {
      skipBlanks();
      if (atEnd()) fail(openLine, "list opened here is never closed");
      items.push_back(value(depth + 1));
      skipBlanks();
      if (atEnd()) fail(openLine, "list opened here is never closed");
      if (peek() == ',') {
        ++pos_;
        skipBlanks();
        if (!atEnd() && peek() == ']') fail(line_, "trailing comma before ']'");
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        return Value(std::move(items));
      }
      fail(line_, "expected ',' or ']' in list, got " + shown());
    }
  }

  static int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  unsigned hex4() {
    if (pos_ + 4 > s_.size()) fail(line_, "\\u must be followed by 4 hex digits");
    unsigned u = 0;
    for (int i = 0; i < 4; ++i) {
      const int d = hexDigit(s_[pos_ + i]);
      if (d < 0) fail(line_, "\\u must be followed by 4 hex digits");
      u = u * 16 + unsigned(d);
    }
    pos_ += 4;
    return u;
  }

  static void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  /// The length of the well-formed UTF-8 sequence starting at s[i] (a byte >= 0x80), or 0:
  /// no overlong forms, no UTF-16 surrogates, nothing above U+10FFFF.
  static size_t utf8Length(const std::string& s, size_t i) {
    const auto byte = [&](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
    const unsigned b0 = byte(i);
    size_t n;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
    else if (b0 >= 0xE0 && b0 <= 0xEF) {
      n = 3;
      if (b0 == 0xE0) lo = 0xA0;
      if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
      n = 4;
      if (b0 == 0xF0) lo = 0x90;
      if (b0 == 0xF4) hi = 0x8F;
    } else {
      return 0;
    }
    if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
    for (size_t k = 2; k < n; ++k)
      if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
    return n;
  }

  std::string string() {
    const int openLine = line_;
    ++pos_;  // '"'
    std::string out;
    while (true) {
      if (atEnd()) fail(openLine, "string opened here is never closed");
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (c == '\n') fail(openLine, "string opened here is not closed on its line");
      if (static_cast<unsigned char>(c) < 0x20)
        fail(line_, "control character in a string (write it as an escape such as \\t)");
      if (static_cast<unsigned char>(c) >= 0x80) {  // JSON text is UTF-8 (RFC 8259, section 8.1)
        const size_t n = utf8Length(s_, pos_ - 1);
        if (n == 0) fail(line_, "a string holds bytes that are not UTF-8");
        out.append(s_, pos_ - 1, n);
        pos_ += n - 1;
        continue;
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      if (atEnd()) fail(openLine, "string opened here is never closed");
      const char e = s_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {  // high surrogate: a low one must follow
            if (s_.compare(pos_, 2, "\\u") != 0) fail(line_, "lone UTF-16 surrogate in \\u escape");
            pos_ += 2;
            const unsigned lo = hex4();
            if (lo < 0xDC00 || lo >= 0xE000) fail(line_, "lone UTF-16 surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            fail(line_, "lone UTF-16 surrogate in \\u escape");
          }
          appendUtf8(out, cp);
          break;
        }
        default: fail(line_, std::string("invalid escape \\") + e + " in a string");
      }
    }
  }

  static bool isDigit(char c) { return c >= '0' && c <= '9'; }

  /// Roughly log10 of a well-formed number's magnitude (only its sign matters here).
  static long decimalMagnitude(const std::string& t) {
    const size_t e = t.find_first_of("eE");
    const std::string mantissa = t.substr(0, e);
    long exp = 0;
    if (e != std::string::npos) {
      const std::string digits = t.substr(e + 1);
      for (char c : digits)
        if (isDigit(c) && exp < 100000) exp = exp * 10 + (c - '0');
      if (digits[0] == '-') exp = -exp;
    }
    // Position of the first significant digit relative to the decimal point.
    const size_t dot = mantissa.find('.');
    const size_t intEnd = dot == std::string::npos ? mantissa.size() : dot;
    long lead = 0;
    bool found = false;
    for (size_t i = 0; i < mantissa.size() && !found; ++i) {
      if (!isDigit(mantissa[i]) || mantissa[i] == '0') continue;
      found = true;
      lead = i < intEnd ? long(intEnd - i) : -long(i - intEnd - 1);
    }
    return found ? lead + exp : -1;
  }

  // JSON number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  double number() {
    const size_t start = pos_;
    auto bad = [&](const std::string& why) { fail(line_, "malformed number: " + why); };
    if (peek() == '-') ++pos_;
    if (atEnd() || !isDigit(peek())) bad("a digit must follow '-'");
    if (peek() == '0') {
      ++pos_;
      if (!atEnd() && isDigit(peek())) bad("leading zeros are not allowed");
    } else {
      while (!atEnd() && isDigit(peek())) ++pos_;
    }
    if (!atEnd() && peek() == '.') {
      ++pos_;
      if (atEnd() || !isDigit(peek())) bad("a digit must follow '.'");
      while (!atEnd() && isDigit(peek())) ++pos_;
    }
    if (!atEnd() && (peek() == 'e' || peek() == 'E')) {
      ++pos_;
      if (!atEnd() && (peek() == '+' || peek() == '-')) ++pos_;
      if (atEnd() || !isDigit(peek())) bad("the exponent needs digits");
      while (!atEnd() && isDigit(peek())) ++pos_;
    }
    double d = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + pos_, d);
    if (r.ec == std::errc::result_out_of_range) {
      // Underflow to zero is harmless; overflow is not representable.
      if (decimalMagnitude(s_.substr(start, pos_ - start)) > 0) bad("too large for a double");
      d = 0;
    } else if (r.ec != std::errc() || r.ptr != s_.data() + pos_) {
      bad("cannot read '" + s_.substr(start, pos_ - start) + "'");
    }
    return d;
  }

  const std::string& s_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

Value parse(const std::string& text, const std::string& fileName) {
  return Parser(text, fileName).document();
}

std::string readTextFile(const std::string& path) { return readInputFile(path); }

Value parseFile(const std::string& path) { return parse(readTextFile(path), path); }

// ---------------------------------------------------------------------------------------
// Writer

std::string formatNumber(double d) {
  if (!std::isfinite(d)) return "null";
  if (std::floor(d) == d && std::fabs(d) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(d));
    return buf;
  }
  // Shortest text that reads back to exactly d.
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

namespace {

bool isScalar(const Value& v) { return !v.isArray() && !v.isObject(); }

void writeValue(std::string& out, const Value& v, bool pretty, int indent, int level) {
  const auto newline = [&](int lvl) {
    out += '\n';
    out.append(size_t(indent) * size_t(lvl), ' ');
  };
  switch (v.type()) {
    case Type::Null: out += "null"; return;
    case Type::Bool: out += v.asBool() ? "true" : "false"; return;
    case Type::Number: out += formatNumber(v.asNumber()); return;
    case Type::String: out += quote(v.asString()); return;
    case Type::Array: {
      const Array& a = v.items();
      bool inline_ = !pretty;
      if (pretty) {  // a list of scalars stays on one line: [3, 5]
        inline_ = true;
        for (const Value& x : a) inline_ = inline_ && isScalar(x);
      }
      out += '[';
      for (size_t i = 0; i < a.size(); ++i) {
        if (i) out += inline_ && pretty ? ", " : ",";
        if (!inline_) newline(level + 1);
        writeValue(out, a[i], pretty, indent, level + 1);
      }
      if (!inline_ && !a.empty()) newline(level);
      out += ']';
      return;
    }
    case Type::Object: {
      const Object& o = v.members();
      out += '{';
      for (size_t i = 0; i < o.size(); ++i) {
        if (i) out += ',';
        if (pretty) newline(level + 1);
        out += quote(o[i].first);
        out += pretty ? ": " : ":";
        writeValue(out, o[i].second, pretty, indent, level + 1);
      }
      if (pretty && !o.empty()) newline(level);
      out += '}';
      return;
    }
  }
}

}  // namespace

std::string write(const Value& v, bool pretty, int indent) {
  std::string out;
  writeValue(out, v, pretty, indent, 0);
  return out;
}

// ---------------------------------------------------------------------------------------
// Source and ObjectReader

void Source::fail(const Value& at, const std::string& message) const {
  throw InputError(file, at.line(), message);
}

const Value& Source::expect(const Value& v, Type t, const std::string& what) const {
  if (v.type() != t) fail(v, what + " must be " + typeName(t) + ", not " + typeName(v.type()));
  return v;
}

double Source::number(const Value& v, const std::string& what) const {
  return expect(v, Type::Number, what).asNumber();
}

int Source::integer(const Value& v, const std::string& what) const {
  const double d = number(v, what);
  if (!v.isInteger() || d < -2147483648.0 || d > 2147483647.0)
    fail(v, what + " must be an integer, not " + formatNumber(d));
  return static_cast<int>(d);
}

const std::string& Source::string(const Value& v, const std::string& what) const {
  return expect(v, Type::String, what).asString();
}

bool Source::boolean(const Value& v, const std::string& what) const {
  return expect(v, Type::Bool, what).asBool();
}

ObjectReader::ObjectReader(const Source& src, const Value& object, std::string what)
    : src_(src), object_(object), what_(std::move(what)) {
  src_.expect(object_, Type::Object, what_);
  asked_.reserve(8);
}

const Value* ObjectReader::optional(const std::string& key) {
  asked_.push_back(key);
  return object_.find(key);
}

const Value& ObjectReader::required(const std::string& key) {
  const Value* v = optional(key);
  if (!v) src_.fail(object_, what_ + " has no \"" + key + "\"");
  return *v;
}

void ObjectReader::finish() const {
  for (const Member& m : object_.members()) {
    bool known = false;
    for (const std::string& k : asked_) known = known || k == m.first;
    if (known) continue;
    std::string keys;
    for (const std::string& k : asked_) keys += (keys.empty() ? "" : ", ") + ("\"" + k + "\"");
    src_.fail(m.second, "unknown key \"" + m.first + "\" in " + what_ + " (known keys: " + keys + ")");
  }
}

}  // namespace mapf::json
