// The control step next to one MuJoCo step, measured in quiet stance: on Dodo the state
// extraction, the controller's three steps per preset, the whole step and mj_step; on
// every shared robot found (../shared/robots, or POISE_SHARED) the whole step of `qp` and
// mj_step, so the ratio is read per robot (ControlStep/<robot> over MjStep/<robot>).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "poise/api/controller.h"
#include "poise/api/simulation.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/push.h"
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

// A robot's runner settled and balanced for a second with qp.
poise::sim::Runner SettledRunner(const poise::mujoco::Robot& robot) {
  poise::sim::RunOptions options;
  options.duration = 1.0;
  poise::sim::Runner runner(robot, poise::sim::FindPreset(robot, "qp"), options);
  runner.Run();
  return runner;
}

// Whole control step as the runner does it: extract state + compute.
void BM_ControlStep(benchmark::State& st, const poise::mujoco::Robot* robot) {
  poise::sim::Runner runner = SettledRunner(*robot);
  poise::control::RobotState s;
  s.Resize(robot->info());
  poise::control::BalanceController& c = runner.controller();
  poise::control::Command cmd = c.MakeCommand();
  for (auto _ : st) {
    robot->ExtractState(runner.mutable_data(), &s);
    c.Compute(s, &cmd);
    benchmark::DoNotOptimize(cmd.ctrl.data());
  }
}

// The whole control step on Dodo with qp-step while a foot is in the air: pushed 30 N
// forward for 0.1 s, stopped 0.1 s into the first swing (the swing foot tracked, one foot
// loaded). The contact flags and load limits the scheduler set on that tick are kept.
void BM_ControlStepSwinging(benchmark::State& st) {
  poise::sim::RunOptions options;
  options.duration = 3.0;
  options.pushes = {poise::sim::ParsePush("force,dir=x,mag=30,start=0.7,dur=0.1")};
  poise::sim::Runner runner(Dodo(), poise::sim::FindPreset(Dodo(), "qp-step"), options);
  runner.Reset();
  while (!runner.Finished() &&
         !(runner.scheduler().swinging() &&
           runner.state().time > runner.scheduler().swing().lift_off + 0.1)) {
    runner.Step();
  }
  if (!runner.scheduler().swinging()) {
    st.SkipWithError("qp-step took no step");
    return;
  }
  poise::control::RobotState s = runner.state();
  const std::vector<poise::control::ContactState> scheduled = s.contacts;
  poise::control::BalanceController& c = runner.controller();
  poise::control::Command cmd = c.MakeCommand();
  for (auto _ : st) {
    Dodo().ExtractState(runner.mutable_data(), &s);
    for (size_t i = 0; i < s.contacts.size(); ++i) {
      s.contacts[i].active = scheduled[i].active;
      s.contacts[i].max_normal_force = scheduled[i].max_normal_force;
    }
    c.Compute(s, &cmd);
    benchmark::DoNotOptimize(cmd.ctrl.data());
  }
}
BENCHMARK(BM_ControlStepSwinging);

// The library facade's tick (poise::Controller::Compute: the state read into its own
// MuJoCo data, kinematics and dynamics, the contact schedule, the controller) on a state of
// Dodo settled for a second, the time advancing by a timestep each call: next to
// BM_ControlStep/dodo, the same controller inside `poise run` (whose kinematics the physics
// step has done).
void BM_FacadeCompute(benchmark::State& st) {
  poise::sim::Runner runner = SettledRunner("qp");
  const mjModel* m = Dodo().model();
  const mjData* d = runner.data();
  const poise::Robot robot(std::string(POISE_SOURCE_DIR) + "/models/dodo/dodo.yaml");
  poise::Controller c(robot);
  const Eigen::Map<const Eigen::VectorXd> q(d->qpos, m->nq), v(d->qvel, m->nv);
  Eigen::VectorXd tau(robot.nu());
  double t = 0;
  // through the settle phase into balance, on the settled state
  while (t < 1.0) {
    c.Compute(t, q, v, tau);
    t += robot.timestep();
  }
  for (auto _ : st) {
    c.Compute(t, q, v, tau);
    t += robot.timestep();
    benchmark::DoNotOptimize(tau.data());
  }
  if (!c.balancing()) st.SkipWithError("the facade's controller is not balancing");
}
BENCHMARK(BM_FacadeCompute);

