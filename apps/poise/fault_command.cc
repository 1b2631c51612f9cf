// `poise fault-matrix`: the fault suite as a table: for each fault, does the robot stand
// 10 s, and how much of its nominal push capacity is left.

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/faults.h"
#include "poise/sim/push_sweep.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"

namespace poise::app {

namespace {

struct MatrixArgs {
  LimitArgs limit;
  std::string preset;
  double stand = 10.0;
  std::string duration = "0.1";
  int jobs = 0;
  std::string out;
};

struct Direction {
  const char* label;
  Eigen::Vector3d dir;
};

int RunFaultMatrix(const MatrixArgs& a) {
  ValidateLimitOptions(a.limit.options);
  if (!(a.stand > 0) || !(a.stand <= sim::kMaxRunDuration)) {
    throw std::invalid_argument(fmt::format("--stand {:g}: must be a time > 0 and at most {:g} s",
                                            a.stand, sim::kMaxRunDuration));
  }
  const double T = ParseDuration(a.duration);
  const config::RobotConfig config = config::LoadRobotConfig(a.limit.robot);
  if (!a.out.empty()) {
    RequireFileName("--out", a.out);
    RefuseClashingFiles({{"--out", a.out}, {"--out's JSON", a.out + ".json"}}, RobotInputs(config));
  }
  const mujoco::Robot robot(config);
  const control::Preset preset =
      sim::FindPreset(robot, a.preset);
  std::vector<sim::FaultCase> cases = {{"none (nominal)", sim::Faults{}}};
  for (const sim::FaultCase& c : sim::StandardFaultCases()) cases.push_back(c);
  const std::vector<Direction> dirs = {{"+x", Eigen::Vector3d::UnitX()},
                                       {"-x", -Eigen::Vector3d::UnitX()},
                                       {"+y", Eigen::Vector3d::UnitY()}};
  // standing: one quiet run per fault
  struct Stand {
    bool stood;
    double max_com_error;
  };
  std::vector<Stand> stands;
  for (const sim::FaultCase& c : cases) {
    sim::RunOptions o;
    o.duration = a.stand;
    o.faults = c.faults;
    sim::Runner runner(robot, preset, o);
    const sim::RunSummary s = runner.Run();
    stands.push_back({!s.fell, s.max_com_error});
  }
  // capacity: a push-limit search per fault and direction, in parallel
  std::vector<sim::SweepJob> jobs;
  for (const sim::FaultCase& c : cases) {
    for (const Direction& d : dirs) {
      sim::SweepJob job;
      job.trial.direction = d.dir;
      job.trial.duration = T;
      job.trial.faults = c.faults;
      jobs.push_back(job);
    }
  }
  std::fprintf(stderr, "fault-matrix: %zu faults, %zu searches\n", cases.size(), jobs.size());
  sim::SweepStats stats;
  const std::vector<sim::PushLimitResult> results =
      sim::RunSweep(robot, {preset}, jobs, a.limit.options, a.jobs, PrintProgress, &stats);
  const std::string duration = std::isinf(T) ? "sustained" : fmt::format("{:g} s", T);
  std::string md = fmt::format("| fault | stands {:g} s (max COM error) |", a.stand);
  for (const Direction& d : dirs) md += fmt::format(" {} push, {} |", d.label, duration);
  md += "\n|---|---|";
  for (size_t k = 0; k < dirs.size(); ++k) md += "---|";
  md += "\n";
  for (size_t c = 0; c < cases.size(); ++c) {
    md += fmt::format("| {} | {} ({:.1f} mm) |", cases[c].name, stands[c].stood ? "yes" : "FELL",
                      1e3 * stands[c].max_com_error);
    for (size_t k = 0; k < dirs.size(); ++k) {
      const sim::PushLimitResult& r = results[c * dirs.size() + k];
      const sim::PushLimitResult& nominal = results[k];
      const double left = nominal.capacity > 0 ? r.capacity / nominal.capacity : 0.0;
      md += c == 0 ? fmt::format(" {:.1f} N ({:.0f}% of bound) |", r.capacity, 100 * r.share)
                   : fmt::format(" {:.1f} N ({:.0f}%) |", r.capacity, 100 * left);
    }
    md += "\n";
  }
  md += fmt::format(
      "\n{} with preset {}: capacity of a {} force push at the whole-body COM under each "
      "fault, as a share of the nominal capacity (first row: share of the ankle-strategy "
      "bound). The controller is not told of any fault. {} simulations, {:.0f} s on {} "
      "workers.\n",
      config.name, preset.name, duration, stats.simulations, stats.wall_s, stats.workers);
  std::fputs(md.c_str(), stdout);
  if (!a.out.empty()) {
    io::WriteTextFile(a.out, md);
    io::WriteTextFile(a.out + ".json", sim::SweepJson(results, stats) + "\n");
  }
  return kExitOk;
}

}  // namespace

void AddFaultMatrixCommand(CLI::App& app, std::function<int()>* action) {
  auto a = std::make_shared<MatrixArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fault-matrix",
      std::string("The fault suite as a table: for each fault (sensor noise, control delay, "
                  "heavier robot, payload, low friction, tilted floor, weaker motors), whether "
                  "the robot stands, and its push capacity along +x, -x and +y as a share of "
                  "the nominal one. ") +
          kRecoveryHelp);
  AddLimitOptions(cmd, &a->limit);
  // the matrix runs its own faults, one at a time: a fault of the user's has no place
  cmd->remove_option(cmd->get_option("--fault"));
  cmd->remove_option(cmd->get_option("--one-foot"));  // its stands are in double support
  cmd->add_option("--preset,-p", a->preset, "controller preset (default: the robot's default)");
  cmd->add_option("--stand", a->stand, "quiet standing time per fault, s")->default_val(10.0);
  cmd->add_option("--duration,-T", a->duration, "push duration in s, or 'sustained'")
      ->default_val("0.1");
  AddJobsOption(cmd, &a->jobs);
  cmd->add_option("--out,-o", a->out, "also write the table to this file (and <file>.json)");
  cmd->callback([a, action]() {
    if (a->limit.robot.empty()) a->limit.robot = DefaultRobotConfig();
    *action = [a]() { return RunFaultMatrix(*a); };
  });
}

}  // namespace poise::app
