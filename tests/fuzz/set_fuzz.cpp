// libFuzzer harness for --set: each line of the input is one override,
// applied on top of the reference basket. The loader gives a Scene or a
// SceneError; anything else is a bug.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/limits.hpp"
#include "scene/scene_loader.hpp"

namespace {
const std::string& basket() {
  static const std::string text = [] {
    std::ifstream in(SWISH_SOURCE_DIR "/scenes/basket.toml");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}
}  // namespace

// libFuzzer calls this; declared here because no header declares it.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swish::set_memory_budget_bytes(std::uint64_t{64} << 20);
  std::vector<std::string> sets;
  std::stringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) sets.push_back(line);
  try {
    (void)swish::load_scene_text(basket(), "basket.toml", sets);
  } catch (const swish::SceneError&) {
  }
  return 0;
}
