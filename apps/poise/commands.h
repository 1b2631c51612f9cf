#pragma once
// The subcommands of the `poise` command line: each registers itself on the app and sets
// *action to its body when chosen. Their shared options and helpers are in cli.h, the exit
// codes in exit_codes.h.

#include <CLI/CLI.hpp>

#include <functional>

namespace poise::app {

void AddRunCommand(CLI::App& app, std::function<int()>* action);
void AddPresetsCommand(CLI::App& app, std::function<int()>* action);
void AddPushLimitCommand(CLI::App& app, std::function<int()>* action);
void AddPushSweepCommand(CLI::App& app, std::function<int()>* action);
void AddPlotCommand(CLI::App& app, std::function<int()>* action);
void AddFaultMatrixCommand(CLI::App& app, std::function<int()>* action);
void AddViewCommand(CLI::App& app, std::function<int()>* action);
void AddRecordCommand(CLI::App& app, std::function<int()>* action);
// `poise robot check` and `poise robot init`.
void AddRobotCommand(CLI::App& app, std::function<int()>* action);
// `poise serve`.
void AddServeCommand(CLI::App& app, std::function<int()>* action);
// `poise study plan|run|merge|status`.
void AddStudyCommand(CLI::App& app, std::function<int()>* action);

}  // namespace poise::app
