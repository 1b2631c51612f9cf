#include "poise/viewer/png_writer.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "poise/io/files.h"

namespace poise::viewer {

void WritePng(const std::string& path, const unsigned char* rgb, int width, int height) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  errno = 0;
  if (!file) throw io::ErrorOf("cannot write", path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("cannot write '" + path + "': libpng out of memory");
  }
  // rows top-down: OpenGL's first row is the bottom one
  std::vector<png_const_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = rgb + static_cast<size_t>(height - 1 - y) * width * 3;
  // libpng reports errors by longjmp; nothing with a destructor is created past this point
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw io::ErrorOf("cannot write", path);
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // frames are many; fast beats small
  png_write_info(png, info);
  png_write_rows(png, const_cast<png_bytepp>(rows.data()), height);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  errno = 0;
  if (std::fflush(file.get()) != 0) throw io::ErrorOf("cannot write", path);
}

}  // namespace poise::viewer