// The facade's tick on poise's own Simulation (Controller::Compute(sim, tau): the state read
// where the simulation's step left it, with the kinematics that step made), Dodo balancing
// after a second of settling and balance; each iteration steps the simulation untimed, then
// times the Compute alone: next to BM_ControlStep/dodo.
void BM_FacadeComputeOnSimulation(benchmark::State& st) {
  const poise::Robot robot(std::string(POISE_SOURCE_DIR) + "/models/dodo/dodo.yaml");
  poise::Controller c(robot);
  poise::Simulation sim(robot);
  Eigen::VectorXd tau(robot.nu());
  while (sim.time() < 1.0) {
    c.Compute(sim, tau);
    sim.Step(tau);
  }
  for (auto _ : st) {
    const auto start = std::chrono::steady_clock::now();
    c.Compute(sim, tau);
    const auto stop = std::chrono::steady_clock::now();
    st.SetIterationTime(std::chrono::duration<double>(stop - start).count());
    sim.Step(tau);
  }
  if (!c.balancing() || sim.diverged()) st.SkipWithError("Dodo is not balancing");
}
BENCHMARK(BM_FacadeComputeOnSimulation)->UseManualTime();

// What of the facade's tick the physics step does for the controller inside `poise run`:
// the stages the state is read from (kinematics, COM, tendons, mass matrix, the velocity
// stage), on a copy of the same settled state.
void BM_FacadeKinematics(benchmark::State& st) {
  poise::sim::Runner runner = SettledRunner("qp");
  const mjModel* m = Dodo().model();
  mjData* d = mj_copyData(nullptr, m, runner.data());
  for (auto _ : st) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_tendon(m, d);
    mj_crb(m, d);
    mj_fwdVelocity(m, d);
    benchmark::DoNotOptimize(d->qfrc_bias);
  }
  mj_deleteData(d);
}
BENCHMARK(BM_FacadeKinematics);

// One physics step of the robot standing (the controller's last torques held fixed; the
// state is restored every 100 steps so the robot never drifts far from stance).
void BM_MjStep(benchmark::State& st, const poise::mujoco::Robot* robot) {
  poise::sim::Runner runner = SettledRunner(*robot);
  const mjModel* m = robot->model();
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

// Dodo, then each shared robot whose config is in models/ and whose model is present.
std::vector<std::pair<std::string, const poise::mujoco::Robot*>> Robots() {
  static std::vector<std::unique_ptr<poise::mujoco::Robot>> owned;
  std::vector<std::pair<std::string, const poise::mujoco::Robot*>> robots = {{"dodo", &Dodo()}};
  const char* env = std::getenv("POISE_SHARED");
  const std::string shared =
      env && *env ? std::string(env) : std::string(POISE_SOURCE_DIR) + "/../shared";
  for (const char* name : {"booster_t1", "berkeley_humanoid", "unitree_g1", "robotis_op3",
                           "pal_talos", "apptronik_apollo"}) {
    if (!std::filesystem::exists(shared + "/robots/" + name)) continue;
    owned.push_back(std::make_unique<poise::mujoco::Robot>(poise::config::LoadRobotConfig(
        std::string(POISE_SOURCE_DIR) + "/models/" + name + "/" + name + ".yaml")));
    robots.emplace_back(name, owned.back().get());
  }
  return robots;
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [name, robot] : Robots()) {
    benchmark::RegisterBenchmark(("BM_ControlStep/" + name).c_str(), BM_ControlStep, robot);
    benchmark::RegisterBenchmark(("BM_MjStep/" + name).c_str(), BM_MjStep, robot);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
