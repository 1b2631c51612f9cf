#pragma once
// A hand-built, MuJoCo-free biped for the control tests: nv = 18 (free base + 12 joints),
// nu = 12 with actuator k driving velocity 6 + k, two feet at +-0.1 m in y under a COM
// 0.4 m up, Jacobians, inertia and bias forces drawn from a seeded generator.
//
// The two feet deliberately differ (friction, sole size), so that a contact mixed up with
// the other one shows in the tests.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ostream>
#include <random>
#include <string>

#include "poise/control/preset.h"
#include "poise/control/robot_state.h"
#include "poise/math/contact_map.h"
#include "poise/math/types.h"

namespace poise::control {
// Lets GoogleTest print a preset parameter by its name.
inline void PrintTo(const Preset& preset, std::ostream* os) { *os << preset.name; }
}  // namespace poise::control

namespace poise::testing {

// A GoogleTest-safe name for a preset ("report-qp" -> "report_qp").
inline std::string TestName(const control::Preset& preset) {
  std::string name = preset.name;
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

inline constexpr int kBipedNv = 18;
inline constexpr int kBipedNu = 12;
inline constexpr double kBipedMass = 30.0;      // kg
inline constexpr double kBipedComHeight = 0.4;  // m above the soles
inline constexpr double kBipedFootY = 0.1;      // m, left +y, right -y

inline Eigen::MatrixXd RandomMatrix(std::mt19937& rng, int rows, int cols, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) M(i, j) = u(rng);
  }
  return M;
}

inline control::RobotInfo MakeBipedInfo() {
  control::RobotInfo info;
  info.mass = kBipedMass;
  info.gravity = 9.80665;  // not the 9.81 default, so a hard-coded g shows
  info.nv = kBipedNv;
  info.nu = kBipedNu;
  info.gear.resize(kBipedNu);
  info.ctrl_min.resize(kBipedNu);
  info.ctrl_max.resize(kBipedNu);
  info.q_home.resize(kBipedNu);
  for (int k = 0; k < kBipedNu; ++k) {
    info.actuator_names.push_back("joint" + std::to_string(k));
    info.actuated_dof.push_back(6 + k);
    info.gear(k) = 1.0 + 0.5 * (k % 3);    // 1, 1.5, 2, ...
    info.ctrl_max(k) = 40.0 + 5.0 * k;     // ctrl units
    info.ctrl_min(k) = -(30.0 + 3.0 * k);  // asymmetric on purpose
    info.q_home(k) = 0.1 * (k % 4) - 0.15;
  }
  control::ContactInfo left;
  left.name = "left";
  left.sole.mu = 1.0;
  left.sole.half_length = 0.10;
  left.sole.half_width = 0.05;
  control::ContactInfo right;
  right.name = "right";
  right.sole.mu = 0.7;
  right.sole.half_length = 0.08;
  right.sole.half_width = 0.04;
  info.contacts = {left, right};
  return info;
}

// Standing still at home: COM above the midpoint of the soles, flat feet, random Jacobians.
inline control::RobotState MakeBipedState(const control::RobotInfo& info, std::mt19937& rng) {
  control::RobotState state;
  state.Resize(info);
  state.time = 1.0;
  state.p_WCom = Eigen::Vector3d(0.0, 0.0, kBipedComHeight);
  state.J_WCom = RandomMatrix(rng, 3, info.nv, 0.5);
  state.q_joint = info.q_home;
  state.contacts[0].p_WC = Eigen::Vector3d(0.0, kBipedFootY, 0.0);
  state.contacts[1].p_WC = Eigen::Vector3d(0.0, -kBipedFootY, 0.0);
  for (control::ContactState& c : state.contacts) {
    c.J_WC = RandomMatrix(rng, 6, info.nv, 0.5);
  }
  // a symmetric positive definite inertia, bias forces of gravity's order
  const Eigen::MatrixXd B = RandomMatrix(rng, info.nv, info.nv, 0.3);
  state.M = B * B.transpose() + 0.5 * Eigen::MatrixXd::Identity(info.nv, info.nv);
  state.h = RandomMatrix(rng, info.nv, 1, 50.0);
  state.h(2) = kBipedMass * info.gravity;  // the base's vertical row carries the weight
  return state;
}

// G of the report's eq. 9 from the state's COM-to-contact lever arms.
inline Matrix6Xd ContactMapOf(const control::RobotState& state) {
  const int m = static_cast<int>(state.contacts.size());
  Eigen::Matrix3Xd levers(3, m);
  for (int i = 0; i < m; ++i) levers.col(i) = state.contacts[i].p_WC - state.p_WCom;
  Matrix6Xd G(6, 6 * m);
  math::FillContactMap(levers, &G);
  return G;
}

}  // namespace poise::testing
