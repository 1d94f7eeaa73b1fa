#include "io/png_io.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "io/text_io.hpp"

namespace swish::io {

namespace {
struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};
}  // namespace

namespace {
// libpng's complaints become the exception's text instead of lines of its own
// on stderr.
struct PngMessages {
  std::string error;
};
extern "C" void on_png_error(png_structp png, png_const_charp msg) {
  static_cast<PngMessages*>(png_get_error_ptr(png))->error = msg ? msg : "";
  png_longjmp(png, 1);
}
extern "C" void on_png_warning(png_structp, png_const_charp) {}

// Refuses an image of w x h beyond the limits, naming the file.
void check_size(const std::string& path, std::uint64_t w, std::uint64_t h, const PngLimits& limits) {
  const std::string size = std::to_string(w) + " x " + std::to_string(h) + " pixels";
  if (w > static_cast<std::uint64_t>(limits.max_side) || h > static_cast<std::uint64_t>(limits.max_side))
    throw std::runtime_error(path + ": " + size + "; the largest side allowed is " + std::to_string(limits.max_side) +
                             " (the GL's largest texture)");
  if (4.0 * static_cast<double>(w) * static_cast<double>(h) > limits.max_bytes)
    throw std::runtime_error(path + ": " + size + " need " + std::to_string(4 * w * h / 1000000) +
                             " MB as RGBA, beyond the " +
                             std::to_string(static_cast<long long>(limits.max_bytes / 1e6)) +
                             " MB allowed for an image (an eighth of the memory budget)");
}
}  // namespace

Image read_png(const std::string& path, const PngLimits& limits) {
  File file{std::fopen(path.c_str(), "rb")};
  if (!file.f) {
    const std::string problem = file_problem(path);
    throw std::runtime_error(path + ": " + (problem.empty() ? "cannot be read" : problem));
  }
  // The size from the header (signature, then the IHDR chunk), before
  // libpng reads anything: a short file may claim any size.
  unsigned char head[24] = {};
  if (std::fread(head, 1, sizeof head, file.f) == sizeof head && png_sig_cmp(head, 0, 8) == 0 &&
      std::memcmp(head + 12, "IHDR", 4) == 0) {
    auto be32 = [&](int at) {
      return std::uint64_t{head[at]} << 24 | std::uint64_t{head[at + 1]} << 16 | std::uint64_t{head[at + 2]} << 8 |
             head[at + 3];
    };
    check_size(path, be32(16), be32(20), limits);
  }
  std::rewind(file.f);
  PngMessages messages;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &messages, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) throw std::runtime_error(path + ": out of memory reading the image");
  Image img;
  std::vector<png_bytep> rows;
  std::string refused;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (!refused.empty()) throw std::runtime_error(refused);
    throw std::runtime_error(path + ": not a readable PNG file" +
                             (messages.error.empty() ? "" : " (" + messages.error + ")"));
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  const std::uint64_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  try {
    check_size(path, w, h, limits);
  } catch (const std::runtime_error& e) {
    refused = e.what();
    png_longjmp(png, 1);
  }
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  rows.resize(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y) rows[static_cast<std::size_t>(y)] = img.row(y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

namespace {
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// One PNG chunk: length, type, data, and the CRC of type and data.
void put_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t n) {
  put_u32(out, static_cast<std::uint32_t>(n));
  const std::size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + n);
  put_u32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.data() + at, n + 4)));
}

struct Compressor {
  libdeflate_compressor* c = libdeflate_alloc_compressor(1);
  ~Compressor() { libdeflate_free_compressor(c); }
};
}  // namespace

std::vector<std::uint8_t> encode_png(const Image& img) {
  // Filtered scanlines: a filter-type byte (1, SUB) then each RGB byte minus
  // the one a pixel to its left. The alpha byte is dropped: frames are opaque.
  const std::size_t w = static_cast<std::size_t>(img.width), stride = 1 + 3 * w;
  std::vector<std::uint8_t> raw(stride * static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* in = img.row(y);
    std::uint8_t* out = raw.data() + stride * static_cast<std::size_t>(y);
    out[0] = 1;
    std::uint8_t prev[3] = {0, 0, 0};
    for (std::size_t x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::uint8_t v = in[4 * x + c];
        out[1 + 3 * x + c] = static_cast<std::uint8_t>(v - prev[c]);
        prev[c] = v;
      }
  }
  thread_local Compressor compressor;
  if (!compressor.c) throw std::runtime_error("out of memory for the PNG compressor");
  std::vector<std::uint8_t> z(libdeflate_zlib_compress_bound(compressor.c, raw.size()));
  z.resize(libdeflate_zlib_compress(compressor.c, raw.data(), raw.size(), z.data(), z.size()));
  if (z.empty()) throw std::runtime_error("PNG compression failed");

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  png.reserve(z.size() + 1024);
  std::vector<std::uint8_t> ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(img.width));
  put_u32(ihdr, static_cast<std::uint32_t>(img.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, truecolour, deflate, adaptive filtering, no interlace
  put_chunk(png, "IHDR", ihdr.data(), ihdr.size());
  constexpr std::size_t kIdat = 1 << 20;  // IDAT chunks of 1 MiB, as encoders commonly split them
  for (std::size_t at = 0; at < z.size(); at += kIdat)
    put_chunk(png, "IDAT", z.data() + at, std::min(kIdat, z.size() - at));
  put_chunk(png, "IEND", nullptr, 0);
  return png;
}

void write_png(const std::string& path, const Image& img) {
  const std::vector<std::uint8_t> png = encode_png(img);
  write_file_whole(path, png.data(), png.size());
}

}  // namespace swish::io
