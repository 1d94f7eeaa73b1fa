#pragma once
// A snapshot baseline's manifest (BASELINE/manifest.json): what the frames
// were made from and with (the scene file's hash, the --set list, size, fps,
// samples, the GL renderer, swish's version), the rectangles a comparison
// ignores, and for each frame the simulation's state hash, the file keeping
// its state (state_copy.hpp) and the images accepted for it (the baseline
// and its alternatives frame_00015_1.png, ...).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/image_compare.hpp"

namespace swish::snapshot {

struct ImageEntry {
  std::string file;  // "frame_00015.png", "frame_00015_1.png"
  std::string gl_renderer, gl_version;
  std::uint64_t state_hash = 0;  // the state it was drawn from
};

struct FrameEntry {
  int frame = 0;
  double t_s = 0.0;
  std::uint64_t state_hash = 0;
  std::string state_file;  // "frame_00015.state"
  std::vector<ImageEntry> images;
};

// A file the scene draws with (a mesh, a texture): which of the scene's
// assets it is ("ball_texture"), the file (from the baseline folder, or
// "swish:assets/ball.png" for swish's own) and its FNV-1a 64 in hex.
struct AssetEntry {
  std::string role, file, hash;
};

struct Manifest {
  static constexpr int kFormat = 1;
  std::string swish_version;
  std::string scene_file, scene_hash;  // the path from the baseline folder; the file's FNV-1a 64 in hex
  std::vector<std::string> set;        // the --set list, in order
  std::vector<AssetEntry> assets;      // every file the scene draws with (absent in older manifests)
  int width = 0, height = 0, fps = 0, samples = 0;
  std::string gl_renderer, gl_version;
  std::vector<render::Rect> masks;
  std::vector<FrameEntry> frames;  // ascending

  const FrameEntry* frame(int k) const;
  FrameEntry* frame(int k);
};

inline constexpr const char* kManifestName = "manifest.json";

// The manifest's JSON text, and back. parse_manifest throws
// std::runtime_error as "PATH:LINE:COLUMN: ..." for a syntax error and
// "PATH: frames[2].state_hash: ..." for a missing or mistyped field.
std::string manifest_json(const Manifest& m);
Manifest parse_manifest(const std::string& text, const std::string& path);

// DIR/manifest.json, or nothing when the folder has none (a baseline made
// before manifests). Throws as parse_manifest does.
std::optional<Manifest> read_manifest(const std::string& dir);
void write_manifest(const std::string& dir, const Manifest& m);

// The FNV-1a 64 hash of a file's bytes, as 16 hex digits. Throws
// std::runtime_error naming the file when it cannot be read.
std::string file_hash(const std::string& path);

// A state hash as the manifest writes it ("0x" and 16 hex digits), and back.
std::string hash_text(std::uint64_t h);

}  // namespace swish::snapshot
