#pragma once
// Writes 8-bit RGB images as PNG files (libpng).

#include <string>

namespace poise::viewer {

// rgb: width * height * 3 bytes, rows bottom-up as OpenGL reads them (flipped on write).
// Throws std::runtime_error naming the file when it cannot be written.
void WritePng(const std::string& path, const unsigned char* rgb, int width, int height);

}  // namespace poise::viewer
