#pragma once
// Many push-limit measurements run in parallel: one worker thread per core, each with its
// own MuJoCo data (the model is shared read-only).

#include <functional>
#include <string>
#include <vector>

#include "poise/control/preset.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/push_limit.h"

namespace poise::sim {

struct SweepJob {
  int preset = 0;    // index into the presets given to RunSweep
  PushTrial trial;
};

struct SweepStats {
  int simulations = 0;
  double wall_s = 0;
  double simulations_per_s = 0;
  int workers = 0;
};

// The most worker threads a sweep takes (more than the machine's cores only queue).
inline constexpr int kMaxSweepWorkers = 256;

// Measures every job with `workers` threads (0 = all cores; at most kMaxSweepWorkers, else
// std::invalid_argument). progress(done, total) is
// called from the workers (serialized) after each job. Results are in job order. The
// settled stance is measured once per preset (so every job must have the same one-foot
// schedule, or none). Throws what MeasurePushLimit throws, for the
// first failing job.
std::vector<PushLimitResult> RunSweep(const mujoco::Robot& robot,
                                      const std::vector<control::Preset>& presets,
                                      const std::vector<SweepJob>& jobs,
                                      const PushLimitOptions& options, int workers,
                                      const std::function<void(int, int)>& progress,
                                      SweepStats* stats = nullptr);

// One CSV row per result (header included), and a JSON array of the results' JSON.
std::string SweepCsv(const std::vector<PushLimitResult>& results);
std::string SweepJson(const std::vector<PushLimitResult>& results, const SweepStats& stats);

}  // namespace poise::sim
