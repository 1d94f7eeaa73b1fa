#pragma once
// The files of a snapshot baseline folder and of its report folder, and
// the changes to them that must lose nothing: an update is staged in
// BASELINE/.update and moved in only once every frame is drawn (a failed
// or interrupted update leaves the baseline as it was), then the files it
// no longer lists (stale alternatives, frames not asked for) are removed;
// a report folder is replaced by each run, and holds nothing but what
// swish writes there.

#include <string>
#include <vector>

#include "io/image.hpp"
#include "tools/snapshot/manifest.hpp"
#include "tools/snapshot/state_copy.hpp"

namespace swish::snapshot {

// "frame_00015.state", "frame_00015_2.png"
std::string state_file_name(int k);
std::string alternative_name(int k, int n);

// The images accepted for frame k that the folder holds, as names: the
// baseline frame_00015.png, then the alternatives _1, _2, ... while they
// follow on (so that one copied in by hand counts).
std::vector<std::string> image_files(const std::string& dir, int k);

// Whether `name` is a file a baseline folder's update owns: frames,
// alternatives, states, the manifest, the older renderer.txt.
bool is_baseline_file(const std::string& name);

class BaselineUpdate {
 public:
  enum class Mode { kReplace, kAddAlternative };
  // `next` is the manifest being made (its frames filled in by add());
  // with kAddAlternative it starts as the baseline's own.
  BaselineUpdate(std::string dir, Manifest next, Mode mode);
  ~BaselineUpdate();
  BaselineUpdate(const BaselineUpdate&) = delete;
  BaselineUpdate& operator=(const BaselineUpdate&) = delete;

  // Stages frame k. Replace: it becomes the frame's baseline. Add an
  // alternative: it is added as the next alternative unless `matches` (the
  // name of an image it already matches) is given, or becomes the baseline
  // of a frame that has none. Returns what was done, for the run's output.
  std::string add(int k, const io::Image& image, const StateCopy& state, std::uint64_t state_hash,
                  const std::string& matches = "");

  // Moves the staged files in, writes the manifest, removes what it no
  // longer lists; returns the names removed.
  std::vector<std::string> commit();

 private:
  std::string dir_, stage_;
  Manifest next_;
  Mode mode_;
  std::vector<std::string> staged_;  // names in stage_
  bool committed_ = false;
};

// Makes `dir` an empty report folder: removes an earlier run's report, and
// refuses (throws SceneError naming `option`) a folder holding anything
// else, so that --report . cannot empty the working folder.
void replace_report_folder(const std::string& option, const std::string& dir);

// Removes a report folder (all passed).
void remove_report_folder(const std::string& dir);

}  // namespace swish::snapshot
