#include "tools/snapshot/manifest.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>

#include "io/text_io.hpp"

namespace swish::snapshot {

namespace {

using json = nlohmann::ordered_json;

// A field of `j` (named `where` for errors: "frames[2].state_hash"), of type T.
template <class T>
T field(const json& j, const std::string& key, const std::string& where, const std::string& path) {
  const std::string at = where.empty() ? key : where + "." + key;
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error(path + ": " + at + ": missing");
  const json& v = j.at(key);
  const bool ok = std::is_same_v<T, std::string> ? v.is_string()
                  : std::is_integral_v<T>        ? v.is_number_integer()
                  : std::is_floating_point_v<T>  ? v.is_number()
                                                 : true;
  if (!ok)
    throw std::runtime_error(path + ": " + at + ": expected " +
                             (std::is_same_v<T, std::string> ? "a string"
                              : std::is_integral_v<T>        ? "an integer"
                                                             : "a number") +
                             ", found " + v.dump());
  return v.get<T>();
}

const json& array_field(const json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j.at(key).is_array()) throw std::runtime_error(path + ": " + key + ": expected an array");
  return j.at(key);
}

std::uint64_t parse_hash(const std::string& s, const std::string& at, const std::string& path) {
  static const std::regex hex("0x[0-9a-f]{16}");
  if (!std::regex_match(s, hex))
    throw std::runtime_error(path + ": " + at + ": expected 0x and 16 hex digits, found \"" + s + "\"");
  return std::stoull(s.substr(2), nullptr, 16);
}

}  // namespace

const FrameEntry* Manifest::frame(int k) const {
  for (const FrameEntry& f : frames)
    if (f.frame == k) return &f;
  return nullptr;
}

FrameEntry* Manifest::frame(int k) { return const_cast<FrameEntry*>(static_cast<const Manifest&>(*this).frame(k)); }

std::string hash_text(std::uint64_t h) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64: offset basis and prime
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 0x100000001b3ULL;
  }
  return hash_text(h).substr(2);
}

std::string manifest_json(const Manifest& m) {
  json j;
  j["format"] = Manifest::kFormat;
  j["swish_version"] = m.swish_version;
  j["scene"] = {{"file", m.scene_file}, {"hash", m.scene_hash}, {"set", m.set}};
  j["assets"] = json::array();
  for (const AssetEntry& a : m.assets) j["assets"].push_back({{"role", a.role}, {"file", a.file}, {"hash", a.hash}});
  j["size"] = {m.width, m.height};
  j["fps"] = m.fps;
  j["samples"] = m.samples;
  j["gl"] = {{"renderer", m.gl_renderer}, {"version", m.gl_version}};
  j["masks"] = json::array();
  for (const render::Rect& r : m.masks)
    j["masks"].push_back({{"x", r.x}, {"y", r.y}, {"width", r.width}, {"height", r.height}});
  j["frames"] = json::array();
  for (const FrameEntry& f : m.frames) {
    json images = json::array();
    for (const ImageEntry& i : f.images)
      images.push_back({{"file", i.file},
                        {"gl_renderer", i.gl_renderer},
                        {"gl_version", i.gl_version},
                        {"state_hash", hash_text(i.state_hash)}});
    j["frames"].push_back({{"frame", f.frame},
                           {"t_s", f.t_s},
                           {"state_hash", hash_text(f.state_hash)},
                           {"state", f.state_file},
                           {"images", images}});
  }
  return j.dump(2) + "\n";
}

