#include "poise/io/files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace poise::io {

FileError ErrorOf(const std::string& action, const std::string& path) {
  const int e = errno;
  return FileError(action + " '" + path + "': " + (e != 0 ? std::strerror(e) : "I/O error"));
}

void RequireRegularFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) return;
  if (std::filesystem::is_directory(st)) {
    throw FileError(what + " '" + path + "' is a directory, not a file");
  }
  if (!std::filesystem::is_regular_file(st)) {
    throw FileError(what + " '" + path + "' is not a regular file (a device, FIFO or socket)");
  }
}

std::string ReadTextFile(const std::string& path, const std::string& what,
                         std::uintmax_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw FileError(what + " '" + path + "' does not exist");
  }
  RequireRegularFile(path, what);
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw FileError(what + " '" + path + "' is " + std::to_string(size) + " bytes: more than the " +
                    std::to_string(max_bytes) + " a " + what + " may have");
  }
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw ErrorOf("cannot read " + what, path);
  std::string text;
  char buffer[65536];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw ErrorOf("cannot read " + what, path);
  return text;
}

void WriteTextFile(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.Write(text);
  out.Close();
}

std::string TemporaryPathFor(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw FileError("cannot write '" + path + "': it is a directory");
  // a device or pipe is written as it is; a file (or nothing yet) through its temporary
  return !fs::exists(st) || fs::is_regular_file(st) ? path + ".incomplete" : std::string();
}

void PlaceFile(const std::string& temporary, const std::string& path) {
  if (temporary.empty()) return;
  errno = 0;
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const FileError error = ErrorOf("cannot write", path);
    std::remove(temporary.c_str());
    throw error;
  }
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)), temp_(TemporaryPathFor(path_)) {
  errno = 0;
  file_ = std::fopen((temp_.empty() ? path_ : temp_).c_str(), "wb");
  if (file_ == nullptr) throw ErrorOf("cannot write", path_);
}

OutputFile::~OutputFile() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  if (!temp_.empty()) std::remove(temp_.c_str());
}

void OutputFile::Write(std::string_view bytes) {
  if (file_ == nullptr) throw FileError("cannot write '" + path_ + "': already closed");
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw ErrorOf("cannot write", path_);
  }
}

void OutputFile::Close() {
  if (file_ == nullptr) return;
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  const bool flushed = std::fflush(f) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!flushed || !closed) {
    if (!flushed) errno = flush_errno;
    const FileError error = ErrorOf("cannot write", path_);
    if (!temp_.empty()) std::remove(temp_.c_str());
    throw error;
  }
  PlaceFile(temp_, path_);
}

}  // namespace poise::io
