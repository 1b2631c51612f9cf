#pragma once
// Files read and written whole or line by line, with errors that name the file and the
// system's reason: a write that fails (a full disk, a directory, no permission) is an
// error, never reported as done, and a file that cannot be read is not called missing.

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace poise::io {

// A file that cannot be read or written; the message names the file and the reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole file. what names it in messages ("robot config"). Throws FileError: the file
// does not exist, is a directory or not a regular file (a FIFO, a device), may not be
// read, or a read fails.
// Throws FileError when an input `path` that exists is a directory or not a regular file
// (a FIFO blocks, a device such as /dev/zero never ends); what names it ("model file").
void RequireRegularFile(const std::string& path, const std::string& what);

// max_bytes: a larger file is refused (FileError) before it is read.
std::string ReadTextFile(const std::string& path, const std::string& what = "file",
                         std::uintmax_t max_bytes = UINTMAX_MAX);

// The largest config or script poise reads, bytes: a robot config is a few kilobytes.
inline constexpr std::uintmax_t kMaxInputBytes = 1 << 20;

// Writes text to the file (replacing it) as OutputFile does. Throws FileError naming the
// file and the reason when that fails.
void WriteTextFile(const std::string& path, const std::string& text);

// A file written piece by piece (a per-tick log): every write is checked. It is written to
// `<path>.incomplete` beside it and renamed into place by Close(), once flushed without
// error, so a reader never finds a truncated file under its name: a write that fails, or a
// run that is interrupted, leaves the earlier file (if any) as it was and at most the
// `.incomplete` one. The destructor of a file Close() did not finish removes that one. A
// path that names a device or pipe (/dev/null, /dev/full) is written directly.
class OutputFile {
 public:
  // Throws FileError naming the path when the file cannot be opened for writing.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Appends the bytes; throws FileError when the write fails.
  void Write(std::string_view bytes);
  // Flushes and closes; throws FileError when that fails. Further writes throw.
  void Close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_;  // the file written until Close() renames it; empty: path_ itself
  std::FILE* file_ = nullptr;
};

// The name an output is written under until it is complete: `<file>.incomplete` beside
// the file `path` names (a symlink is followed to its target, which need not exist yet, so
// that the link stays and its target gets the content), or "" when `path` names a device
// or pipe (written directly, a link to one too). Throws FileError when `path` is a
// directory or a symlink loop. OutputFile uses it, and so does a writer that hands the
// file to another program (the video's ffmpeg).
std::string TemporaryPathFor(const std::string& path);

// Renames the complete `temporary` (TemporaryPathFor(path)) onto the file `path` names (a
// symlink's target); on failure removes `temporary` and throws FileError naming `path`.
// Does nothing when `temporary` is "".
void PlaceFile(const std::string& temporary, const std::string& path);

// Opens `path` for writing as std::fopen(path, "wb") does, except that a pipe without a
// reader is a FileError ("no reader on the pipe") instead of a wait without end. Throws
// FileError naming `path` when it cannot be opened.
std::FILE* OpenForWriting(const std::string& path);

// Checks, before any work, that the output `path` can be written as OutputFile writes it:
// not a directory or a symlink loop, its folder there (created, with its parents, when
// create_folder) and the temporary beside it creatable (made and removed again). A device
// or pipe passes (it is written directly). Throws FileError naming `path` and the reason.
void RequireWritable(const std::string& path, bool create_folder = false);

// "cannot write 'out/x.csv': No space left on device" from errno (the last failure).
FileError ErrorOf(const std::string& action, const std::string& path);

}  // namespace poise::io
