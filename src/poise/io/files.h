#pragma once
// Files read and written whole or line by line, with errors that name the file and the
// system's reason: a write that fails (a full disk, a directory, no permission) is an
// error, never reported as done, and a file that cannot be read is not called missing.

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
// does not exist, is a directory, may not be read, or a read fails.
std::string ReadTextFile(const std::string& path, const std::string& what = "file");

// Writes text to the file (replacing it), then flushes and closes it. Throws FileError
// naming the file and the reason when any of these fails.
void WriteTextFile(const std::string& path, const std::string& text);

// A file written piece by piece (a per-tick log): every write is checked, and Close()
// flushes and reports a failure; the destructor closes a file Close() did not, silently.
class OutputFile {
 public:
  // Creates or truncates the file; throws FileError when it cannot be opened for writing.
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
  std::FILE* file_ = nullptr;
};

// "cannot write 'out/x.csv': No space left on device" from errno (the last failure).
FileError ErrorOf(const std::string& action, const std::string& path);

}  // namespace poise::io
