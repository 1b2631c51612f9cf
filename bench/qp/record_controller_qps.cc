// Records the QPs the default preset (`qp`) solves while a robot recovers from pushes, on
// two feet or on one, as a benchmark instance file in the format of shared/bench/qp (its
// README), each instance with its optimum certified by the KKT conditions.
//
//   poise_qp_record ROBOT_CONFIG SET_NAME (push|one-foot) OUT_FILE
//
// push: 8 sequences, one per push direction (0, 45, ..., 315 deg), each a 0.1 s force push
// at the COM of kPushShare of the ankle-strategy bound on two feet; one-foot: 8 sequences of
// the same pushes at kOneFootPushShare of the one-foot bound, standing on the first contact.
// A sequence is the kTicks successive control ticks from the push's onset: the distribution
// QP with the torque-limit rows (6 variables per loaded foot), as the controller built it.
// A tick whose QP did not solve (the controller then solves it again without the torque
// rows) is left out and counted. Every instance is solved again from scratch and kept only if
// its KKT residuals are within the tolerances below; the file's comments give the largest.
// Exit 0 when the file is written, 1 with a message otherwise.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "poise/config/robot_config.h"
#include "poise/control/distributor.h"
#include "poise/mujoco/robot.h"
#include "poise/qp/dense_qp.h"
#include "poise/qp/instance_file.h"
#include "poise/qp/kkt.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_geometry.h"

