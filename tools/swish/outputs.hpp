#pragma once
// Output targets, checked before the first step so that a bad one is bad
// input (exit 2, naming the option and the path) and never a failure after
// the work; and output folders that hold exactly one run.

#include <string>
#include <vector>

namespace swish::cli {

// Checks that `path` (given as `option`) can be written as a file: not empty,
// not a folder, in a folder that exists and takes a new file (tried by
// creating and removing an unnamed file there). `extensions`, when given,
// are the endings allowed (".mp4"). Throws SceneError naming the option.
void check_output_file(const std::string& option, const std::string& path,
                       const std::vector<std::string>& extensions = {});

// Checks that `dir` can be a folder this run writes into: an existing
// writable folder, or one that can be made in the nearest folder that exists. Throws SceneError.
void check_output_folder(const std::string& option, const std::string& dir);

// A folder a run writes its frames into, held by this run alone: made if
// absent, locked (flock on the folder itself, which the kernel releases
// when the process ends however it ends, so a killed run leaves no stale
// lock), and refused when not empty unless `force`.
class OutputFolder {
 public:
  // Throws SceneError naming the option: not a folder, cannot be made,
  // in use by another run, not empty without `force`.
  OutputFolder(const std::string& option, std::string dir, bool force);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  // With force: removes an earlier run's frames (frame_*.png), temporary
  // files (*.part) and `also` (its summary), so that the folder holds this
  // run alone. Call once every input is checked.
  void clear_earlier_run(const std::vector<std::string>& also = {});
  // Keeps the folder even when nothing was written into it.
  void keep() { keep_ = true; }
  const std::string& path() const { return dir_; }

 private:
  std::string option_, dir_;
  int fd_ = -1;
  bool created_ = false, keep_ = false;
};

}  // namespace swish::cli
