#include "poise/io/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace poise::io {

namespace {

namespace fs = std::filesystem;

// as the kernel's own limit (MAXSYMLINKS): a longer chain is taken for a loop
constexpr int kMaxSymlinks = 40;

// The status of what `path` names (symlinks followed); a symlink loop is a FileError.
fs::file_status OutputStatus(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec.value() == ELOOP) {
    errno = ELOOP;
    throw ErrorOf("cannot write", path);
  }
  return st;
}

// The file `path` names once its symlinks are followed, existing or not: a dangling link
// names the file it points to. A path that is no link is returned as it is.
fs::path LinkTarget(const std::string& path) {
  fs::path p = path;
  for (int hops = 0; hops < kMaxSymlinks; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) return p;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return p;
}

}  // namespace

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
  const fs::file_status st = OutputStatus(path);
  if (fs::is_directory(st)) throw FileError("cannot write '" + path + "': it is a directory");
  // a device or pipe is written as it is; a file (or nothing yet) through its temporary,
  // beside the file a symlink points to: renamed over the link, it would replace the link
  if (fs::exists(st) && !fs::is_regular_file(st)) return std::string();
  return LinkTarget(path).string() + ".incomplete";
}

void PlaceFile(const std::string& temporary, const std::string& path) {
  if (temporary.empty()) return;
  errno = 0;
  if (std::rename(temporary.c_str(), LinkTarget(path).c_str()) != 0) {
    const FileError error = ErrorOf("cannot write", path);
    std::remove(temporary.c_str());
    throw error;
  }
}

std::FILE* OpenForWriting(const std::string& path) {
  // without waiting for a reader of a pipe (ENXIO when there is none), then written with
  // blocking writes like any file
  errno = 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC, 0666);
  if (fd < 0) {
    std::error_code ec;
    if (errno == ENXIO && fs::is_fifo(fs::status(path, ec))) {
      throw FileError("cannot write '" + path + "': no reader on the pipe");
    }
    throw ErrorOf("cannot write", path);
  }
  const int flags = fcntl(fd, F_GETFL);
  std::FILE* file = nullptr;
  if (flags >= 0 && fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) == 0) file = fdopen(fd, "wb");
  if (file == nullptr) {
    const FileError error = ErrorOf("cannot write", path);
    close(fd);
    throw error;
  }
  return file;
}

void RequireWritable(const std::string& path, bool create_folder) {
  const std::string temp = TemporaryPathFor(path);
  if (temp.empty()) return;
  const fs::path folder = fs::path(temp).parent_path();
  std::error_code ec;
  if (create_folder && !folder.empty() && !fs::exists(folder, ec)) {
    fs::create_directories(folder, ec);
    if (ec) throw FileError("cannot create the folder of '" + path + "': " + ec.message());
  }
  // the temporary made and removed: the folder exists and takes new files (a read-only
  // disk, a folder without write permission fail here, before the work, not after it)
  errno = 0;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_CLOEXEC, 0666);
  if (fd < 0) throw ErrorOf("cannot write", path);
  close(fd);
  std::remove(temp.c_str());
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)), temp_(TemporaryPathFor(path_)) {
  if (temp_.empty()) {
    file_ = OpenForWriting(path_);
    return;
  }
  errno = 0;
  file_ = std::fopen(temp_.c_str(), "wb");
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
