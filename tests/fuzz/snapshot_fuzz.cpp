// libFuzzer harness for what a snapshot baseline folder gives swish to
// read: an input starting with "S" is a state file (the rest, as bytes),
// any other a manifest.json. Each gives its value or a std::runtime_error
// naming the file; anything else (another exception, a crash, a sanitizer
// finding) is a bug.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "tools/snapshot/manifest.hpp"
#include "tools/snapshot/state_copy.hpp"

// libFuzzer calls this; declared here because no header declares it.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (!text.empty() && text[0] == 'S')
      (void)swish::snapshot::decode_state_copy(text.substr(1), "frame_00000.state");
    else
      (void)swish::snapshot::parse_manifest(text, "manifest.json");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
