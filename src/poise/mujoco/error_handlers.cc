#include "poise/mujoco/error_handlers.h"

#include <mujoco/mujoco.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace poise::mujoco {

namespace {

std::atomic<int> warning_count{0};
std::mutex warning_mutex;
std::string last_warning;

void OnError(const char* msg) {
  // MuJoCo's state is undefined after an error, so the only safe action is to stop.
  std::fprintf(stderr, "poise: MuJoCo error: %s\n", msg);
  std::fflush(stderr);
  std::_Exit(kMujocoErrorExitCode);
}

void OnWarning(const char* msg) {
  ++warning_count;
  {
    std::lock_guard<std::mutex> lock(warning_mutex);
    last_warning = msg;
  }
  std::fprintf(stderr, "poise: MuJoCo warning: %s\n", msg);
}

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = OnError;
  mju_user_warning = OnWarning;
}

int MujocoWarningCount() { return warning_count.load(); }

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(warning_mutex);
  return last_warning;
}

}  // namespace poise::mujoco
