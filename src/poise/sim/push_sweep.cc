#include "poise/sim/push_sweep.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <nlohmann/json.hpp>
#include <thread>

namespace poise::sim {

std::vector<PushLimitResult> RunSweep(const mujoco::Robot& robot,
                                      const std::vector<control::Preset>& presets,
                                      const std::vector<SweepJob>& jobs,
                                      const PushLimitOptions& options, int workers,
                                      const std::function<void(int, int)>& progress,
                                      SweepStats* stats) {
  if (workers < 0 || workers > kMaxSweepWorkers) {
    throw std::invalid_argument("worker threads " + std::to_string(workers) +
                                ": must be 0 (all cores) to " + std::to_string(kMaxSweepWorkers));
  }
  const auto start = std::chrono::steady_clock::now();
  // the settled stance of each preset, once: every job stands the same way
  const OneFootStance one_foot = jobs.empty() ? OneFootStance{} : jobs.front().trial.one_foot;
  for (const SweepJob& job : jobs) {
    if (job.trial.one_foot.foot != one_foot.foot) {
      throw std::invalid_argument("a sweep's jobs must all stand on the same feet");
    }
  }
  std::vector<SettledStance> stances;
  for (const control::Preset& p : presets) {
    stances.push_back(MeasureSettledStance(robot, p, options.criteria.quiet, one_foot));
  }

  if (workers <= 0) workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  workers = std::min<int>(workers, static_cast<int>(jobs.size()));
  std::vector<PushLimitResult> results(jobs.size());
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  int done = 0;
  auto work = [&]() {
    for (size_t i = next++; i < jobs.size() && !failed; i = next++) {
      try {
        const SweepJob& job = jobs[i];
        results[i] = MeasurePushLimit(robot, presets.at(job.preset), job.trial, options,
                                      stances.at(job.preset));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, static_cast<int>(jobs.size()));
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  if (stats) {
    stats->workers = workers;
    stats->wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->simulations = 0;
    for (const PushLimitResult& r : results) stats->simulations += r.simulations;
    stats->simulations_per_s = stats->simulations / stats->wall_s;
  }
  return results;
}

std::string SweepCsv(const std::vector<PushLimitResult>& results) {
  std::string out =
      "robot,preset,kind,dir_x,dir_y,dir_z,angle_deg,duration_s,capacity,impulse_Ns,bound,"
      "capacity_over_bound,above_bound,peak_base_rotation_deg,bracketed,simulations,limited_by,"
      "step_bound,capacity_over_step_bound,steps,touchdown_s,step_length_m\n";
  for (const PushLimitResult& r : results) {
    const Eigen::Vector3d& d = r.trial.direction;
    // a stepping preset's one-step bound and its step; empty where no step was taken
    const std::string step =
        r.step_bound > 0 ? fmt::format(",{:.6g},{:.4f},{},{:.4f},{:.4f}", r.step_bound, r.step_share,
                                       r.steps, r.touchdown, r.step_length)
                         : std::string(",,,,,");
    out += fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.3f},{},{:.6g},{:.6g},{:.6g},{:.4f},{},{:.3f},{},{},\"{}\"{}\n",
                       r.robot, r.preset, ToString(r.trial.kind), d.x(), d.y(), d.z(),
                       std::atan2(d.y(), d.x()) * 180.0 / M_PI,
                       std::isinf(r.trial.duration) ? std::string("sustained")
                                                    : fmt::format("{:g}", r.trial.duration),
                       r.capacity, r.impulse, r.bound, r.share, r.above_bound ? 1 : 0,
                       r.peak_tilt_deg, r.bracketed ? 1 : 0, r.simulations, r.limited_by, step);
  }
  return out;
}

std::string SweepJson(const std::vector<PushLimitResult>& results, const SweepStats& stats) {
  nlohmann::ordered_json j;
  j["simulations"] = stats.simulations;
  j["workers"] = stats.workers;
  j["wall_s"] = stats.wall_s;
  j["simulations_per_s"] = stats.simulations_per_s;
  j["results"] = nlohmann::ordered_json::array();
  for (const PushLimitResult& r : results) {
    j["results"].push_back(nlohmann::ordered_json::parse(ToJson(r)));
  }
  // a name that is not UTF-8 (a model's body) is written with U+FFFD, not thrown at
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace poise::sim
