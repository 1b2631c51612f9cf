// poise: torque-based whole-body balance control on MuJoCo, from the command line.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <functional>

#include "commands.h"
#include "exit_codes.h"

int main(int argc, char** argv) {
  CLI::App app{
      "poise: torque-based whole-body balance control of legged robots on MuJoCo.\n"
      "Runs the balance controller of Hermann & Cheaib's report (COM wrench, contact "
      "wrench distribution, joint torques) and its extensions on a robot config."};
  app.require_subcommand(1);
  std::function<int()> action;
  poise::app::AddRunCommand(app, &action);
  poise::app::AddPresetsCommand(app, &action);
  poise::app::AddPushLimitCommand(app, &action);
  poise::app::AddPushSweepCommand(app, &action);
  poise::app::AddPlotCommand(app, &action);
  poise::app::AddFaultMatrixCommand(app, &action);
  poise::app::AddViewCommand(app, &action);
  poise::app::AddRecordCommand(app, &action);
  poise::app::AddRobotCommand(app, &action);
  // name an unknown command instead of CLI11's generic "a subcommand is required"
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == argv[1];
  if (!known) {
    std::fprintf(stderr, "poise: error: unknown command '%s' (see poise --help)\n", argv[1]);
    return poise::app::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : poise::app::kExitBadInput;
  }
  try {
    return action();
  } catch (const std::exception& e) {
    return poise::app::ReportError(e);
  }
}
