#pragma once
// MuJoCo's global error and warning hooks, routed to poise's own reporting.

#include <string>

namespace poise::mujoco {

// Installs handlers so that a MuJoCo error prints "poise: MuJoCo error: <message>" to
// stderr and exits with kMujocoErrorExitCode (MuJoCo's default waits for a key on stdin),
// and a warning prints "poise: MuJoCo warning: <message>" and is counted. Idempotent.
void InstallMujocoHandlers();

inline constexpr int kMujocoErrorExitCode = 3;

// Number of MuJoCo warnings reported through the handler since start-up, and the last.
int MujocoWarningCount();
std::string LastMujocoWarning();

}  // namespace poise::mujoco
