#pragma once
// The error the viewer layer throws when the machine cannot render or encode: no display,
// no OpenGL, no ffmpeg. Distinct from bad input, so the CLI can say so and exit with its
// own code.

#include <stdexcept>
#include <string>

namespace poise::viewer {

struct RenderError : std::runtime_error {
  explicit RenderError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace poise::viewer
