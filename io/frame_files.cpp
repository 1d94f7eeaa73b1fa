#include "io/frame_files.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>

namespace swish::io {

std::string frame_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, kFrameFilePattern, index);
  return name;
}

std::string frame_path(const std::string& dir, int index) { return dir + "/" + frame_file_name(index); }

bool is_frame_file_name(std::string_view name) {
  constexpr std::string_view head = "frame_", tail = ".png";
  if (name.size() < head.size() + 5 + tail.size() || name.substr(0, head.size()) != head ||
      name.substr(name.size() - tail.size()) != tail)
    return false;
  for (char c : name.substr(head.size(), name.size() - head.size() - tail.size()))
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

int count_frame_files(const std::string& dir) {
  std::error_code ec;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    n += is_frame_file_name(e.path().filename().string());
  return n;
}

}  // namespace swish::io
