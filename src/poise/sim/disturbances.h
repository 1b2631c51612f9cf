#pragma once
// The external wrenches of a run: the scenario's pushes (sim/push.h), with the bodies they
// name resolved once, and an interactive perturbation (a viewer's mouse drag), written to
// mjData::xfrc_applied every tick.
//
// Frames and units: forces (N) and torques (N m) in W. xfrc_applied acts at a body's COM;
// a force push without a body acts at the whole-body COM, so the base body gets the force
// and the moment (p_WCom - p_WBase) x f that moves it there; a torque push without a body
// acts on the base.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "poise/sim/push.h"

namespace poise::sim {

class Disturbances {
 public:
  // Validates the pushes and resolves their bodies by name in m (the robot's model, which
  // must outlive this); base_body is the robot's free base. Throws std::invalid_argument
  // naming the push ("push 2: ...") for a bad field or a body m does not have.
  Disturbances(const mjModel* m, int base_body, const std::vector<Push>& pushes);

  // Drops the pushes added by Add() and the perturbation; no force or torque applied.
  void Reset();
  // Adds a push after the others (validated as in the constructor; throws
  // std::invalid_argument naming it by its number).
  void Add(const Push& push);
  // A wrench on a body (W; force at the body's COM) added on top of the pushes until
  // changed; body 0 (the world) or a zero wrench clears it. Throws std::invalid_argument
  // for a body id out of range.
  void SetPerturbation(int body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W);

  // Replaces d->xfrc_applied (nbody x 6, of a model with m's sizes) with the pushes active
  // at d->time, the perturbation added on top; d's subtree_com and xipos must be current
  // (after mj_step1). Records the pushes' total force and torque. Does not allocate.
  void Apply(mjData* d);

  // The scenario's pushes, then the added ones.
  const std::vector<Push>& pushes() const { return pushes_; }
  // The pushes' (not the perturbation's) force and torque summed at the last Apply, W.
  const Eigen::Vector3d& force_W() const { return force_W_; }
  const Eigen::Vector3d& torque_W() const { return torque_W_; }

 private:
  // The body id the push acts on (-1 = the whole-body COM); throws naming `what`.
  int ResolveBody(const Push& push, const std::string& what) const;

  const mjModel* model_;
  int base_body_;
  std::vector<Push> pushes_;
  std::vector<int> bodies_;     // body id per push (-1 = whole-body COM)
  size_t scenario_pushes_ = 0;  // pushes given at construction (Add adds after them)
  int perturbation_body_ = 0;   // 0: none
  Eigen::Matrix<double, 6, 1> perturbation_ = Eigen::Matrix<double, 6, 1>::Zero();  // f, tau
  Eigen::Vector3d force_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_ = Eigen::Vector3d::Zero();
};

}  // namespace poise::sim
