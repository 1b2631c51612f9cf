// `poise push-sweep` and `poise report-table`: push capacities over directions, durations
// and presets, in parallel, as CSV/JSON, polar plots and the report's table.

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
#include "gnuplot.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/push_sweep.h"

namespace poise::app {

namespace {

// --directions at most: one per degree
constexpr int kMaxSweepDirections = 360;

// Writes the file, creating its folder first (the sweeps' outputs default to out/); throws
// io::FileError naming it and the reason when it cannot be written.
void WriteOutputFile(const std::string& path, const std::string& text) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.has_parent_path() && !std::filesystem::exists(p.parent_path(), ec)) {
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) {
      throw io::FileError("cannot create the folder of '" + path + "': " + ec.message());
    }
  }
  io::WriteTextFile(path, text);
}

// Throws std::invalid_argument when --out names a device, pipe or socket: files named after
// it are written beside it (/dev/null.csv, /dev/null.json), not into it.
void RefuseDevicePrefix(const std::string& out, const std::string& written) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(out, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
      !std::filesystem::is_directory(st)) {
    throw std::invalid_argument("--out '" + out + "' is a device, pipe or socket, but files "
                                "named after it are written beside it (" + written +
                                "): give a file's path");
  }
}

// "DOES NOT STAND" when a trial fell before its push (no capacity was measured), for the
// tables; the command then exits with kExitFailure, as push-limit does.
bool Stands(const std::vector<sim::PushLimitResult>& results) {
  for (const sim::PushLimitResult& r : results) {
    if (!r.stands) return false;
  }
  return true;
}

std::string DurationLabel(double T) {
  return std::isinf(T) ? std::string("sustained") : fmt::format("{:g}", T);
}

// A progress bar on stderr: jobs done, simulations per second.

std::vector<control::Preset> FindPresets(const mujoco::Robot& robot,
                                        const std::vector<std::string>& names) {
  const config::RobotPresets resolved = sim::ResolvePresets(robot);
  std::vector<control::Preset> presets;
  for (const std::string& n : names) presets.push_back(resolved.Find(n));
  if (presets.empty()) throw std::invalid_argument("--presets: at least one preset is needed");
  return presets;
}

// One polar plot per duration: capacity of each preset and the bound, per direction.
void DrawPolar(const std::vector<sim::PushLimitResult>& results,
               const std::vector<control::Preset>& presets, double T, const std::string& png) {
  const auto of_this_duration = [T](const sim::PushLimitResult& r) {
    return r.trial.duration == T || (std::isinf(r.trial.duration) && std::isinf(T));
  };
  // one curve per preset (closed loop: first direction repeated), then the bound
  std::vector<PolarCurve> curves;
  for (size_t p = 0; p <= presets.size(); ++p) {
    const bool bound = p == presets.size();
    PolarCurve c;
    c.title = bound ? "ankle-strategy bound" : presets[p].name;
    c.dashed = bound;
    for (const sim::PushLimitResult& r : results) {
      if (!of_this_duration(r) || r.preset != presets[bound ? 0 : p].name) continue;
      const double angle = std::atan2(r.trial.direction.y(), r.trial.direction.x()) * 180 / M_PI;
      c.points.emplace_back(angle, bound ? r.bound : r.capacity);
    }
    if (c.points.empty()) continue;
    c.points.push_back(c.points.front());
    curves.push_back(c);
  }
  const std::string title = fmt::format(
      "{}: force push capacity at the COM, duration {} (N; x forward, y left)",
      results.front().robot, std::isinf(T) ? std::string("sustained") : fmt::format("{:g} s", T));
  DrawPolarPlot(title, curves, "%g N", png);
}

struct SweepArgs {
  LimitArgs limit;
  std::vector<std::string> presets = {"qp", "report-qp", "report-pinv"};
  std::vector<std::string> durations = {"0.1", "1", "sustained"};
  int directions = 16;
  int jobs = 0;
  std::string out = "out/sweep";
  bool no_plot = false;
};

