#include "io/text_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swish::io {

namespace {
std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
// The umask, read without changing it (umask() would, for every thread).
mode_t process_umask() {
  static const mode_t mask = [] {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    return static_cast<mode_t>(022);
  }();
  return mask;
}
}  // namespace

WholeFile::WholeFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw std::runtime_error("an empty file name");
  fd_ = ::open(folder_of(path_).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd_ < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    part_ = path_ + ".part";
    fd_ = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) {
    const int err = errno;
    part_.clear();
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(err));
  }
  // An unnamed file gets the mode asked less the umask, as a named one would.
  ::fchmod(fd_, 0644 & ~process_umask());
}

WholeFile::~WholeFile() {
  if (!committed_) discard();
}

void WholeFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!part_.empty()) ::unlink(part_.c_str());
  part_.clear();
}

void WholeFile::fail(const std::string& what, int err) {
  discard();
  throw std::runtime_error(path_ + ": " + what + ": " + std::strerror(err) +
                           (err == ENOSPC  ? " (the disk is full)"
                            : err == EFBIG ? " (a file-size limit)"
                                           : ""));
}

void WholeFile::write(const void* data, std::size_t n) {
  if (fd_ < 0) throw std::runtime_error(path_ + ": written after it failed");
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("writing failed", errno);
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

std::string WholeFile::proc_path() const { return "/proc/self/fd/" + std::to_string(fd_); }

void WholeFile::commit() {
  if (fd_ < 0) throw std::runtime_error(path_ + ": committed after it failed");
  // No fsync: a name that appears only once the file is whole is what is
  // promised (a frame a millisecond dearer would not pay for surviving a
  // power cut).
  if (part_.empty()) {
    // Name the unnamed file: link it under a temporary name, then rename
    // over the target (linkat cannot replace a file).
    part_ = path_ + ".part";
    ::unlink(part_.c_str());
    const std::string self = proc_path();
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, part_.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      const int err = errno;
      part_.clear();
      fail("cannot name the file", err);
    }
  }
  if (::rename(part_.c_str(), path_.c_str()) != 0) fail("cannot name the file", errno);
  part_.clear();
  const int closed = ::close(fd_);
  fd_ = -1;
  committed_ = true;
  if (closed != 0) {
    const int err = errno;
    ::unlink(path_.c_str());
    throw std::runtime_error(path_ + ": writing failed: " + std::strerror(err));
  }
}

void write_file_whole(const std::string& path, const void* data, std::size_t n) {
  WholeFile f(path);
  f.write(data, n);
  f.commit();
}

void write_text_whole(const std::string& path, const std::string& text) {
  write_file_whole(path, text.data(), text.size());
}

std::string file_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT || errno == ENOTDIR ? "no such file"
                                               : std::string("cannot be read: ") + std::strerror(errno);
  if (S_ISDIR(st.st_mode)) return "is a folder, not a file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a device, pipe or socket)";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string("cannot be read: ") + std::strerror(errno);
  ::close(fd);
  return "";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

std::string last_lines(const std::string& text, int n) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find_first_not_of(" \t\r"), b = line.find_last_not_of(" \t\r-");
    if (a == std::string::npos || b < a) continue;
    line = line.substr(a, b - a + 1);
    // ffmpeg's "Last message repeated 16 times" says nothing new.
    if (line.rfind("Last message repeated", 0) == 0 || (!lines.empty() && lines.back() == line)) continue;
    lines.push_back(line);
  }
  std::string out;
  for (std::size_t k = lines.size() > static_cast<std::size_t>(n) ? lines.size() - n : 0; k < lines.size(); ++k)
    out += (out.empty() ? "" : "; ") + lines[k];
  return out;
}

}  // namespace swish::io
