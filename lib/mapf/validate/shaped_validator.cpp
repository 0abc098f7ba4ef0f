#include <mapf/validate/shaped_validator.hpp>

#include <utility>

namespace mapf {

namespace {
ShapedValidator& registered() {
  static ShapedValidator v;
  return v;
}
}  // namespace

void registerShapedValidator(ShapedValidator validator) { registered() = std::move(validator); }

const ShapedValidator* shapedValidator() { return registered() ? &registered() : nullptr; }

}  // namespace mapf
