#include "poise/viewer/video_writer.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// What is wrong with the MP4 file, or "" when it is whole: its top-level boxes (a 32-bit
// size and a type; size 1: a 64-bit size follows, 0: to the end) end exactly at the file's
// end, and one is the 'moov' index a player needs. ffmpeg writes the index last, in its
// trailer, and exits 0 even when that write failed (a full disk).
std::string Mp4Defect(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!in || ec) return "cannot read it back";
  std::uintmax_t at = 0;
  bool moov = false;
  while (at < size) {
    unsigned char head[16];
    in.seekg(static_cast<std::streamoff>(at));
    if (size - at < 8 || !in.read(reinterpret_cast<char*>(head), 8)) break;
    std::uintmax_t box = 0;
    for (int i = 0; i < 4; ++i) box = box << 8 | head[i];
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (box == 1) {
      if (size - at < 16 || !in.read(reinterpret_cast<char*>(head + 8), 8)) break;
      box = 0;
      for (int i = 8; i < 16; ++i) box = box << 8 | head[i];
    } else if (box == 0) {
      box = size - at;
    }
    if (box < 8 || box > size - at) break;
    moov = moov || type == "moov";
    at += box;
  }
  if (at != size) return "the file is cut short (" + std::to_string(size) + " bytes)";
  if (!moov) return "the file has no 'moov' index (" + std::to_string(size) + " bytes)";
  return "";
}

// The text of a file (ffmpeg's messages), its lines joined with "; ".
std::string Messages(const std::string& path) {
  std::ifstream in(path);
  std::string text, line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) text += (text.empty() ? "" : "; ") + line;
  }
  return text;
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
  // a device or pipe written directly is opened here (a pipe without a reader is an error,
  // not a wait) and held open until ffmpeg is done, so a reader sees one writer throughout
  if (temp_.empty()) direct_ = io::OpenForWriting(path);
  // ffmpeg's messages go to a file: any of them (at -loglevel error) is a failure
  const std::string dir = std::filesystem::temp_directory_path().string();
  messages_ = dir + "/poise-ffmpeg-XXXXXX";
  errno = 0;
  const int fd = mkstemp(messages_.data());
  if (fd < 0) {
    messages_.clear();
    if (direct_) std::fclose(direct_);
    throw io::ErrorOf("cannot create ffmpeg's message file in", dir);
  }
  close(fd);
  // raw RGB frames in, flipped upright (OpenGL rows are bottom-up), H.264 out; the input
  // rate fixes every frame's timestamp, so the file has exactly the frames written
  std::ostringstream cmd;
  cmd << ShellQuote(ffmpeg) << " -y -loglevel error -f rawvideo -pix_fmt rgb24 -s "
      << width << "x" << height << " -r " << fps << " -i - -vf vflip -c:v libx264 -preset veryfast"
      << " -crf 20 -pix_fmt yuv420p -movflags +faststart -f mp4 "
      << ShellQuote(temp_.empty() ? path : temp_) << " 2>" << ShellQuote(messages_);
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) {
    Abandon();
    throw RenderError("cannot start ffmpeg for '" + path + "'");
  }
}

VideoWriter::~VideoWriter() { Abandon(); }

void VideoWriter::Abandon() {
  // not finished: ffmpeg is stopped with what it has, and that partial file removed
  if (pipe_) pclose(pipe_);
  pipe_ = nullptr;
  if (direct_) std::fclose(direct_);
  direct_ = nullptr;
  if (!temp_.empty()) std::remove(temp_.c_str());
  if (!messages_.empty()) std::remove(messages_.c_str());
  messages_.clear();
}

io::FileError VideoWriter::Failure(const std::string& why) {
  // ffmpeg waited for, so that its messages are all there
  if (pipe_) pclose(pipe_);
  pipe_ = nullptr;
  const std::string said = messages_.empty() ? std::string() : Messages(messages_);
  Abandon();
  return io::FileError("cannot write '" + path_ + "': " + why +
                       (said.empty() ? std::string() : "; ffmpeg said: " + said));
}

void VideoWriter::Write(const unsigned char* rgb) {
  if (!pipe_) throw io::FileError("cannot write '" + path_ + "': the video is closed");
  const size_t bytes = static_cast<size_t>(width_) * height_ * 3;
  if (std::fwrite(rgb, 1, bytes, pipe_) != bytes) {
    // ffmpeg exits early when it cannot write its output (a full disk, no permission)
    throw Failure("ffmpeg stopped taking frames");
  }
  ++frames_;
}

void VideoWriter::Finish() {
  if (!pipe_) throw io::FileError("cannot write '" + path_ + "': the video is closed");
  // the last frames still in the pipe's buffer, then ffmpeg's end: its status and messages
  if (std::fflush(pipe_) != 0) throw Failure("ffmpeg stopped taking frames");
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Failure("ffmpeg failed");
  }
  if (!Messages(messages_).empty()) throw Failure("ffmpeg reported an error");
  if (!temp_.empty()) {
    const std::string defect = Mp4Defect(temp_);
    if (!defect.empty()) throw Failure(defect);
  }
  if (direct_ && std::fclose(direct_) != 0) {
    direct_ = nullptr;
    throw Failure("cannot close it");
  }
  direct_ = nullptr;
  std::remove(messages_.c_str());
  messages_.clear();
  const std::string temp = temp_;
  temp_.clear();  // placed (or removed by PlaceFile): nothing left to abandon
  io::PlaceFile(temp, path_);
}

}  // namespace poise::viewer