// What push-sweep and report-table set up alike: the robot, the presets, the durations,
// and the scenario (faults, one foot) every trial shares. Throws on bad input.
struct SweepSetup {
  SweepSetup(const LimitArgs& limit, const std::vector<std::string>& preset_names,
             const std::vector<std::string>& duration_texts)
      : config(LoadValidated(limit)),
        robot(config),
        presets(FindPresets(robot, preset_names)) {  // with the derived gains
    for (const std::string& d : duration_texts) durations.push_back(ParseDuration(d));
    RefuseRepeats("--presets", preset_names);
    RefuseRepeats("--durations", duration_texts);
    for (size_t i = 0; i < durations.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        if (DurationLabel(durations[i]) == DurationLabel(durations[j])) {
          throw std::invalid_argument("--durations: '" + duration_texts[j] + "' and '" +
                                      duration_texts[i] + "' are the same duration");
        }
      }
    }
    FillTrialScenario(limit, &scenario);
    sim::RequireStepLongPhases(scenario.one_foot, robot.info().timestep);
  }
  static void RefuseRepeats(const std::string& option, const std::vector<std::string>& values) {
    for (size_t i = 0; i < values.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        if (values[i] == values[j]) {
          throw std::invalid_argument(option + ": '" + values[i] + "' given twice");
        }
      }
    }
  }
  static config::RobotConfig LoadValidated(const LimitArgs& limit) {
    ValidateLimitOptions(limit.options);
    return config::LoadRobotConfig(limit.robot);
  }
  config::RobotConfig config;
  mujoco::Robot robot;
  std::vector<control::Preset> presets;
  std::vector<double> durations;
  sim::PushTrial scenario;  // a trial with only the shared scenario fields set
};

int RunPushSweep(const SweepArgs& a) {
  if (a.directions < 1 || a.directions > kMaxSweepDirections) {
    throw std::invalid_argument("--directions must be in [1, " +
                                std::to_string(kMaxSweepDirections) + "], got " +
                                std::to_string(a.directions));
  }
  RequireFileName("--out", a.out);
  RefuseDevicePrefix(a.out, "PREFIX.csv, PREFIX.json, PREFIX_DURATION.png");
  const SweepSetup setup(a.limit, SplitListOption("--presets", a.presets),
                         SplitListOption("--durations", a.durations));
  const mujoco::Robot& robot = setup.robot;
  const std::vector<control::Preset>& presets = setup.presets;
  const std::vector<double>& durations = setup.durations;
  std::vector<NamedFile> outputs = {{"--out's CSV", a.out + ".csv"}, {"--out's JSON", a.out + ".json"}};
  for (double T : durations) outputs.push_back({"--out's plot", a.out + "_" + DurationLabel(T) + ".png"});
  RefuseClashingFiles(outputs, RobotInputs(setup.config));
  // every output writable (its folder made) before the searches, not after them
  const bool plots = !a.no_plot && a.directions >= 3;
  for (const NamedFile& out : outputs) {
    if (plots || out.role != "--out's plot") io::RequireWritable(out.path, true);
  }

  std::vector<sim::SweepJob> jobs;
  for (size_t p = 0; p < presets.size(); ++p) {
    for (double T : durations) {
      for (int k = 0; k < a.directions; ++k) {
        const double angle = 2 * M_PI * k / a.directions;
        sim::SweepJob job;
        job.preset = static_cast<int>(p);
        job.trial = setup.scenario;
        job.trial.direction = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
        job.trial.duration = T;
        jobs.push_back(job);
      }
    }
  }
  std::fprintf(stderr, "push-sweep: %zu searches (%zu presets x %zu durations x %d directions)\n",
               jobs.size(), presets.size(), durations.size(), a.directions);
  sim::SweepStats stats;
  const std::vector<sim::PushLimitResult> results =
      sim::RunSweep(robot, presets, jobs, a.limit.options, a.jobs, PrintProgress, &stats);
  WriteOutputFile(a.out + ".csv", sim::SweepCsv(results));
  WriteOutputFile(a.out + ".json", sim::SweepJson(results, stats) + "\n");
  std::printf("%d simulations in %.1f s on %d workers: %.1f simulations/s\n", stats.simulations,
              stats.wall_s, stats.workers, stats.simulations_per_s);
  // per preset and duration: the smallest and mean share of the bound
  for (const control::Preset& p : presets) {
    for (double T : durations) {
      double worst = 1e9, sum = 0, step_worst = 1e9;
      int n = 0, fallen = 0, stepped = 0;
      for (const sim::PushLimitResult& r : results) {
        if (r.preset != p.name || DurationLabel(r.trial.duration) != DurationLabel(T)) continue;
        worst = std::min(worst, r.share);
        sum += r.share;
        ++n;
        if (r.step_bound > 0) {
          step_worst = std::min(step_worst, r.step_share);
          ++stepped;
        }
        if (!r.stands) ++fallen;
      }
      if (fallen > 0) {
        std::printf("  %-12s %-10s DOES NOT STAND (%d of %d directions: a trial fell before "
                    "its push)\n", p.name.c_str(), DurationLabel(T).c_str(), fallen, n);
        continue;
      }
      std::printf("  %-12s %-10s capacity/bound: min %3.0f%%, mean %3.0f%%", p.name.c_str(),
                  DurationLabel(T).c_str(), 100 * worst, 100 * sum / n);
      if (stepped > 0) {
        std::printf("; of the one-step bound where it stepped (%d of %d directions): min %3.0f%%",
                    stepped, n, 100 * step_worst);
      }
      std::printf("\n");
    }
  }
  std::printf("wrote %s.csv, %s.json\n", a.out.c_str(), a.out.c_str());
  if (plots) {
    for (double T : durations) {
      const std::string png = a.out + "_" + DurationLabel(T) + ".png";
      DrawPolar(results, presets, T, png);
      std::printf("wrote %s\n", png.c_str());
    }
  } else if (!a.no_plot) {
    std::printf("no polar plot drawn: a polar plot needs --directions 3 or more, got %d\n",
                a.directions);
  }
  return Stands(results) ? kExitOk : kExitFailure;
}

