// libFuzzer harness for the scene loader: the input is a scene file's text.
// Whatever it is, the loader gives a Scene or a SceneError; anything else (a
// crash, a sanitizer finding, another exception) is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/limits.hpp"
#include "scene/scene_loader.hpp"

// libFuzzer calls this; declared here because no header declares it.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A small budget: a net the fuzzer asks for is refused, not built.
  swish::set_memory_budget_bytes(std::uint64_t{64} << 20);
  try {
    (void)swish::load_scene_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  } catch (const swish::SceneError&) {
  }
  return 0;
}
