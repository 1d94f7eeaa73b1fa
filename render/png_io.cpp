#include "png_io.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cstdint>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace swish::render {

namespace {
struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};
}  // namespace

Image read_png(const std::string& path) {
  File file{std::fopen(path.c_str(), "rb")};
  if (!file.f) throw std::runtime_error(path + ": cannot open the image");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) throw std::runtime_error(path + ": out of memory reading the image");
  Image img;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not a readable PNG file");
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.rgba.resize(static_cast<std::size_t>(img.width) * img.height * 4);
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
  const std::string tmp = path + ".part";
  {
    File file{std::fopen(tmp.c_str(), "wb")};
    if (!file.f) throw std::runtime_error(tmp + ": cannot write the image");
    const bool ok = std::fwrite(png.data(), 1, png.size(), file.f) == png.size() && std::fflush(file.f) == 0;
    if (!ok) {
      std::fclose(file.f);
      file.f = nullptr;
      std::filesystem::remove(tmp);
      throw std::runtime_error(tmp + ": writing the PNG failed (disk full?)");
    }
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace swish::render
