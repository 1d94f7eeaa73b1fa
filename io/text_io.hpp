#pragma once
// Files written whole: a reader never sees half of one, and no failure
// leaves a half file under the final name or a temporary file behind.
// Small text files are read back (a child's complaint).

#include <cstdint>
#include <string>
#include <vector>

namespace swish::io {

// A file being written. It is opened as an unnamed file in the target's
// folder (O_TMPFILE), so that even a kill -9 leaves nothing; where the file
// system cannot do that, as "<path>.part". commit() gives it its name
// (replacing an older file at once); destroying it uncommitted removes it.
class WholeFile {
 public:
  // Throws std::runtime_error naming the path when the folder is not writable.
  explicit WholeFile(std::string path);
  ~WholeFile();
  WholeFile(const WholeFile&) = delete;
  WholeFile& operator=(const WholeFile&) = delete;
  // Appends; throws std::runtime_error naming the path (disk full, file-size
  // limit) after removing what was written.
  void write(const void* data, std::size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  // Flushes and names the file; throws as write() does.
  void commit();
  // The descriptor, for a child process to write through /proc/self/fd/N.
  int fd() const { return fd_; }
  // A path another process can open to write this very file.
  std::string proc_path() const;

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  void discard();
  std::string path_, part_;  // part_: the temporary name, when not unnamed
  int fd_ = -1;
  bool committed_ = false;
};

// Writes `bytes` to `path` whole.
void write_file_whole(const std::string& path, const void* data, std::size_t n);
void write_text_whole(const std::string& path, const std::string& text);

// Why a file given as input cannot be read, in the words every input file
// is refused with ("no such file", "is a folder, not a file", "is not a
// regular file ...", "cannot be read: Permission denied"); "" when it can
// be opened for reading.
std::string file_problem(const std::string& path);

// A file's text ("" if unreadable), trailing newlines dropped.
std::string read_text(const std::string& path);

// The last n non-empty, distinct lines of a text, joined by "; " ("" if none).
std::string last_lines(const std::string& text, int n);

}  // namespace swish::io
