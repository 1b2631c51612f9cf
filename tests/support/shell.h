#pragma once
// Runs a shell command for the command-line tests: its exit code and its output.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace poise::testing {

struct Outcome {
  int code = -1;        // exit code, or -1 if it did not exit normally
  std::string output;   // stdout and stderr
};

// Runs `cmd` with stderr merged into stdout and no stdin.
inline Outcome Shell(const std::string& cmd) {
  Outcome o;
  FILE* pipe = popen((cmd + " 2>&1 </dev/null").c_str(), "r");
  if (!pipe) return o;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) o.output.append(buf, n);
  const int status = pclose(pipe);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace poise::testing
