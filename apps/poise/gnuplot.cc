#include "gnuplot.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>

#include "poise/io/files.h"

extern char** environ;

namespace poise::app {

namespace {

// a complete PNG begins with its signature and ends with its IEND chunk
constexpr std::string_view kPngSignature("\x89PNG\r\n\x1a\n", 8);
constexpr std::string_view kPngEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);

// Writes the script to a private file, unique even with several poise processes at once;
// returns its path. Throws io::FileError when that fails (a full or unwritable temp folder).
std::string WriteScript(const std::string& script) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  std::string path = dir + "/poise-plot-XXXXXX";
  errno = 0;
  const int fd = mkstemp(path.data());
  if (fd < 0) throw io::ErrorOf("cannot create the gnuplot script in", dir);
  FILE* file = fdopen(fd, "w");
  if (file == nullptr) {
    const io::FileError error = io::ErrorOf("cannot write the gnuplot script", path);
    close(fd);
    std::remove(path.c_str());
    throw error;
  }
  // every byte written and flushed, or the error of the write that failed
  errno = 0;
  const bool written = std::fwrite(script.data(), 1, script.size(), file) == script.size();
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    if (!written) errno = write_errno;
    const io::FileError error = io::ErrorOf("cannot write the gnuplot script", path);
    std::remove(path.c_str());
    throw error;
  }
  return path;
}

// "exit status 1", "signal 9"
std::string StatusText(int status) {
  if (WIFEXITED(status)) return fmt::format("exit status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("signal {}", WTERMSIG(status));
  return fmt::format("wait status {}", status);
}

// Throws io::FileError naming png unless the file holds a complete PNG; gnuplot ignores
// its own write errors, so a full disk leaves an empty or cut file and exit status 0.
void CheckPng(const std::string& file, const std::string& png, const std::string& said) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string why = said.empty() ? std::string() : "; gnuplot said: " + said;
  if (bytes.empty()) {
    throw io::FileError("cannot write '" + png + "': gnuplot wrote an empty file" + why);
  }
  const std::string_view b(bytes);
  if (b.size() < kPngSignature.size() + kPngEnd.size() ||
      b.substr(0, kPngSignature.size()) != kPngSignature ||
      b.substr(b.size() - kPngEnd.size()) != kPngEnd) {
    throw io::FileError(fmt::format(
        "cannot write '{}': gnuplot wrote an incomplete PNG ({} bytes){}", png, b.size(), why));
  }
}

}  // namespace

std::string RunGnuplot(const std::string& script, const std::string& what) {
  std::string path = WriteScript(script);
  // gnuplot from PATH, its stdin /dev/null, its stdout and stderr into one pipe; no shell
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(path.c_str());
    throw std::runtime_error("cannot draw " + what + ": cannot start gnuplot: " + reason);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  char name[] = "gnuplot";
  char* argv[] = {name, path.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, name, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (spawned != 0) {
    close(fds[0]);
    std::remove(path.c_str());
    if (spawned == ENOENT) {
      throw std::runtime_error("cannot draw " + what +
                               ": gnuplot not found (apt-get install gnuplot-nox; "
                               "scripts/setup.sh installs it)");
    }
    throw std::runtime_error("cannot draw " + what +
                             ": cannot start gnuplot: " + std::strerror(spawned));
  }
  // its output until it closes the pipe, then its exit status
  std::string output;
  char buf[1024];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) {
      output.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::remove(path.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed to draw " + what + " (" + StatusText(status) +
                             "): " + output);
  }
  return output;
}

void DrawPng(const std::string& terminal, const std::string& script, const std::string& png) {
  const std::string temp = io::TemporaryPathFor(png);
  const std::string target = temp.empty() ? png : temp;
  // opened here first, so that a missing folder or a denied one is named with its reason;
  // a pipe without a reader is an error, not a wait, and one with a reader is held open
  // while gnuplot writes it (a reader would take our close for the end)
  errno = 0;
  FILE* file = temp.empty() ? io::OpenForWriting(png) : std::fopen(target.c_str(), "wb");
  if (file == nullptr) throw io::ErrorOf("cannot write", png);
  if (!temp.empty()) {
    std::fclose(file);
    file = nullptr;
  }
  // `set output` at the end closes the file: gnuplot has written all it will
  try {
    const std::string said = RunGnuplot("set terminal " + terminal + "\nset output " +
                                            GnuplotPath(target) + "\n" + script + "\nset output\n",
                                        png);
    if (!temp.empty()) CheckPng(temp, png, said);
  } catch (...) {
    if (file != nullptr) std::fclose(file);
    if (!temp.empty()) std::remove(temp.c_str());
    throw;
  }
  if (file != nullptr) std::fclose(file);
  io::PlaceFile(temp, png);
}

std::string GnuplotQuote(const std::string& s) {
  // 'text', a ' doubled; a control character c as '."\ooo".' (octal), outside the quotes
  std::string out = "'";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += fmt::format("'.\"\\{:03o}\".'", u);
      continue;
    }
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

std::string GnuplotPath(const std::string& path) {
  const bool relative = path.empty() || path.front() != '/';
  return GnuplotQuote(relative ? "./" + path : path);
}

void DrawPolarPlot(const std::string& title, const std::vector<PolarCurve>& curves,
                   const std::string& rtics_format, const std::string& png) {
  const std::string data = png + ".dat";
  std::string table;
  double r_max = 0;
  for (const PolarCurve& c : curves) {
    table += "# " + c.title + "\n";
    for (const auto& [angle, r] : c.points) {
      table += fmt::format("{:.3f} {:.6g}\n", angle, r);
      r_max = std::max(r_max, r);
    }
    table += "\n\n";
  }
  r_max = r_max > 0 ? 1.1 * r_max : 1.0;
  io::WriteTextFile(data, table);
  // names and paths as gnuplot text (GnuplotQuote, GnuplotPath): they may hold anything
  std::string plots;
  for (size_t p = 0; p < curves.size(); ++p) {
    plots += fmt::format("{}{} index {} using 1:2 with {} title {} noenhanced", p ? ", " : "",
                         GnuplotPath(data), p,
                         curves[p].dashed ? "lines dt 2 lw 2 lc rgb 'black'" : "linespoints lw 2 pt 7 ps 0.8",
                         GnuplotQuote(curves[p].title));
  }
  const std::string script = fmt::format(
      "set title {} noenhanced\n"
      "set polar\nset angles degrees\nset size square\n"
      "unset border\nunset xtics\nunset ytics\nset border polar\n"
      "set rrange [0:{:.4g}]\nset xrange [-{:.4g}:{:.4g}]\nset yrange [-{:.4g}:{:.4g}]\n"
      "set grid polar 30 lt 1 lc rgb '#cccccc'\nset rtics format {} scale 0.5\n"
      "set ttics 0,30 format '%g°' font ',10'\n"
      "set key outside bottom center horizontal\n"
      "plot {}\n",
      GnuplotQuote(title), r_max, r_max, r_max, r_max, r_max, GnuplotQuote(rtics_format), plots);
  // the data file goes whether or not the plot was drawn
  try {
    DrawPng("pngcairo size 900,860 font 'DejaVu Sans,11'", script, png);
  } catch (...) {
    std::filesystem::remove(data);
    throw;
  }
  std::filesystem::remove(data);
}

}  // namespace poise::app
