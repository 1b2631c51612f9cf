// `poise fault-matrix`: the fault suite as a table: for each fault, does the robot stand
// 10 s, and how much of its nominal push capacity is left.

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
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
    // the JSON is written beside the table: beside a device it would be a new file there
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(a.out, ec);
    if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
        !std::filesystem::is_directory(st)) {
      throw std::invalid_argument("--out '" + a.out + "' is a device, pipe or socket, but its "
                                  "JSON is written beside it (FILE.json): give a file's path");
    }
    RefuseClashingFiles({{"--out", a.out}, {"--out's JSON", a.out + ".json"}}, RobotInputs(config));
    // writable (the folder made, as push-sweep's) before the simulations, not after them
    io::RequireWritable(a.out, true);
    io::RequireWritable(a.out + ".json", true);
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
      if (!r.stands) {
        md += " DOES NOT STAND |";
      } else if (c == 0) {
        md += fmt::format(" {:.1f} N ({:.0f}% of bound) |", r.capacity, 100 * r.share);
      } else if (!nominal.stands) {
        md += fmt::format(" {:.1f} N (n/a: the nominal robot does not stand) |", r.capacity);
      } else if (!(nominal.capacity > 0)) {
        md += fmt::format(" {:.1f} N (n/a: nominal 0) |", r.capacity);  // no share of nothing
      } else {
        md += fmt::format(" {:.1f} N ({:.0f}%) |", r.capacity, 100 * r.capacity / nominal.capacity);
      }
    }
    md += "\n";
  }
  md += fmt::format(
      "\n{} with preset {}: capacity of a {} force push at the whole-body COM under each "
      "fault, as a share of the nominal capacity (first row: share of the ankle-strategy "
      "bound). The controller is not told of any fault. {} simulations, {:.0f} s on {} "
      "workers.\n",
      config.name, preset.name, duration, stats.simulations, stats.wall_s, stats.workers);
  // the nominal robot must stand its push trials for the matrix to mean anything (push-limit's
  // rule); a fault that fells it is one of the matrix's answers
  bool nominal_stands = stands.front().stood;
  for (size_t k = 0; k < dirs.size(); ++k) nominal_stands = nominal_stands && results[k].stands;
  bool any_falls = false;
  for (const sim::PushLimitResult& r : results) any_falls = any_falls || !r.stands;
  if (any_falls) {
    md += "DOES NOT STAND: a trial fell before its push; the robot does not stand under that "
          "fault and no capacity was measured.\n";
  }
  std::fputs(md.c_str(), stdout);
  if (!a.out.empty()) {
    io::WriteTextFile(a.out, md);
    io::WriteTextFile(a.out + ".json", sim::SweepJson(results, stats) + "\n");
  }
  return nominal_stands ? kExitOk : kExitFailure;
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
