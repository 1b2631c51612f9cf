#pragma once
// An MP4 (H.264) writer: frames go as raw RGB through a pipe into Debian's ffmpeg.

#include <cstdio>
#include <string>

#include "poise/io/files.h"

namespace poise::viewer {

// The full path of an executable named `name` on PATH, or "" when there is none.
std::string FindOnPath(const std::string& name);

class VideoWriter {
 public:
  // Starts ffmpeg writing `path` (as `path.incomplete` until Finish(), io::OutputFile's
  // rule: an interrupted or failed recording leaves no video under its name) at width x
  // height (even numbers, for yuv420p) and fps. Throws RenderError when ffmpeg is not on
  // PATH, std::invalid_argument for odd sizes, io::FileError when `path` cannot be written.
  VideoWriter(const std::string& path, int width, int height, int fps);
  // Closes the pipe and removes the unfinished file (call Finish() to keep it).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // rgb: width * height * 3 bytes, rows bottom-up as OpenGL reads them. Throws
  // io::FileError naming the file when ffmpeg stopped taking frames.
  void Write(const unsigned char* rgb);
  // Waits for ffmpeg and puts the file in place; throws io::FileError naming the file (and
  // removes it) if ffmpeg failed, said anything (its messages are errors only) or left a
  // file that is not a whole MP4 (ffmpeg exits 0 when its trailer's write failed).
  void Finish();
  int frames() const { return frames_; }

 private:
  // Stops ffmpeg and removes what it wrote and its messages.
  void Abandon();
  // Abandons the video; the error names the file, why, and what ffmpeg said.
  io::FileError Failure(const std::string& why);

  std::string path_;
  std::string temp_;  // what ffmpeg writes until Finish() renames it; "": path_ itself
  std::string messages_;  // ffmpeg's stderr, a temporary file
  int width_, height_;
  FILE* pipe_ = nullptr;
  FILE* direct_ = nullptr;  // path_ held open when ffmpeg writes it directly (a pipe)
  int frames_ = 0;
};

}  // namespace poise::viewer
