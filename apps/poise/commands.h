#pragma once
// The subcommands of the `poise` command line.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace poise::app {

// Exit codes: 0 done, 1 the run itself reports a failure, 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

// The robot config used when --robot is not given.
std::string DefaultRobotConfig();

// Registers `run` and `presets` on the app; *action is set to the chosen command's body.
void AddRunCommand(CLI::App& app, std::function<int()>* action);
void AddPresetsCommand(CLI::App& app, std::function<int()>* action);

}  // namespace poise::app
