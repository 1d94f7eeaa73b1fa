#include "scene/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace swish {

namespace {

bool holds_assets(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "assets", ec);
}

}  // namespace

DataDir find_data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SWISH_DATA_DIR"); env != nullptr && *env != '\0') {
    const fs::path dir(env);
    return {dir.string(), "SWISH_DATA_DIR=" + dir.string()};
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // SWISH_DATA_FROM_BIN: the install's data folder relative to its bin folder.
  const fs::path installed = ec ? fs::path() : (exe.parent_path() / SWISH_DATA_FROM_BIN).lexically_normal();
  if (!installed.empty() && holds_assets(installed)) return {installed.string(), "beside the binary"};
  const fs::path source(SWISH_BUILD_DATA_DIR);
  if (holds_assets(source)) return {source.string(), "the source tree swish was built from"};
  return {installed.empty() ? source.string() : installed.string(),
          "not found: not in " +
              (installed.empty() ? std::string() : installed.string() + " (beside the binary) nor ") + source.string() +
              " (the source tree it was built from)"};
}

}  // namespace swish
