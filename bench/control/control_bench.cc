// The control step on Dodo next to one MuJoCo step: state extraction, the controller's
// three steps per preset, and mj_step, measured in quiet stance.

#include <benchmark/benchmark.h>

#include <string>

#include "poise/mujoco/robot.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"

namespace {

const poise::mujoco::Robot& Dodo() {
  static const poise::mujoco::Robot robot(
      poise::config::LoadRobotConfig(std::string(POISE_SOURCE_DIR) + "/models/dodo/dodo.yaml"));
  return robot;
}

// A runner that has settled and balanced for a second, so the controller is in its
// steady state.
poise::sim::Runner SettledRunner(const std::string& preset) {
  poise::sim::RunOptions options;
  options.duration = 1.0;
  poise::sim::Runner runner(Dodo(), poise::sim::FindPreset(Dodo(), preset), options);
  runner.Run();
  return runner;
}

void BM_ExtractState(benchmark::State& st) {
  poise::sim::Runner runner = SettledRunner("qp");
  poise::control::RobotState s;
  s.Resize(Dodo().info());
  for (auto _ : st) {
    Dodo().ExtractState(runner.mutable_data(), &s);
    benchmark::DoNotOptimize(s.J_WCom.data());
  }
}
BENCHMARK(BM_ExtractState);

void BM_ControlCompute(benchmark::State& st, const std::string& preset) {
  poise::sim::Runner runner = SettledRunner(preset);
  poise::control::RobotState s;
  s.Resize(Dodo().info());
  Dodo().ExtractState(runner.mutable_data(), &s);
  poise::control::BalanceController& c = runner.controller();
  poise::control::Command cmd = c.MakeCommand();
  for (auto _ : st) {
    c.Compute(s, &cmd);
    benchmark::DoNotOptimize(cmd.ctrl.data());
  }
}
BENCHMARK_CAPTURE(BM_ControlCompute, qp, std::string("qp"));
BENCHMARK_CAPTURE(BM_ControlCompute, report_qp, std::string("report-qp"));
BENCHMARK_CAPTURE(BM_ControlCompute, report_pinv, std::string("report-pinv"));

// Whole control step as the runner does it: extract state + compute.
void BM_ControlStep(benchmark::State& st) {
  poise::sim::Runner runner = SettledRunner("qp");
  poise::control::RobotState s;
  s.Resize(Dodo().info());
  poise::control::BalanceController& c = runner.controller();
  poise::control::Command cmd = c.MakeCommand();
  for (auto _ : st) {
    Dodo().ExtractState(runner.mutable_data(), &s);
    c.Compute(s, &cmd);
    benchmark::DoNotOptimize(cmd.ctrl.data());
  }
}
BENCHMARK(BM_ControlStep);

// One physics step of Dodo standing (the controller's last torques held fixed; the state
// is restored every 100 steps so the robot never drifts far from stance).
void BM_MjStep(benchmark::State& st) {
  poise::sim::Runner runner = SettledRunner("qp");
  const mjModel* m = Dodo().model();
  mjData* d = runner.mutable_data();
  mjData* saved = mj_copyData(nullptr, m, d);
  int n = 0;
  for (auto _ : st) {
    mj_step(m, d);
    benchmark::DoNotOptimize(d->qpos);
    if (++n % 100 == 0) {
      st.PauseTiming();
      mj_copyData(d, m, saved);
      st.ResumeTiming();
    }
  }
  mj_deleteData(saved);
}
BENCHMARK(BM_MjStep);

}  // namespace

BENCHMARK_MAIN();