struct TableArgs {
  LimitArgs limit;
  std::vector<std::string> presets = {"report-pinv", "report-qp", "qp"};
  std::vector<std::string> durations = {"0.1", "1", "sustained"};
  int jobs = 0;
  std::string out;
};

int RunReportTable(const TableArgs& a) {
  const SweepSetup setup(a.limit, SplitListOption("--presets", a.presets),
                         SplitListOption("--durations", a.durations));
  if (!a.out.empty()) {
    RequireFileName("--out", a.out);
    RefuseDevicePrefix(a.out, "FILE.json");
    RefuseClashingFiles({{"--out", a.out}, {"--out's JSON", a.out + ".json"}},
                        RobotInputs(setup.config));
    // writable (the folder made) before the searches, not after them
    io::RequireWritable(a.out, true);
    io::RequireWritable(a.out + ".json", true);
  }
  const mujoco::Robot& robot = setup.robot;
  const std::vector<control::Preset>& presets = setup.presets;
  const std::vector<double>& durations = setup.durations;
  // the report's rows: force along x, force along y, torque about x
  struct Row {
    const char* label;
    sim::PushKind kind;
    Eigen::Vector3d dir;
  };
  const std::vector<Row> rows = {{"force along x", sim::PushKind::kForce, Eigen::Vector3d::UnitX()},
                                 {"force along y", sim::PushKind::kForce, Eigen::Vector3d::UnitY()},
                                 {"torque about x", sim::PushKind::kTorque, Eigen::Vector3d::UnitX()}};
  std::vector<sim::SweepJob> jobs;
  for (const Row& row : rows) {
    for (double T : durations) {
      for (size_t p = 0; p < presets.size(); ++p) {
        sim::SweepJob job;
        job.preset = static_cast<int>(p);
        job.trial = setup.scenario;
        job.trial.kind = row.kind;
        job.trial.direction = row.dir;
        job.trial.duration = T;
        jobs.push_back(job);
      }
    }
  }
  std::fprintf(stderr, "report-table: %zu searches\n", jobs.size());
  sim::SweepStats stats;
  const std::vector<sim::PushLimitResult> results =
      sim::RunSweep(robot, presets, jobs, a.limit.options, a.jobs, PrintProgress, &stats);
  std::string md = "| push | duration | bound |";
  for (const control::Preset& p : presets) md += " `" + p.name + "` |";
  md += "\n|---|---|---|";
  for (size_t p = 0; p < presets.size(); ++p) md += "---|";
  md += "\n";
  size_t i = 0;
  for (const Row& row : rows) {
    for (double T : durations) {
      const bool force = row.kind == sim::PushKind::kForce;
      const std::string unit = force ? "N" : "N m";
      md += fmt::format("| {} | {} | {:.1f} {} |", row.label,
                        std::isinf(T) ? std::string("sustained") : fmt::format("{:g} s", T),
                        results[i].bound, unit);
      for (size_t p = 0; p < presets.size(); ++p, ++i) {
        md += results[i].stands ? fmt::format(" {:.1f} {} ({:.0f}%) |", results[i].capacity,
                                              unit, 100 * results[i].share)
                                : std::string(" DOES NOT STAND |");
      }
      md += "\n";
    }
  }
  md += fmt::format(
      "\nCapacity of {} (share of the physical bound): the largest push at the whole-body COM "
      "(force) or on the base (torque) it recovers from. Each share is against the bound of "
      "that preset's own settled stance (the column shows the first preset's). {} "
      "simulations, {:.0f} s on {} workers.\n",
      setup.config.name, stats.simulations, stats.wall_s, stats.workers);
  if (!Stands(results)) {
    md += "DOES NOT STAND: a trial fell before its push; the robot does not stand in this "
          "scenario and no capacity was measured.\n";
  }
  std::fputs(md.c_str(), stdout);
  if (!a.out.empty()) {
    WriteOutputFile(a.out, md);
    WriteOutputFile(a.out + ".json", sim::SweepJson(results, stats) + "\n");
  }
  return Stands(results) ? kExitOk : kExitFailure;
}

}  // namespace