namespace {

using poise::qp::QpInstance;
using poise::qp::QpInstanceSet;

constexpr int kSequences = 8;
constexpr int kTicks = 60;
constexpr double kPushDuration = 0.1;
// pushes the robot recovers from with its ankles, far enough into the bound that the
// cones' and torques' rows become active
constexpr double kPushShare = 0.8;
constexpr double kOneFootPushShare = 0.6;
// KKT tolerances of a certified optimum, relative to the problem's scale (see Certify): two
// orders of magnitude above what a backward-stable solve reaches at these conditions, ten
// below the solver's feasibility tolerance on the rows
constexpr double kStationarityTol = 1e-11;
constexpr double kFeasibilityTol = 1e-10;
constexpr double kComplementarityTol = 1e-10;

struct Residuals {
  double stationarity = 0;
  double feasibility = 0;
  double complementarity = 0;
};

// Solves the instance cold and fills x_ref and j_ref; returns the scaled KKT residuals, or
// throws if the solver does not solve it.
Residuals Certify(QpInstance* inst) {
  const int n = static_cast<int>(inst->g.size());
  const int m = static_cast<int>(inst->d.size());
  poise::qp::DenseQpSolver solver(n, 0, m);
  Eigen::VectorXd x(n);
  const poise::qp::Result r = solver.Solve(inst->H, inst->g, inst->C, inst->d, &x);
  if (r.status != poise::qp::Status::kSolved) {
    throw std::runtime_error("instance " + std::to_string(inst->index) +
                             " does not solve from scratch: " + poise::qp::ToString(r.status));
  }
  const Eigen::MatrixXd A(0, n);
  const Eigen::VectorXd b(0);
  const Eigen::VectorXd lambda(0);
  const Eigen::VectorXd mu = solver.ineq_multipliers();
  const poise::qp::KktResiduals kkt =
      poise::qp::ComputeKkt(inst->H, inst->g, A, b, inst->C, inst->d, x, lambda, mu);
  // scales: the size of the terms that cancel in H x + g - C' mu, and of the rows' terms
  const double x_inf = x.lpNorm<Eigen::Infinity>();
  const double grad_scale = 1.0 + inst->g.lpNorm<Eigen::Infinity>() +
                            inst->H.cwiseAbs().maxCoeff() * x_inf +
                            (m > 0 ? inst->C.cwiseAbs().maxCoeff() * mu.lpNorm<Eigen::Infinity>() : 0);
  const double row_scale = 1.0 + (m > 0 ? inst->d.lpNorm<Eigen::Infinity>() +
                                              inst->C.cwiseAbs().maxCoeff() * x_inf
                                        : 0.0);
  Residuals res;
  res.stationarity = kkt.stationarity / grad_scale;
  res.feasibility = std::max(kkt.primal_ineq, kkt.dual) / row_scale;
  res.complementarity = kkt.complementarity / (row_scale * (1.0 + mu.lpNorm<Eigen::Infinity>()));
  inst->x_ref = x;
  inst->j_ref = 0.5 * x.dot(inst->H * x) + inst->g.dot(x);
  return res;
}

int Run(const std::string& config_path, const std::string& name, const std::string& mode,
        const std::string& out_path) {
  if (mode != "push" && mode != "one-foot") {
    throw std::invalid_argument("mode must be push or one-foot, not '" + mode + "'");
  }
  const poise::mujoco::Robot robot(poise::config::LoadRobotConfig(config_path));
  const std::string robot_name = std::filesystem::path(config_path).stem().string();
  const poise::control::Preset preset = poise::sim::FindPreset(robot, "qp");
  const bool one_foot = mode == "one-foot";
  const int contacts = one_foot ? 1 : 2;
  if (static_cast<int>(robot.info().contacts.size()) != 2) {
    throw std::invalid_argument(config_path + ": the recorder expects a biped (two feet)");
  }

  poise::sim::OneFootStance stance;
  if (one_foot) {
    stance.foot = robot.info().contacts[0].name;
    stance.start = robot.config().settle.duration + 0.5;
    stance.hold = 60.0;
    stance.return_to_double = false;
  }
  const double push_start = one_foot ? stance.HoldStart() + 1.0 : 2.0;
  const poise::sim::SettledStance settled =
      poise::sim::MeasureSettledStance(robot, preset, 0.5, stance);
  const double share = one_foot ? kOneFootPushShare : kPushShare;

  QpInstanceSet set;
  set.name = name;
  set.n = 6 * contacts;
  set.m = -1;
  int unsolved = 0;
  Residuals worst;
  double worst_warm_gap = 0;
  for (int seq = 0; seq < kSequences; ++seq) {
    const double angle = 2.0 * M_PI * seq / kSequences;
    poise::sim::Push push;
    push.direction = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    push.magnitude = share * settled.ForceBound(push.direction, kPushDuration);
    push.start = push_start;
    push.duration = kPushDuration;
    poise::sim::RunOptions options;
    options.duration = push_start + 1.0;
    options.pushes = {push};
    options.one_foot = stance;
    poise::sim::Runner runner(robot, preset, options);

    int step = 0;
    bool first_of_tick = false;
    std::vector<QpInstance> recorded;
    runner.controller().SetQpObserver([&](const poise::control::QpRecord& r) {
      if (!first_of_tick) return;  // the fallback without torque rows: not an instance
      first_of_tick = false;
      if (r.contacts != contacts || !r.torque_rows) return;
      if (r.status != poise::qp::Status::kSolved) {
        ++unsolved;
        return;
      }
      QpInstance inst;
      inst.seq = seq;
      inst.step = step;
      inst.mu = r.mu;
      inst.H = r.H;
      inst.g = r.g;
      inst.C = r.C;
      inst.d = r.d;
      inst.x_ref = r.x;  // the controller's warm-started answer, replaced by Certify's
      recorded.push_back(std::move(inst));
    });
    const double dt = robot.info().timestep;
    while (!runner.Finished() && step < kTicks) {
      const double t = runner.data()->time;
      const bool record = t + 0.5 * dt >= push_start;
      first_of_tick = record;
      runner.Step();
      if (record) ++step;
    }
    if (step < kTicks) {
      throw std::runtime_error(config_path + ": the run ended before " + std::to_string(kTicks) +
                               " ticks of push " + std::to_string(seq));
    }
    for (QpInstance& inst : recorded) {
      if (set.m < 0) set.m = static_cast<int>(inst.d.size());
      inst.index = static_cast<int>(set.instances.size());
      const Eigen::VectorXd warm = inst.x_ref;
      const Residuals r = Certify(&inst);
      worst.stationarity = std::max(worst.stationarity, r.stationarity);
      worst.feasibility = std::max(worst.feasibility, r.feasibility);
      worst.complementarity = std::max(worst.complementarity, r.complementarity);
      worst_warm_gap = std::max(worst_warm_gap, (warm - inst.x_ref).lpNorm<Eigen::Infinity>() /
                                                    (1.0 + inst.x_ref.lpNorm<Eigen::Infinity>()));
      if (r.stationarity > kStationarityTol || r.feasibility > kFeasibilityTol ||
          r.complementarity > kComplementarityTol) {
        throw std::runtime_error("instance " + std::to_string(inst.index) +
                                 " is not certified: KKT residuals " +
                                 std::to_string(r.stationarity) + ", " +
                                 std::to_string(r.feasibility) + ", " +
                                 std::to_string(r.complementarity));
      }
      set.instances.push_back(std::move(inst));
    }
  }
  if (set.instances.empty()) throw std::runtime_error("no QP was recorded");

  char line[256];
  std::vector<std::string> comments;
  comments.push_back("the distribution QP of poise's qp preset (cone, load and torque-limit rows, "
                     "accelerations' cost): minimize 0.5 x'Hx + g'x subject to C x >= d");
  std::snprintf(line, sizeof line,
                "%s, %s: %d pushes of 0.1 s at %.0f%% of the %s ankle bound, %d ticks each "
                "from onset; %d ticks left out (their QP did not solve)",
                robot_name.c_str(), mode.c_str(), kSequences, 100 * share,
                one_foot ? "one-foot" : "two-foot", kTicks, unsolved);
  comments.emplace_back(line);
  std::snprintf(line, sizeof line,
                "xref: solved from scratch, KKT residuals at most %.1e (stationarity), %.1e "
                "(feasibility), %.1e (complementarity), relative; warm answers within %.1e",
                worst.stationarity, worst.feasibility, worst.complementarity, worst_warm_gap);
  comments.emplace_back(line);
  poise::qp::WriteQpInstanceFile(out_path, set, comments,
                                 "robot " + robot_name + " scenario " + mode);
  std::printf("%s: %zu instances (n %d, m %d), %d ticks left out; max KKT residuals %.1e %.1e "
              "%.1e\n",
              out_path.c_str(), set.instances.size(), set.n, set.m, unsolved, worst.stationarity,
              worst.feasibility, worst.complementarity);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s ROBOT_CONFIG SET_NAME (push|one-foot) OUT_FILE\n", argv[0]);
    return 2;
  }
  try {
    return Run(argv[1], argv[2], argv[3], argv[4]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poise_qp_record: %s\n", e.what());
    return 1;
  }
}
