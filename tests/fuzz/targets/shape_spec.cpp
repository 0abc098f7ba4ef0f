// io/shape_spec: a shape description in the compact form (--shape) or, when the input starts
// with '{', as an instance file's "shape" object. A description that is accepted must build
// as geometry's Shape, whose describe() is the description's text, and that text must read
// back to itself (Agent::shape carries it to the solvers and the validator).
#include <mapf/geometry/shape.hpp>
#include <mapf/io/json.hpp>
#include <mapf/io/shape_spec.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

namespace {

void checkAccepted(const ShapeSpec& spec) {
  try {
    const std::string again = parseShapeSpecText(spec.text).text;
    if (again != spec.text) throw ContractBreach("\"" + spec.text + "\" reads back as \"" + again + "\"");
    const std::string built = geometry::makeShape(spec).describe();
    if (built != spec.text) throw ContractBreach("\"" + spec.text + "\" builds the shape \"" + built + "\"");
  } catch (const ContractBreach&) {
    throw;
  } catch (const std::exception& e) {
    throw ContractBreach("the accepted shape \"" + spec.text + "\" fails: " + e.what());
  }
}

}  // namespace

void shapeSpec(const std::string& data) {
  if (!data.empty() && data[0] == '{') {
    readCleanly([&] {
      const json::Source src{inputDir() + "/input.json"};
      checkAccepted(readShapeSpecJson(json::parse(data, src.file), src, "shape"));
    });
    return;
  }
  ShapeSpec spec;
  try {
    spec = parseShapeSpecText(data);
  } catch (const ShapeSpecError&) {
    return;  // the tool prints "--shape: <why>" and exits with code 2
  } catch (const std::exception& e) {
    throw ContractBreach(std::string("not a ShapeSpecError but ") + typeid(e).name() + ": " + e.what());
  }
  checkAccepted(spec);
}

}  // namespace mapf::fuzz
