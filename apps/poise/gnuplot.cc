#include "gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <stdlib.h>

namespace poise::app {

void RunGnuplot(const std::string& script, const std::string& what) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw std::runtime_error("cannot draw " + what +
                             ": gnuplot not found (apt-get install gnuplot-nox; "
                             "scripts/setup.sh installs it)");
  }
  // a private script file, unique even with several poise processes at once
  std::string path = (std::filesystem::temp_directory_path() / "poise-plot-XXXXXX").string();
  const int fd = mkstemp(path.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for gnuplot");
  FILE* file = fdopen(fd, "w");
  std::fwrite(script.data(), 1, script.size(), file);
  std::fclose(file);
  const std::string cmd = "gnuplot " + path + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string output;
  if (pipe) {
    char buf[1024];
    size_t n;
    while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) output.append(buf, n);
  }
  const int status = pipe ? pclose(pipe) : -1;
  std::filesystem::remove(path);
  if (status != 0) {
    throw std::runtime_error("gnuplot failed to draw " + what + ": " + output);
  }
}

std::string GnuplotQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace poise::app
