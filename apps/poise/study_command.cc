// `poise study plan|run|merge|report|status`: robustness studies as sharded, resumable jobs
// (src/poise/study/study.h, docs/studies.md).

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "gnuplot.h"
#include "commands.h"
#include "exit_codes.h"
#include "poise/config/robot_config.h"
#include "poise/io/files.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/study/study.h"

namespace poise::app {

namespace {

struct StudyArgs {
  std::string study;
  std::string dir;
  std::string shard = "0/1";
  int shards = 1;
  int jobs = 0;
  std::string out;
  bool quiet = false;
};

std::string JournalDir(const StudyArgs& a, const study::Study& s) {
  return a.dir.empty() ? (std::filesystem::path("out") / ("study-" + s.name)).string() : a.dir;
}

// The wall time of one simulated second of a robot balancing with a preset (a short run).
double WallPerSimulatedSecond(const std::string& config, const std::string& preset) {
  const mujoco::Robot robot(config::LoadRobotConfig(config));
  sim::RunOptions o;
  o.duration = 0.5;
  sim::Runner runner(robot, sim::FindPreset(robot, preset), o);
  const auto start = std::chrono::steady_clock::now();
  runner.Run();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / o.duration;
}

int Plan(const StudyArgs& a) {
  const study::Study s = study::LoadStudy(a.study);
  const std::vector<study::Search> plan = study::Plan(s);
  fmt::print("study {} ({}): {} searches = {} robots x {} presets x {} fault sets x {} kinds x {} "
             "durations x {} directions\n",
             s.name, s.hash, plan.size(), s.robots.size(), s.presets.size(), s.faults.size(),
             s.kinds.size(), s.durations.size(), s.directions);
  // an estimate: a search scans to about the bound and bisects once, each trial settling,
  // a quiet half second, the push and the 3 s window
  const double trials = 1.0 / s.search.step_fraction +
                        std::log2(s.search.step_fraction / s.search.resolution_fraction) + 2;
  double total_s = 0;
  for (size_t r = 0; r < s.robots.size(); ++r) {
    const double wall = WallPerSimulatedSecond(s.robots[r], s.presets.front());
    double per_robot = 0;
    for (const study::Search& x : plan) {
      if (x.robot != static_cast<int>(r)) continue;
      const double push = std::isinf(x.duration) ? 4.0 : x.duration;
      per_robot += trials * (0.7 + 0.5 + push + 3.0) * wall;
    }
    total_s += per_robot;
    fmt::print("  {}: {:.3g} s of wall time per simulated second, about {:.2f} core-hours\n",
               s.robots[r], wall, per_robot / 3600);
  }
  fmt::print("about {:.0f} trials; {:.2f} core-hours in all (an estimate: the searches' trial "
             "counts vary)\n",
             trials * static_cast<double>(plan.size()), total_s / 3600);
  return kExitOk;
}

int Run(const StudyArgs& a) {
  const study::Study s = study::LoadStudy(a.study);
  const study::Shard shard = study::ParseShard(a.shard);
  const std::string dir = JournalDir(a, s);
  const study::RunProgress p = study::RunShard(s, shard, dir, a.jobs, [&](const study::RunProgress& q) {
    if (!a.quiet) PrintProgress(q.done, q.total);
  });
  if (!a.quiet) std::fputs("\n", stdout);
  fmt::print("shard {}/{}: {} searches done ({} found in the journal), journal {}\n", shard.index,
             shard.count, p.done, p.resumed, study::JournalPath(dir, shard));
  return kExitOk;
}

int Merge(const StudyArgs& a) {
  const study::Study s = study::LoadStudy(a.study);
  const std::string dir = JournalDir(a, s);
  const study::Merged m = study::Merge(s, dir, a.shards);
  const std::string prefix = a.out.empty() ? (std::filesystem::path(dir) / s.name).string() : a.out;
  io::WriteTextFile(prefix + ".csv", m.csv);
  io::WriteTextFile(prefix + ".json", m.json);
  fmt::print("merged {} searches of {} shards: wrote {}.csv, {}.json\n", m.searches, a.shards, prefix, prefix);
  return kExitOk;
}

// A summary of results: the capacity over the bound, mean and least, over the directions.
struct Share {
  double sum = 0, min = 1e300;
  int n = 0;
  void Add(double x) {
    sum += x;
    min = std::min(min, x);
    ++n;
  }
};

std::string DurationText(const nlohmann::json& d) {
  return d.is_string() ? d.get<std::string>() : fmt::format("{:g} s", d.get<double>());
}

int Report(const StudyArgs& a) {
  namespace fs = std::filesystem;
  const study::Study s = study::LoadStudy(a.study);
  const std::string dir = JournalDir(a, s);
  const study::Merged m = study::Merge(s, dir, a.shards);
  const std::string prefix = a.out.empty() ? (fs::path(dir) / s.name).string() : a.out;
  const nlohmann::json merged = nlohmann::json::parse(m.json);
  // per robot, preset, fault, kind and duration: the share of the bound over the directions
  std::map<std::string, Share> shares;
  std::vector<std::string> order;
  // per robot and duration, the force capacity curves of each preset and fault, and the
  // nominal bound (of the first preset and fault set)
  std::map<std::pair<std::string, std::string>, std::vector<PolarCurve>> polar;
  std::map<std::pair<std::string, std::string>, std::string> polar_name;
  for (const auto& row : merged["results"]) {
    const auto& r = row["result"];
    const std::string robot = r["robot"], preset = r["preset"], kind = r["kind"];
    const std::string duration = DurationText(r["duration_s"]);
    const std::string fault = row["fault"];
    const std::string key = fmt::format("| {} | {} | {} | {} | {} |", robot, preset, fault, kind, duration);
    if (shares.count(key) == 0) order.push_back(key);
    shares[key].Add(r["capacity_over_bound"].get<double>());
    if (kind != "force") continue;
    const double angle = std::atan2(r["direction"][1].get<double>(), r["direction"][0].get<double>()) * 180 / M_PI;
    auto& curves = polar[{robot, duration}];
    polar_name[{robot, duration}] = fmt::format("{}_{}_{}", s.name, robot, duration);
    const std::string title = preset + (fault == "none" ? "" : ", " + fault);
    auto it = std::find_if(curves.begin(), curves.end(), [&](const PolarCurve& c) { return c.title == title; });
    if (it == curves.end()) {
      if (curves.empty()) curves.push_back({"ankle-strategy bound (no fault)", {}, true});
      curves.push_back({title, {}, false});
      it = curves.end() - 1;
    }
    it->points.emplace_back(angle, r["capacity"].get<double>());
    if (curves.front().title == "ankle-strategy bound (no fault)" && fault == "none" &&
        preset == s.presets.front()) {
      curves.front().points.emplace_back(angle, r["bound"].get<double>());
    }
  }
  std::string md = fmt::format("# Study {}\n\n{} searches ({} x {} x {} x {} x {} x {} directions), "
                               "study hash {}, poise {}.\n\nCapacity over the physical bound over the "
                               "directions (mean, least):\n\n| robot | preset | faults | kind | "
                               "duration | mean | least |\n|---|---|---|---|---|---|---|\n",
                               s.name, m.searches, s.robots.size(), s.presets.size(), s.faults.size(),
                               s.kinds.size(), s.durations.size(), s.directions, s.hash, study::PoiseVersion());
  for (const std::string& key : order) {
    const Share& x = shares[key];
    md += fmt::format("{} {:.0f}% | {:.0f}% |\n", key, 100 * x.sum / x.n, 100 * x.min);
  }
  int drawn = 0;
  for (auto& [where, curves] : polar) {
    for (PolarCurve& c : curves) {
      if (!c.points.empty()) c.points.push_back(c.points.front());
    }
    std::string file = polar_name[where];
    std::replace(file.begin(), file.end(), ' ', '_');
    const std::string png = (fs::path(prefix).parent_path() / (file + ".png")).string();
    DrawPolarPlot(fmt::format("{}: force push capacity at the COM, duration {} (N; x forward, y left)",
                              where.first, where.second),
                  curves, "%g N", png);
    md += fmt::format("\n![{} {}]({})\n", where.first, where.second, fs::path(png).filename().string());
    ++drawn;
  }
  io::WriteTextFile(prefix + "_report.md", md);
  fmt::print("wrote {}_report.md and {} polar plot{}\n", prefix, drawn, drawn == 1 ? "" : "s");
  return kExitOk;
}

int StatusCommand(const StudyArgs& a) {
  const study::Study s = study::LoadStudy(a.study);
  const std::vector<study::ShardStatus> all = study::Status(s, JournalDir(a, s), a.shards);
  int done = 0, total = 0;
  double wall = 0;
  for (const study::ShardStatus& x : all) {
    fmt::print("shard {}/{}: {}\n", x.shard.index, x.shard.count,
               x.exists ? fmt::format("{} of {} searches", x.done, x.total)
                        : fmt::format("not started (0 of {})", x.total));
    done += x.done;
    total += x.total;
    wall += x.wall_s;
  }
  fmt::print("study {}: {} of {} searches ({:.0f}%)", s.name, done, total, total ? 100.0 * done / total : 0.0);
  if (done > 0 && done < total) {
    const double per = wall / done;
    fmt::print("; {:.1f} s per search on a core, about {:.2f} core-hours left", per,
               per * (total - done) / 3600);
  }
  fmt::print("\n");
  return kExitOk;
}

}  // namespace

void AddStudyCommand(CLI::App& app, std::function<int()>* action) {
  CLI::App* study = app.add_subcommand(
      "study",
      "Robustness studies as sharded, resumable jobs: a study file (robots, presets, fault "
      "sets, push kinds, durations, directions, search settings; docs/studies.md) expands "
      "into push-limit searches; shards run them and journal each as it finishes; merge puts "
      "the journals together into the CSV and JSON one unsharded run writes.");
  study->require_subcommand(1);
  const auto common = [](CLI::App* c, StudyArgs* a) {
    c->add_option("study", a->study, "study file (YAML)")->required();
    c->add_option("--dir,-d", a->dir, "the journals' folder (default: out/study-<name>)");
  };
  auto plan_args = std::make_shared<StudyArgs>();
  CLI::App* plan = study->add_subcommand("plan", "Count the study's searches and estimate their core-hours.");
  common(plan, plan_args.get());
  plan->callback([plan_args, action]() { *action = [plan_args]() { return Plan(*plan_args); }; });

  auto run_args = std::make_shared<StudyArgs>();
  CLI::App* run = study->add_subcommand(
      "run", "Run a shard's searches (those with id % N == i), resuming from its journal.");
  common(run, run_args.get());
  run->add_option("--shard", run_args->shard, "i/N (default 0/1: all of them)");
  run->add_option("-j,--jobs", run_args->jobs, "worker threads (0 = all cores)")->check(CLI::Range(0, 256));
  run->add_flag("--quiet,-q", run_args->quiet, "no progress bar");
  run->callback([run_args, action]() { *action = [run_args]() { return Run(*run_args); }; });

  auto merge_args = std::make_shared<StudyArgs>();
  CLI::App* merge = study->add_subcommand(
      "merge", "Merge the journals of N shards into <dir>/<name>.csv and .json (as one unsharded run).");
  common(merge, merge_args.get());
  merge->add_option("--shards", merge_args->shards, "how many shards ran")->required()->check(CLI::Range(1, 1000000));
  merge->add_option("--out,-o", merge_args->out, "output prefix (default: <dir>/<name>)");
  merge->callback([merge_args, action]() { *action = [merge_args]() { return Merge(*merge_args); }; });

  auto report_args = std::make_shared<StudyArgs>();
  CLI::App* report = study->add_subcommand(
      "report", "Merge the N shards' journals and draw the report: a Markdown table of capacity "
                "over bound (mean and least over the directions) per robot, preset, fault set, "
                "kind and duration, and a polar plot (PNG) per robot and duration.");
  common(report, report_args.get());
  report->add_option("--shards", report_args->shards, "how many shards ran")->required()->check(CLI::Range(1, 1000000));
  report->add_option("--out,-o", report_args->out, "output prefix (default: <dir>/<name>)");
  report->callback([report_args, action]() { *action = [report_args]() { return Report(*report_args); }; });

  auto status_args = std::make_shared<StudyArgs>();
  CLI::App* status = study->add_subcommand("status", "Progress across the shards' journals, and an estimate of the time left.");
  common(status, status_args.get());
  status->add_option("--shards", status_args->shards, "how many shards")->required()->check(CLI::Range(1, 1000000));
  status->callback([status_args, action]() { *action = [status_args]() { return StatusCommand(*status_args); }; });
}

}  // namespace poise::app