void AddPushSweepCommand(CLI::App& app, std::function<int()>* action) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "push-sweep",
      std::string("Force push capacity over horizontal directions, durations and presets, in "
                  "parallel on all cores, next to the ankle-strategy bound; writes "
                  "<out>.csv, <out>.json and a polar plot <out>_<duration>.png per duration. "
                  "Each capacity is a push-limit search (see poise push-limit --help). ") +
          kRecoveryHelp);
  AddLimitOptions(cmd, &a->limit);
  cmd->add_option("--presets", a->presets, "presets to compare, comma-separated");
  cmd->add_option("--durations", a->durations,
                  "push durations in s, or 'sustained', comma-separated");
  cmd->add_option("--directions", a->directions,
                  "number of directions around the circle, 1 to 360")
      ->default_val(16);
  AddJobsOption(cmd, &a->jobs);
  cmd->add_option("--out,-o", a->out, "output path prefix")->default_val("out/sweep");
  cmd->add_flag("--no-plot", a->no_plot, "skip the PNG plots");
  cmd->callback([a, action]() {
    if (a->limit.robot.empty()) a->limit.robot = DefaultRobotConfig();
    *action = [a]() { return RunPushSweep(*a); };
  });

  auto t = std::make_shared<TableArgs>();
  CLI::App* table = app.add_subcommand(
      "report-table",
      "The report's disturbance table, reproduced: largest force along x and y and torque "
      "about x that the robot recovers from, per preset and push duration, each with its "
      "share of the physical bound, as a Markdown table (and JSON with --out).");
  AddLimitOptions(table, &t->limit);
  table->add_option("--presets", t->presets, "columns, comma-separated");
  table->add_option("--durations", t->durations,
                    "push durations in s, or 'sustained', comma-separated");
  AddJobsOption(table, &t->jobs);
  table->add_option("--out,-o", t->out, "also write the table to this file (and <file>.json)");
  table->callback([t, action]() {
    if (t->limit.robot.empty()) t->limit.robot = DefaultRobotConfig();
    *action = [t]() { return RunReportTable(*t); };
  });
}

}  // namespace poise::app
