#include "tools/swish/outputs.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "scene/scene_error.hpp"

namespace swish::cli {

namespace fs = std::filesystem;

namespace {
std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}
}  // namespace

void check_output_file(const std::string& option, const std::string& path, const std::vector<std::string>& extensions) {
  const std::string what = option + " " + (path.empty() ? "\"\"" : path) + ": ";
  if (path.empty()) throw SceneError(what + "an empty file name");
  if (!extensions.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& e : extensions) {
      ok |= ends_with(path, e);
      list += (list.empty() ? "" : ", ") + e;
    }
    if (!ok) throw SceneError(what + "the file name must end in " + list);
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw SceneError(what + "is a folder, not a file");
  const std::string dir = folder_of(path);
  if (::stat(dir.c_str(), &st) != 0) throw SceneError(what + "its folder " + dir + " does not exist");
  if (!S_ISDIR(st.st_mode)) throw SceneError(what + dir + " is not a folder");
  // Try it: an unnamed file there (nothing left behind), else a named one.
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    const std::string probe = path + ".part";
    fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd >= 0) ::unlink(probe.c_str());
  }
  if (fd < 0) throw SceneError(what + "cannot write a file in " + dir + ": " + std::strerror(errno));
  ::close(fd);
}

void check_output_folder(const std::string& option, const std::string& dir) {
  const std::string what = option + " " + (dir.empty() ? "\"\"" : dir) + ": ";
  if (dir.empty()) throw SceneError(what + "an empty folder name");
  struct stat st {};
  std::string at = dir;
  while (!at.empty() && at.back() == '/' && at.size() > 1) at.pop_back();
  // The nearest folder that exists is where the new ones would be made.
  while (::stat(at.c_str(), &st) != 0 && at != "." && at != "/") at = folder_of(at);
  if (!S_ISDIR(st.st_mode)) throw SceneError(what + at + " is not a folder");
  if (::access(at.c_str(), W_OK | X_OK) != 0)
    throw SceneError(what + "cannot write in " + at + ": " + std::strerror(errno));
}

OutputFolder::OutputFolder(const std::string& option, std::string dir, bool force)
    : option_(option), dir_(std::move(dir)) {
  const std::string what = option_ + " " + (dir_.empty() ? "\"\"" : dir_) + ": ";
  if (dir_.empty()) throw SceneError(what + "an empty folder name");
  struct stat st {};
  if (::stat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw SceneError(what + "exists and is not a folder");
  } else {
    std::error_code ec;
    created_ = fs::create_directories(dir_, ec);
    if (ec) throw SceneError(what + "cannot make the folder: " + ec.message());
  }
  fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw SceneError(what + "cannot open the folder: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw SceneError(what + "another swish run is writing into this folder; wait for it or choose another");
  }
  if (::access(dir_.c_str(), W_OK) != 0)
    throw SceneError(what + "cannot write into the folder: " + std::strerror(errno));
  std::error_code ec;
  if (!force && !fs::is_empty(dir_, ec))
    throw SceneError(what + "the folder is not empty (use --force to replace what is there)");
}

OutputFolder::~OutputFolder() {
  // A folder this run made and left empty (it failed before a frame) goes.
  std::error_code ec;
  if (created_ && !keep_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
  if (fd_ >= 0) ::close(fd_);
}

void OutputFolder::clear_earlier_run(const std::vector<std::string>& also) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.rfind("frame_", 0) == 0 && (ends_with(name, ".png") || ends_with(name, ".png.part"));
    if (frame || ends_with(name, ".part")) fs::remove(entry.path(), ec);
  }
  for (const std::string& f : also)
    if (!f.empty() && fs::equivalent(folder_of(f), dir_, ec)) fs::remove(f, ec);
}

}  // namespace swish::cli
