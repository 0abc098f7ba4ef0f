#pragma once
// What values a solver parameter accepts. Solvers declare one per parameter, and a value is
// checked when it is set (Solver::setParam), so that a bad value is refused before anything
// is solved rather than failing, or being taken for something else, at solve time.
#include <string>
#include <vector>

namespace mapf {

class ParamDomain {
 public:
  /// A switch: on or off (also true/false, yes/no, 1/0).
  static ParamDomain onOff();
  /// One of `words`; with `orOnOff`, a switch's words too.
  static ParamDomain oneOf(std::vector<std::string> words, bool orOnOff = false);
  /// A whole number from `min` to `max` (written as any number: "16", "1e6", "4.0").
  static ParamDomain integer(double min, double max);
  /// A finite number from `min` to `max`.
  static ParamDomain real(double min, double max);

  /// Whether `value` is one of the accepted values.
  bool accepts(const std::string& value) const;
  /// The accepted values in words: "on or off", "cg, dg or wdg", "an integer from 0 to 16".
  std::string describe() const;

 private:
  enum class Kind { Words, Integer, Real };
  Kind kind_ = Kind::Words;
  std::vector<std::string> words_;
  bool onOff_ = false;
  double min_ = 0, max_ = 0;
};

/// Reads a switch's value into `out`: true for on/true/yes/1, false for off/false/no/0.
/// Returns false (and leaves `out` alone) for any other text.
bool parseOnOff(const std::string& value, bool& out);

}  // namespace mapf
