#pragma once
// The exit codes of the `poise` command line, and the one place that turns an error into
// its message and code.

#include <exception>

#include "poise/mujoco/error_handlers.h"

namespace poise::app {

inline constexpr int kExitOk = 0;
// the run or check itself reports a failure (a problem of robot check)
inline constexpr int kExitFailure = 1;
// bad input: a missing or malformed config, model, option or spec
inline constexpr int kExitBadInput = 2;
// MuJoCo reported an error (its handler exits with this code, mujoco/error_handlers.h)
inline constexpr int kExitMujocoError = mujoco::kMujocoErrorExitCode;
// the machine cannot render: no display, no OpenGL, no ffmpeg
inline constexpr int kExitNoRendering = 4;
// a file that exists cannot be read, or an output cannot be written (a full disk, a
// directory, no permission)
inline constexpr int kExitFileError = 5;
// a defect of poise itself (an error no input should cause)
inline constexpr int kExitInternal = 70;

// Prints "poise: error: <message>" on stderr and returns the error's exit code: io::FileError
// kExitFileError; config::ConfigError, std::invalid_argument and other std::runtime_error
// kExitBadInput; anything else kExitInternal.
int ReportError(const std::exception& e);

}  // namespace poise::app
