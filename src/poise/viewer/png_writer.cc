#include "poise/viewer/png_writer.h"

#include <png.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "poise/io/files.h"

namespace poise::viewer {

namespace {

// libpng's sink: the encoded bytes, appended to a string (written whole by io::WriteTextFile,
// which puts the file in place only once it is complete)
void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void NoFlush(png_structp) {}

}  // namespace

void WritePng(const std::string& path, const unsigned char* rgb, int width, int height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("cannot write '" + path + "': libpng out of memory");
  }
  // rows top-down: OpenGL's first row is the bottom one
  std::vector<png_const_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = rgb + static_cast<size_t>(height - 1 - y) * width * 3;
  // the encoded file; held by pointer, since libpng reports errors by longjmp and a local
  // changed between setjmp and longjmp has no defined value after it
  const auto bytes = std::make_unique<std::string>();
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot write '" + path + "': libpng failed to encode the frame");
  }
  png_set_write_fn(png, bytes.get(), &AppendBytes, &NoFlush);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // frames are many; fast beats small
  png_write_info(png, info);
  png_write_rows(png, const_cast<png_bytepp>(rows.data()), height);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  io::WriteTextFile(path, *bytes);
}

}  // namespace poise::viewer
