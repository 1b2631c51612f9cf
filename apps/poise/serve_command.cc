// `poise serve`: the controller behind a ZeroMQ socket (serve/server.h, docs/serve.md).

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/api/controller.h"
#include "poise/serve/server.h"

namespace poise::app {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop.store(true); }

struct ServeArgs {
  std::string robot;
  std::string preset;
  std::string one_foot;
  std::string endpoint = "tcp://127.0.0.1:5555";
  bool quiet = false;
  bool spin = false;
};

int RunServe(const ServeArgs& a) {
  const Robot robot(a.robot.empty() ? DefaultRobotConfig() : a.robot);
  ControllerOptions options;
  options.preset = a.preset;
  options.one_foot = a.one_foot;
  serve::Server server(robot, options, a.endpoint);
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  if (!a.quiet) {
    std::printf("poise serve: %s, preset %s, protocol %u, on %s (Ctrl-C stops)\n",
                robot.name().c_str(), (a.preset.empty() ? robot.default_preset() : a.preset).c_str(),
                static_cast<unsigned>(serve::kProtocolVersion), server.endpoint().c_str());
    std::fflush(stdout);
  }
  server.Serve(&g_stop, a.spin ? 0 : 100);
  if (!a.quiet) {
    std::printf("poise serve: answered %ld requests, %ld of them refused\n", server.answered(),
                server.refused());
  }
  return kExitOk;
}

}  // namespace

void AddServeCommand(CLI::App& app, std::function<int()>* action) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "serve",
      "Answer robot states with joint torques over ZeroMQ (a REP socket), for a control loop "
      "that cannot link poise: each request (a versioned binary message: time, q, v, optionally "
      "the feet's ground force) gets the torques of the controller, and a bad, stale or "
      "other-version message a reply saying what was wrong (docs/serve.md). Runs until a "
      "shutdown request, Ctrl-C or SIGTERM.");
  cmd->add_option("--robot,-r", a->robot, "robot config (default: the bundled Dodo)");
  cmd->add_option("--preset,-p", a->preset, "controller preset (default: the robot's default)");
  cmd->add_option("--one-foot", a->one_foot, "stand on one foot and back, as `poise run --one-foot` (times in the client's seconds)");
  cmd->add_option("--endpoint,-e", a->endpoint, "ZeroMQ endpoint to bind (tcp://127.0.0.1:PORT; * picks a port)")
      ->default_val("tcp://127.0.0.1:5555");
  cmd->add_flag("--spin", a->spin,
                "poll the socket without sleeping: a quicker answer (no wake-up), one core kept busy");
  cmd->add_flag("--quiet,-q", a->quiet, "print nothing");
  cmd->callback([a, action]() { *action = [a]() { return RunServe(*a); }; });
}

}  // namespace poise::app
