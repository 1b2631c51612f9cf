#include "poise/sim/sensor_model.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>

namespace poise::sim {

namespace {

Faults Validated(const Faults& faults) {
  ValidateFaults(faults);
  return faults;
}

}  // namespace

ControlDelay::ControlDelay(int ticks, int nu) {
  if (ticks < 0) throw std::invalid_argument("control delay: ticks must be >= 0");
  if (nu < 0) throw std::invalid_argument("control delay: nu must be >= 0");
  line_.assign(ticks + 1, Eigen::VectorXd::Zero(nu));
}

void ControlDelay::Reset() {
  next_ = 0;
  filled_ = 0;
}

const Eigen::VectorXd& ControlDelay::Push(const Eigen::VectorXd& newest) {
  const int n = static_cast<int>(line_.size());
  line_[next_] = newest;
  const int held = next_;
  next_ = (next_ + 1) % n;
  filled_ = std::min(filled_ + 1, n);
  // the oldest control held: `ticks` ticks old once the line is full
  return line_[(held - (filled_ - 1) + n) % n];
}

SensorModel::SensorModel(const mujoco::Robot& robot, const Faults& faults)
    : robot_(robot),
      faults_(Validated(faults)),
      delay_(faults.control_delay, robot.info().nu) {
  const mjModel* m = robot_.model();
  if (faults_.ChangesEstimate()) estimate_ = mujoco::MakeData(m);
  // where each actuated joint and the base orientation live in qpos and qvel
  joint_qpos_.reserve(robot_.info().nu);
  joint_dof_.reserve(robot_.info().nu);
  for (int k = 0; k < robot_.info().nu; ++k) {
    const int j = m->actuator_trnid[2 * robot_.actuator_ids()[k]];
    joint_qpos_.push_back(m->jnt_qposadr[j]);
    joint_dof_.push_back(m->jnt_dofadr[j]);
  }
  base_quat_ = m->jnt_qposadr[m->body_jntadr[robot_.base_body()]] + 3;
  Reset();
}

void SensorModel::Reset() {
  rng_.seed(faults_.seed);
  delay_.Reset();
}

mjData* SensorModel::Sense(mjData* truth) {
  if (!estimate_) return truth;
  const mjModel* m = robot_.model();
  mjData* e = estimate_.get();
  // the true state, on the controller's model
  e->time = truth->time;
  mju_copy(e->qpos, truth->qpos, m->nq);
  mju_copy(e->qvel, truth->qvel, m->nv);
  AddNoise();
  // kinematics and dynamics of the controller's model at the sensed state
  mj_fwdPosition(m, e);
  mj_fwdVelocity(m, e);
  return e;
}

void SensorModel::AddNoise() {
  mjData* e = estimate_.get();
  const Faults& f = faults_;
  // a fresh distribution every tick: no draw cached from the last one
  std::normal_distribution<double> normal(0.0, 1.0);
  // each actuated joint: position, then velocity
  for (size_t k = 0; k < joint_qpos_.size(); ++k) {
    if (f.joint_position_noise > 0) {
      e->qpos[joint_qpos_[k]] += f.joint_position_noise * normal(rng_);
    }
    if (f.joint_velocity_noise > 0) {
      e->qvel[joint_dof_[k]] += f.joint_velocity_noise * normal(rng_);
    }
  }
  // the base: q_WB <- exp(n) q_WB with n ~ N(0, base_orientation_noise^2 I) in W
  if (f.base_orientation_noise > 0) {
    const int a = base_quat_;
    Eigen::Vector3d n;
    for (int k = 0; k < 3; ++k) n(k) = f.base_orientation_noise * normal(rng_);
    Eigen::Quaterniond q(e->qpos[a], e->qpos[a + 1], e->qpos[a + 2], e->qpos[a + 3]);
    if (n.norm() > 0) q = Eigen::Quaterniond(Eigen::AngleAxisd(n.norm(), n.normalized())) * q;
    e->qpos[a] = q.w();
    e->qpos[a + 1] = q.x();
    e->qpos[a + 2] = q.y();
    e->qpos[a + 3] = q.z();
  }
}

}  // namespace poise::sim