namespace {

std::vector<render::Rect> parse_masks(const json& j, const std::string& path) {
  std::vector<render::Rect> out;
  int n = 0;
  for (const json& r : array_field(j, "masks", path)) {
    const std::string at = "masks[" + std::to_string(n++) + "]";
    out.push_back({field<int>(r, "x", at, path), field<int>(r, "y", at, path), field<int>(r, "width", at, path),
                   field<int>(r, "height", at, path)});
    if (out.back().width <= 0 || out.back().height <= 0 || out.back().x < 0 || out.back().y < 0)
      throw std::runtime_error(path + ": " + at + ": x and y must be at least 0, width and height above 0");
  }
  return out;
}

FrameEntry parse_frame(const json& f, const std::string& at, const std::string& path) {
  FrameEntry e;
  e.frame = field<int>(f, "frame", at, path);
  e.t_s = field<double>(f, "t_s", at, path);
  e.state_hash = parse_hash(field<std::string>(f, "state_hash", at, path), at + ".state_hash", path);
  e.state_file = field<std::string>(f, "state", at, path);
  static const std::regex state_name("frame_[0-9]{5,}\\.state"), image_name("frame_[0-9]{5,}(_[0-9]+)?\\.png");
  if (!std::regex_match(e.state_file, state_name))
    throw std::runtime_error(path + ": " + at + ".state: expected a name such as frame_00015.state, found \"" +
                             e.state_file + "\"");
  if (!f.contains("images") || !f.at("images").is_array())
    throw std::runtime_error(path + ": " + at + ".images: expected an array");
  int n = 0;
  for (const json& i : f.at("images")) {
    const std::string ia = at + ".images[" + std::to_string(n++) + "]";
    e.images.push_back({field<std::string>(i, "file", ia, path), field<std::string>(i, "gl_renderer", ia, path),
                        field<std::string>(i, "gl_version", ia, path),
                        parse_hash(field<std::string>(i, "state_hash", ia, path), ia + ".state_hash", path)});
    if (!std::regex_match(e.images.back().file, image_name))
      throw std::runtime_error(path + ": " + ia + ".file: expected a name such as frame_00015.png, found \"" +
                               e.images.back().file + "\"");
  }
  return e;
}

}  // namespace

Manifest parse_manifest(const std::string& text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    std::smatch at;
    const std::string what = e.what();
    static const std::regex line_col("at line ([0-9]+), column ([0-9]+): (.*)");
    if (std::regex_search(what, at, line_col))
      throw std::runtime_error(path + ":" + at[1].str() + ":" + at[2].str() + ": " + at[3].str());
    throw std::runtime_error(path + ": " + what);
  } catch (const json::exception& e) {
    // The parser's other complaint: a number past a double's range
    // (out_of_range 406), found by the fuzzer in session 21.
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(path + ": expected a JSON object");
  const int format = field<int>(j, "format", "", path);
  if (format != Manifest::kFormat)
    throw std::runtime_error(path + ": format " + std::to_string(format) + ": this swish reads format " +
                             std::to_string(Manifest::kFormat) + " (run with --update to rewrite the baseline)");
  Manifest m;
  m.swish_version = field<std::string>(j, "swish_version", "", path);
  const json scene = j.value("scene", json::object());
  m.scene_file = field<std::string>(scene, "file", "scene", path);
  m.scene_hash = field<std::string>(scene, "hash", "scene", path);
  if (!scene.contains("set") || !scene.at("set").is_array())
    throw std::runtime_error(path + ": scene.set: expected an array of strings");
  for (const json& s : scene.at("set")) {
    if (!s.is_string()) throw std::runtime_error(path + ": scene.set: expected strings, found " + s.dump());
    m.set.push_back(s.get<std::string>());
  }
  const json& size = array_field(j, "size", path);
  if (size.size() != 2 || !size[0].is_number_integer() || !size[1].is_number_integer())
    throw std::runtime_error(path + ": size: expected [width, height]");
  m.width = size[0].get<int>();
  m.height = size[1].get<int>();
  m.fps = field<int>(j, "fps", "", path);
  m.samples = field<int>(j, "samples", "", path);
  const json gl = j.value("gl", json::object());
  m.gl_renderer = field<std::string>(gl, "renderer", "gl", path);
  m.gl_version = field<std::string>(gl, "version", "gl", path);
  // Manifests made before assets were hashed have none: nothing to compare.
  if (j.contains("assets")) {
    int k = 0;
    for (const json& a : array_field(j, "assets", path)) {
      const std::string at = "assets[" + std::to_string(k++) + "]";
      m.assets.push_back({field<std::string>(a, "role", at, path), field<std::string>(a, "file", at, path),
                          field<std::string>(a, "hash", at, path)});
    }
  }
  m.masks = parse_masks(j, path);
  int n = 0;
  for (const json& f : array_field(j, "frames", path))
    m.frames.push_back(parse_frame(f, "frames[" + std::to_string(n++) + "]", path));
  return m;
}

std::optional<Manifest> read_manifest(const std::string& dir) {
  const std::string path = dir + "/" + kManifestName;
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_manifest(text, path);
}

void write_manifest(const std::string& dir, const Manifest& m) {
  io::write_text_whole(dir + "/" + kManifestName, manifest_json(m));
}

}  // namespace swish::snapshot
