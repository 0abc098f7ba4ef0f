// io/graphml: a roadmap read with the file's weights and with Euclidean lengths.
#include <mapf/io/graphml.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

void graphMl(const std::string& data) {
  const std::string path = writeInput("input.graphml", data);
  readCleanly([&] { readGraphMl(path, EdgeWeights::FromFile); });
  readCleanly([&] { readGraphMl(path, EdgeWeights::Euclidean); });
}

}  // namespace mapf::fuzz
