#pragma once
// What the controller senses and when its commands act, under the run's faults
// (sim/faults.h): Gaussian noise on the actuated joints and the base orientation, read on
// the robot's own (nominal) model, and a delay line between a command and the tick it is
// applied.

#include <random>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/faults.h"

namespace poise::sim {

// A delay of a fixed number of ticks between the newest control vector (nu, the actuators'
// ctrl units) and the one applied. Until the line has filled, the oldest held (the first
// one) is applied. Sized at construction; Push() does not allocate.
class ControlDelay {
 public:
  // ticks >= 0 (0: the newest control is applied), nu >= 0; throws std::invalid_argument.
  ControlDelay(int ticks, int nu);

  // Empties the line.
  void Reset();
  // Holds the newest control and returns the one applied this tick: the newest when ticks
  // is 0, the one of `ticks` ticks ago once the line is full, the first one before. The
  // reference is valid until the next call.
  const Eigen::VectorXd& Push(const Eigen::VectorXd& newest);

  int ticks() const { return static_cast<int>(line_.size()) - 1; }

 private:
  std::vector<Eigen::VectorXd> line_;  // (ticks + 1) x (nu), a ring
  int next_ = 0;                       // where the next control goes
  int filled_ = 0;                     // controls held, up to ticks + 1
};

// The controller's sensors: with faults that change what it sees (Faults::ChangesEstimate),
// it reads the true state on its own model with noise added, in an mjData of the robot's
// model; otherwise it reads the simulation's data directly. And the control delay.
//
// Noise, per tick and drawn in this order from an std::mt19937 seeded by faults.seed:
// for each actuated joint (the config's order), its position (rad) then its velocity
// (rad/s) when their standard deviations are > 0; then a rotation vector (rad, W) that
// turns the base orientation, q_WB <- exp(n) q_WB, when base_orientation_noise > 0.
class SensorModel {
 public:
  // Validates the faults (throws std::invalid_argument naming the field). The robot must
  // outlive the sensor model.
  SensorModel(const mujoco::Robot& robot, const Faults& faults);

  // Reseeds the noise and empties the delay line.
  void Reset();

  // The data the controller reads this tick, from the true data of the simulation (its
  // position and velocity stages current, as after mj_step1): `truth` itself when no
  // estimate is needed, else the estimate filled from it (time, qpos and qvel copied,
  // noise added, kinematics and velocities of the robot's model computed). Not const
  // because MuJoCo's Jacobians use the data's stack. Does not allocate.
  mjData* Sense(mjData* truth);

  // The control (nu) applied this tick given the newest command's: the delay line's.
  const Eigen::VectorXd& Actuate(const Eigen::VectorXd& newest_ctrl) {
    return delay_.ticks() > 0 ? delay_.Push(newest_ctrl) : newest_ctrl;
  }

  bool needs_estimate() const { return estimate_ != nullptr; }
  // The last estimate (on the robot's model), or null when none is needed.
  const mjData* estimate() const { return estimate_.get(); }
  const Faults& faults() const { return faults_; }

 private:
  // Adds the noise of this tick to the estimate's qpos and qvel.
  void AddNoise();

  const mujoco::Robot& robot_;
  Faults faults_;
  mujoco::DataPtr estimate_;     // on robot_.model(), or null
  std::vector<int> joint_qpos_;  // (nu) qpos address of each actuated joint
  std::vector<int> joint_dof_;   // (nu) dof address of each actuated joint
  int base_quat_ = 0;            // qpos address of the base orientation (w, x, y, z)
  std::mt19937 rng_;
  ControlDelay delay_;
};

}  // namespace poise::sim
