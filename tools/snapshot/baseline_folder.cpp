#include "tools/snapshot/baseline_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <system_error>
#include <utility>

#include "io/frame_files.hpp"
#include "io/png_io.hpp"
#include "scene/scene_error.hpp"

namespace swish::snapshot {

namespace fs = std::filesystem;

namespace {

std::string stem_of(int k) {
  const std::string name = io::frame_file_name(k);
  return name.substr(0, name.size() - 4);
}

bool is_report_file(const std::string& name) {
  static const std::regex frame("frame_[0-9]{5,}(_[0-9]+)?\\.(png|state)");
  return std::regex_match(name, frame) || name == "summary.txt";
}

}  // namespace

std::string state_file_name(int k) { return stem_of(k) + ".state"; }

std::string alternative_name(int k, int n) { return stem_of(k) + "_" + std::to_string(n) + ".png"; }

std::vector<std::string> image_files(const std::string& dir, int k) {
  std::vector<std::string> out;
  if (fs::exists(dir + "/" + io::frame_file_name(k))) out.push_back(io::frame_file_name(k));
  for (int n = 1; fs::exists(dir + "/" + alternative_name(k, n)); ++n) out.push_back(alternative_name(k, n));
  return out;
}

bool is_baseline_file(const std::string& name) {
  static const std::regex file("frame_[0-9]{5,}(_[0-9]+)?\\.png|frame_[0-9]{5,}\\.state");
  return std::regex_match(name, file) || name == kManifestName || name == "renderer.txt";
}

BaselineUpdate::BaselineUpdate(std::string dir, Manifest next, Mode mode)
    : dir_(std::move(dir)), stage_(dir_ + "/.update"), next_(std::move(next)), mode_(mode) {
  fs::remove_all(stage_);  // an update killed earlier
  fs::create_directories(stage_);
  if (mode_ == Mode::kReplace) next_.frames.clear();
}

BaselineUpdate::~BaselineUpdate() {
  std::error_code ec;
  fs::remove_all(stage_, ec);
}

std::string BaselineUpdate::add(int k, const io::Image& image, const StateCopy& state, std::uint64_t state_hash,
                                const std::string& matches) {
  ImageEntry entry{io::frame_file_name(k), next_.gl_renderer, next_.gl_version, state_hash};
  FrameEntry* f = next_.frame(k);
  if (mode_ == Mode::kAddAlternative && f && !matches.empty()) return "matches " + matches + ", nothing added";
  if (mode_ == Mode::kAddAlternative && f) {
    int n = 1;
    while (fs::exists(dir_ + "/" + alternative_name(k, n)) ||
           std::any_of(f->images.begin(), f->images.end(),
                       [&](const ImageEntry& i) { return i.file == alternative_name(k, n); }))
      ++n;
    entry.file = alternative_name(k, n);
    io::write_png(stage_ + "/" + entry.file, image);
    staged_.push_back(entry.file);
    f->images.push_back(entry);
    return "alternative " + entry.file + " added";
  }
  FrameEntry fresh{k, state.t_s, state_hash, state_file_name(k), {entry}};
  io::write_png(stage_ + "/" + entry.file, image);
  write_state_copy(stage_ + "/" + fresh.state_file, state);
  staged_.push_back(entry.file);
  staged_.push_back(fresh.state_file);
  next_.frames.push_back(fresh);
  std::sort(next_.frames.begin(), next_.frames.end(),
            [](const FrameEntry& a, const FrameEntry& b) { return a.frame < b.frame; });
  return "baseline written";
}

std::vector<std::string> BaselineUpdate::commit() {
  for (const std::string& name : staged_) fs::rename(stage_ + "/" + name, dir_ + "/" + name);
  write_manifest(dir_, next_);
  committed_ = true;
  std::set<std::string> listed = {kManifestName};
  for (const FrameEntry& f : next_.frames) {
    listed.insert(f.state_file);
    for (const ImageEntry& i : f.images) listed.insert(i.file);
  }
  std::vector<std::string> removed;
  if (mode_ != Mode::kReplace) return removed;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && is_baseline_file(name) && !listed.count(name)) removed.push_back(name);
  }
  std::sort(removed.begin(), removed.end());
  for (const std::string& name : removed) fs::remove(dir_ + "/" + name);
  return removed;
}

void replace_report_folder(const std::string& option, const std::string& dir) {
  if (!fs::exists(dir)) {
    fs::create_directories(dir);
    return;
  }
  if (!fs::is_directory(dir)) throw SceneError(option + " " + dir + ": not a folder");
  std::vector<fs::path> earlier;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    const fs::path rel = fs::relative(e.path(), dir);
    const std::string name = e.path().filename().string();
    const bool ours = e.is_directory()
                          ? rel == "actual"
                          : is_report_file(name) && (rel.parent_path().empty() || rel.parent_path() == "actual");
    if (!ours)
      throw SceneError(option + " " + dir + ": holds " + rel.string() +
                       ", which is not a snapshot report's: give a new or empty folder");
    earlier.push_back(e.path());
  }
  for (const fs::path& p : earlier) fs::remove_all(p);
}

void remove_report_folder(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace swish::snapshot
