// poise: torque-based whole-body balance control on MuJoCo, from the command line.

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <exception>
#include <functional>

#include "commands.h"
#include "exit_codes.h"

namespace {

// Options whose value names something (a file, a preset, a foot, a body): an empty value
// would silently mean "not given", so it is refused.
void RefuseEmptyValues(CLI::App* app) {
  static const char* const kNamed[] = {"robot", "preset", "presets", "one-foot", "body", "out",
                                       "output", "log", "summary", "json", "frames-dir",
                                       "screenshot", "script", "camera", "kind", "dir",
                                       "durations", "title"};
  for (CLI::Option* o : app->get_options()) {
    // numbers are decimal, as in configs and specs: CLI11 would also read 0x10 as 16
    const std::string type = o->get_type_name();
    if (type == "INT" || type == "UINT" || type == "FLOAT") {
      o->check([](const std::string& v) {
        return v.find_first_of("xX \t") != std::string::npos ? "'" + v + "' is not a decimal number"
                                                           : std::string();
      });
    }
    for (const char* name : kNamed) {
      if (o->check_lname(name)) {
        o->check([](const std::string& v) {
          return v.empty() ? std::string("an empty value names nothing") : std::string();
        });
      }
    }
  }
  for (CLI::App* sub : app->get_subcommands({})) RefuseEmptyValues(sub);
}

// The first word of the command line that is not one of the commands: "robot frob".
std::string UnknownCommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* at = &app;
  std::string path;
  for (int k = 1; k < argc && argv[k][0] != '-'; ++k) {
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : at->get_subcommands({})) {
      if (sub->get_name() == argv[k]) next = sub;
    }
    path += (path.empty() ? "" : " ") + std::string(argv[k]);
    if (next == nullptr) return at->get_subcommands({}).empty() ? std::string() : path;
    at = next;
  }
  return "";
}

// Whatever went to stdout, flushed: a failed write (a full disk, a closed pipe) loses the
// output, which is an error like any other failed write.
int FlushStdout(int code) {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "poise: file error: cannot write standard output: %s\n",
                 errno != 0 ? std::strerror(errno) : "I/O error");
    return poise::app::kExitFileError;
  }
  return code;
}

}  // namespace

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
  poise::app::AddServeCommand(app, &action);
  poise::app::AddStudyCommand(app, &action);
  RefuseEmptyValues(&app);
  // name an unknown command instead of CLI11's generic "a subcommand is required"
  const std::string unknown = UnknownCommand(app, argc, argv);
  if (!unknown.empty()) {
    std::fprintf(stderr, "poise: error: unknown command '%s' (see poise --help)\n", unknown.c_str());
    return poise::app::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : poise::app::kExitBadInput;
  }
  int code = poise::app::kExitOk;
  try {
    code = action();
  } catch (const std::exception& e) {
    code = poise::app::ReportError(e);
  }
  return FlushStdout(code);
}
