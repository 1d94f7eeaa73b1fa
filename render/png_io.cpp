#include "png_io.hpp"

#include <png.h>
#include <zlib.h>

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

void write_png(const std::string& path, const Image& img) {
  const std::string tmp = path + ".part";
  {
    File file{std::fopen(tmp.c_str(), "wb")};
    if (!file.f) throw std::runtime_error(tmp + ": cannot write the image");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) throw std::runtime_error(tmp + ": out of memory writing the image");
    std::vector<png_const_bytep> rows(static_cast<std::size_t>(img.height));
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::filesystem::remove(tmp);
      throw std::runtime_error(tmp + ": writing the PNG failed (disk full?)");
    }
    png_init_io(png, file.f);
    // Frames are opaque: RGB, a quarter fewer bytes to compress than RGBA.
    png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, 0, PNG_FILTER_SUB);
    png_set_compression_level(png, 1);
    png_set_compression_strategy(png, Z_RLE);
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER);  // rows are RGBA in memory; the alpha byte is dropped
    for (int y = 0; y < img.height; ++y) rows[static_cast<std::size_t>(y)] = img.row(y);
    png_write_image(png, const_cast<png_bytepp>(rows.data()));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file.f) != 0) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(tmp + ": writing the PNG failed (disk full?)");
    }
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace swish::render
