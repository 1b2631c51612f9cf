#pragma once
// The MuJoCo adapter: a loaded model with its robot config's names resolved to ids, its
// contact frames, soles and standing keyframe, and the translation between mjData and the
// controller's RobotState / Command. The presets are resolved elsewhere
// (config/presets.h), from the model's size that scale() measures.

#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "poise/control/balance_controller.h"
#include "poise/control/model_gains.h"
#include "poise/control/robot_state.h"
#include "poise/control/stepping.h"
#include "poise/mujoco/leg_bend.h"
#include "poise/mujoco/model.h"
#include "poise/config/robot_config.h"

namespace poise::mujoco {

// A foot whose sole, derived from its collision geoms, has no area (a point or a line
// foot): poise needs a support polygon in both directions.
class FootNotAnArea : public config::ConfigError {
 public:
  using config::ConfigError::ConfigError;
};

class Robot {
 public:
  // Loads the model and resolves every name in the config against it. Throws
  // config::ConfigError naming the key and the missing or unsuitable element, or
  // std::runtime_error for a model that does not load.
  explicit Robot(config::RobotConfig config);

  const mjModel* model() const { return model_.get(); }
  const config::RobotConfig& config() const { return config_; }
  const control::RobotInfo& info() const { return info_; }
  int base_body() const { return base_body_; }
  // Site id of each contact, or -1 for a contact whose frame was derived from its foot's
  // geoms (contacts given by body).
  const std::vector<int>& contact_sites() const { return contact_sites_; }
  // Body ids of each contact's foot (the site's body, or the contact's body).
  const std::vector<int>& foot_bodies() const { return foot_bodies_; }
  // Each contact frame's pose in its foot body's frame: origin (m) and rotation.
  const std::vector<Eigen::Vector3d>& p_FootContact() const { return p_FC_; }
  const std::vector<Eigen::Matrix3d>& R_FootContact() const { return R_FC_; }
  // Contact frame i's origin and rotation in W from d's kinematics.
  Eigen::Vector3d ContactPosition(const mjData* d, int i) const;
  Eigen::Matrix3d ContactRotation(const mjData* d, int i) const;
  // The keyframe the robot stands in: its id, or -1 when the model has none and qpos0
  // set on the floor is used; and its qpos (nq).
  int keyframe() const { return key_; }
  const Eigen::VectorXd& standing_qpos() const { return standing_qpos_; }
  // How far the keyframe was lowered to stand its lowest sole centre (contact frame origin)
  // on the floor, m (0 when it was within 0.5 mm; negative when it was raised).
  double floor_offset() const { return floor_offset_; }
  // The keyframe's straight legs bent (leg_bend.h): their least lever before and after, and
  // how far the base came down (0 when they were bent enough).
  const LegBend& leg_bend() const { return bend_; }
  // The quantities the qp preset's default gains are derived from (model_gains.h), measured
  // at the standing keyframe.
  const control::ModelScale& scale() const { return scale_; }
  // The leg that reaches least (control::StepReach at the standing height), l its length
  // from the hip pitch joint (the joint nearest the base whose axis is within 30 degrees of
  // y at the keyframe) along its joints' anchors to the sole centre, h the hip's height
  // above the sole at the keyframe. Zero when a leg has no such joint.
  const control::LegGeometry& leg() const { return leg_; }
  // The longest step at the standing height, m: how far apart the two feet's sole centres
  // can be with both legs straight (the hips at their keyframe height), 2 sqrt(l^2 - h^2).
  double step_reach() const { return control::StepReach(leg_, 0.0); }
  // Index of the contact whose foot (the site's body and its subtree) holds the body, or -1.
  int FootOfBody(int body) const { return foot_of_body_[body]; }
  // Actuator id (in the model) of each controlled actuator, (nu).
  const std::vector<int>& actuator_ids() const { return actuator_ids_; }

  // Resets d to the standing keyframe and computes its kinematics, with the robot's model
  // or with m, a copy of it whose parameters (not sizes) differ.
  void ResetToKeyframe(mjData* d, const mjModel* m = nullptr) const;

  // Fills the state from d, whose position and velocity stages must be current (after
  // mj_forward or mj_step1). mjData is not const because MuJoCo's subtree COM Jacobian
  // uses its stack. Does not allocate once s is sized with s->Resize(info()).
  void ExtractState(mjData* d, control::RobotState* s) const;

  // Writes the command's controls to d->ctrl (other actuators of the model get 0).
  void ApplyControls(const control::Command& cmd, mjData* d) const;
  // The same for a control vector (nu) of the config's actuators.
  void ApplyControls(const Eigen::VectorXd& ctrl, mjData* d) const;

  // How many of d's contacts are between two legs (bodies below the base on two different
  // limbs that carry a foot): legs passing through each other, or a swing foot that clips
  // the stance leg.
  int LegContacts(const mjData* d) const;
  // Whether the model lets two legs' geoms collide at all (contype/conaffinity bits, no
  // <exclude>, or an explicit pair): if not, legs pass through each other unseen.
  bool LegsCanCollide() const;

  // The ground reactions MuJoCo's contact solver produced at each foot (its contacts with
  // anything outside the robot: a foot pressed on the other leg is not counted), as wrenches
  // (force; moment about the contact frame origin) in W, (6m). Also returns, in
  // *contact_points (m), how many contact points each foot has.
  void MeasureContactWrenches(const mjData* d, Eigen::VectorXd* wrenches,
                              Eigen::VectorXi* contact_points = nullptr) const;
  // The total ground force (W, N) of MeasureContactWrenches' stacked wrenches.
  static Eigen::Vector3d TotalForce(const Eigen::VectorXd& wrenches) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i + 6 <= wrenches.size(); i += 6) f += wrenches.segment<3>(i);
    return f;
  }

 private:
  // The model's size at the keyframe (d) for the derived gains.
  control::ModelScale MeasureScale(mjData* d) const;
  control::LegGeometry MeasureLeg(const mjData* d) const;

  config::RobotConfig config_;
  ModelPtr model_;
  control::RobotInfo info_;
  int base_body_ = -1;
  int key_ = -1;
  std::vector<int> contact_sites_;
  std::vector<int> foot_bodies_;
  std::vector<int> actuator_ids_;
  std::vector<int> foot_of_body_;  // (nbody) contact index whose foot subtree holds the body
  std::vector<int> leg_of_body_;   // (nbody) the limb (a child of the feet's common ancestor) of a leg holding it, or -1
  std::vector<Eigen::Vector3d> p_FC_;
  std::vector<Eigen::Matrix3d> R_FC_;
  Eigen::VectorXd standing_qpos_;
  double floor_offset_ = 0;
  LegBend bend_;
  control::LegGeometry leg_;
  control::ModelScale scale_;
};

}  // namespace poise::mujoco
