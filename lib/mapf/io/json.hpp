#pragma once
// A small JSON reader and writer for mapf's own files (instances, plans, stats).
// Every parsed value remembers the line it starts on, so a reader of the document can
// report semantic errors as "FILE:LINE: what is wrong" (see json::Source below).
// Objects keep their members in document order; duplicate keys are a parse error.
// Numbers are doubles; the writer prints integral values as integers and every other
// finite value in the shortest form that reads back to the same double. Strings must be
// UTF-8.
//
// Why not nlohmann-json (tried, on a 6.1 MB plan of 1000 agents): its DOM keeps no positions,
// so a line per value needs a newline-counting input iterator with a lookahead correction and
// about 140 lines that rebuild mapf's error messages from nlohmann's wording (they break when
// that wording changes); parsing was 1.5 times slower (0.117 s against 0.078 s) for the same
// amount of code (566 lines against 568); its writer prints 3.0 for 3, spreads [3, 5] over
// lines when indenting, and is not always shortest (305 of 100,000 random doubles differ).
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace mapf::json {

class Value;
using Array = std::vector<Value>;
using Member = std::pair<std::string, Value>;
using Object = std::vector<Member>;

enum class Type { Null, Bool, Number, String, Array, Object };
const char* typeName(Type t);  // "null", "a boolean", "a number", ...

class Value {
 public:
  Value() = default;  // null
  Value(std::nullptr_t) {}
  Value(bool b) : data_(b) {}
  Value(double d) : data_(d) {}
  template <typename T,
            std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  Value(T i) : data_(double(i)) {}
  Value(const char* s) : data_(std::string(s)) {}
  Value(std::string s) : data_(std::move(s)) {}
  Value(Array a) : data_(std::move(a)) {}
  Value(Object o) : data_(std::move(o)) {}
  static Value array() { return Value(Array{}); }
  static Value object() { return Value(Object{}); }

  Type type() const { return static_cast<Type>(data_.index()); }
  bool isNull() const { return type() == Type::Null; }
  bool isBool() const { return type() == Type::Bool; }
  bool isNumber() const { return type() == Type::Number; }
  bool isString() const { return type() == Type::String; }
  bool isArray() const { return type() == Type::Array; }
  bool isObject() const { return type() == Type::Object; }
  /// A number with no fractional part that a double holds exactly (|v| <= 2^53).
  bool isInteger() const;

  // Accessors; calling one on a value of another type throws std::logic_error.
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;
  const Array& items() const;
  Array& items();
  const Object& members() const;
  Object& members();

  /// The member named `key` of an object, or nullptr (also when this is not an object).
  const Value* find(const std::string& key) const;
  /// Builder: the member `key` of an object, appended (as null) when absent.
  Value& operator[](const std::string& key);
  /// Builder: appends to an array.
  void push(Value v) { items().push_back(std::move(v)); }

  /// 1-based line of the value's first character in the parsed text (0 when built in code).
  int line() const { return line_; }
  void setLine(int line) { line_ = line; }

 private:
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data_{nullptr};
  int line_ = 0;
};

/// Parses a whole JSON document. `fileName` is used in errors: InputError(fileName, line, ...).
Value parse(const std::string& text, const std::string& fileName);
/// Reads and parses a file; InputError(path, 0, "cannot open file") when unreadable.
Value parseFile(const std::string& path);
/// Reads a whole file into a string; throws InputError(path, 0, ...) when unreadable.
std::string readTextFile(const std::string& path);

/// Writes `v` as JSON text: compact on one line, or pretty with `indent` spaces per level.
/// Non-finite numbers (which JSON cannot express) are written as null.
std::string write(const Value& v, bool pretty = false, int indent = 2);
/// The number as JSON writes it: "3", "-0.5", "0.1", "1e+300".
std::string formatNumber(double d);
/// A JSON string literal with quotes and escapes.
std::string quote(const std::string& s);

/// Reading a parsed document with errors that name the file and the value's line.
/// Typical use:  Source src{path};  int n = src.integer(v, "agent 2: radius");
struct Source {
  std::string file;

  [[noreturn]] void fail(const Value& at, const std::string& message) const;
  /// Type checks: return the value when it has the type, else fail with
  /// "<what> must be <type>, not <actual type>".
  const Value& expect(const Value& v, Type t, const std::string& what) const;
  double number(const Value& v, const std::string& what) const;  // finite number
  int integer(const Value& v, const std::string& what) const;    // integral, fits an int
  const std::string& string(const Value& v, const std::string& what) const;
  bool boolean(const Value& v, const std::string& what) const;
};

/// The members of one object, read by name; every member not asked for is an error when
/// finish() is called (so a misspelt key never passes silently).
class ObjectReader {
 public:
  ObjectReader(const Source& src, const Value& object, std::string what);
  const Value* optional(const std::string& key);
  const Value& required(const std::string& key);
  /// Fails on the first member that was never asked for, naming the keys that were.
  void finish() const;
  const Value& value() const { return object_; }

 private:
  Source src_;
  const Value& object_;
  std::string what_;
  std::vector<std::string> asked_;
};

}  // namespace mapf::json
