#include "poise/viewer/video_writer.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "poise/io/files.h"
#include "poise/viewer/render_error.h"

namespace poise::viewer {

std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

namespace {

// single quotes for the shell, with embedded quotes closed and escaped
std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : path_(path), temp_(io::TemporaryPathFor(path)), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw std::invalid_argument("video size " + std::to_string(width) + "x" +
                                std::to_string(height) +
                                ": width and height must be even and > 0 (H.264, yuv420p)");
  }
  if (fps <= 0) throw std::invalid_argument("video frame rate must be > 0");
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    throw RenderError("cannot write '" + path +
                      "': ffmpeg is not on PATH (Debian: apt-get install ffmpeg); "
                      "--frames-dir alone writes PNG frames without it");
  }
  // raw RGB frames in, flipped upright (OpenGL rows are bottom-up), H.264 out; the input
  // rate fixes every frame's timestamp, so the file has exactly the frames written
  std::ostringstream cmd;
  cmd << ShellQuote(ffmpeg) << " -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " << width
      << "x" << height << " -r " << fps << " -i - -vf vflip -c:v libx264 -preset veryfast"
      << " -crf 20 -pix_fmt yuv420p -movflags +faststart -f mp4 "
      << ShellQuote(temp_.empty() ? path : temp_);
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) throw RenderError("cannot start ffmpeg for '" + path + "'");
}

VideoWriter::~VideoWriter() {
  if (!pipe_) return;
  // not finished: ffmpeg is stopped with what it has, and that partial file removed
  pclose(pipe_);
  if (!temp_.empty()) std::remove(temp_.c_str());
}

void VideoWriter::Write(const unsigned char* rgb) {
  const size_t bytes = static_cast<size_t>(width_) * height_ * 3;
  if (std::fwrite(rgb, 1, bytes, pipe_) != bytes) {
    // ffmpeg exits early when it cannot write its output (a full disk, no permission)
    throw io::FileError("cannot write '" + path_ +
                        "': ffmpeg stopped taking frames (see its message above)");
  }
  ++frames_;
}

void VideoWriter::Finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (!temp_.empty()) std::remove(temp_.c_str());
    throw io::FileError("cannot write '" + path_ + "': ffmpeg failed (see its message above)");
  }
  io::PlaceFile(temp_, path_);
}

}  // namespace poise::viewer
