#include "poise/mujoco/robot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "poise/mujoco/foot_geometry.h"
#include "poise/mujoco/leg_bend.h"

namespace poise::mujoco {

namespace {

// Sole centres of the keyframe closer than this to the floor stay where the keyframe puts
// them, m:
// within the contact solver's own penetration at rest.
constexpr double kFloorTolerance = 0.0005;

[[noreturn]] void Fail(const config::RobotConfig& c, const std::string& key, const std::string& what) {
  throw config::ConfigError(c.config_path + ": " + key + ": " + what);
}

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "#" + std::to_string(id);
}

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

}  // namespace

Robot::Robot(config::RobotConfig config) : config_(std::move(config)) {
  model_ = LoadModel(config_.model_path);
  const mjModel* m = model_.get();
  CheckModelForControl(m, config_.model_path);

  // floating base: a body with a free joint (default: the body of the model's first joint)
  if (config_.base_body.empty()) {
    if (m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE) {
      Fail(config_, "base", "not given, and the model's first joint is not a free joint");
    }
    config_.base_body = Name(m, mjOBJ_BODY, m->jnt_bodyid[0]);
  }
  base_body_ = mj_name2id(m, mjOBJ_BODY, config_.base_body.c_str());
  if (base_body_ < 0) Fail(config_, "base", "no body named '" + config_.base_body + "' in the model");
  const int jnt = m->body_jntadr[base_body_];
  if (m->body_jntnum[base_body_] < 1 || m->jnt_type[jnt] != mjJNT_FREE) {
    Fail(config_, "base", "body '" + config_.base_body + "' has no free joint");
  }
  if (m->jnt_qposadr[jnt] != 0 || m->jnt_dofadr[jnt] != 0) {
    Fail(config_, "base", "the free joint of '" + config_.base_body + "' must be the model's first joint");
  }

  // standing keyframe (default: the first key, or qpos0 set on the floor)
  if (config_.keyframe.empty()) {
    key_ = m->nkey > 0 ? 0 : -1;
  } else {
    key_ = mj_name2id(m, mjOBJ_KEY, config_.keyframe.c_str());
    if (key_ < 0) Fail(config_, "keyframe", "no keyframe named '" + config_.keyframe + "' in the model");
  }
  standing_qpos_ = key_ >= 0 ? Eigen::Map<const Eigen::VectorXd>(m->key_qpos + key_ * m->nq, m->nq)
                             : Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  DataPtr data = MakeData(m);
  if (key_ < 0) {
    mj_resetData(m, data.get());
    mj_forward(m, data.get());
    // the lowest collision point on the floor at z = 0
    standing_qpos_(2) -= LowestCollisionPoint(m, data.get());
  }
  ResetToKeyframe(data.get());


  // actuators: torque motors on hinge or slide joints
  std::vector<int> ids;
  if (config_.actuators.empty()) {
    for (int a = 0; a < m->nu; ++a) ids.push_back(a);
  } else {
    for (size_t k = 0; k < config_.actuators.size(); ++k) {
      const int a = mj_name2id(m, mjOBJ_ACTUATOR, config_.actuators[k].c_str());
      if (a < 0) {
        Fail(config_, "actuators[" + std::to_string(k) + "]",
             "no actuator named '" + config_.actuators[k] + "' in the model");
      }
      ids.push_back(a);
    }
  }
  if (ids.empty()) Fail(config_, "actuators", "the model has no actuators");
  info_.nv = m->nv;
  info_.nu = static_cast<int>(ids.size());
  info_.gear.resize(info_.nu);
  info_.ctrl_min.resize(info_.nu);
  info_.ctrl_max.resize(info_.nu);
  info_.q_home.resize(info_.nu);
  const mjtNum* key_qpos = standing_qpos_.data();
  for (int k = 0; k < info_.nu; ++k) {
    const int a = ids[k];
    const std::string name = Name(m, mjOBJ_ACTUATOR, a);
    if (m->actuator_trntype[a] != mjTRN_JOINT) {
      Fail(config_, "actuators", "actuator '" + name + "' does not drive a joint");
    }
    const int j = m->actuator_trnid[2 * a];
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      Fail(config_, "actuators", "actuator '" + name + "' drives a joint that is not a hinge or slide");
    }
    // a torque motor: ctrl * gain, no bias, no activation dynamics
    if (m->actuator_biastype[a] == mjBIAS_AFFINE && m->actuator_biasprm[a * mjNBIAS + 1] < 0) {
      Fail(config_, "actuators",
           "actuator '" + name + "' is not a torque motor but a position servo (kp = " +
               std::to_string(-m->actuator_biasprm[a * mjNBIAS + 1]) +
               "); poise drives joint torques: use a model with <motor> actuators");
    }
    if (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED ||
        m->actuator_biastype[a] != mjBIAS_NONE || m->actuator_gainprm[a * mjNGAIN] != 1.0) {
      Fail(config_, "actuators",
           "actuator '" + name + "' is not a torque motor (a position or velocity servo?); "
           "poise drives joint torques");
    }
    const double gear = m->actuator_gear[6 * a];
    if (gear == 0) Fail(config_, "actuators", "actuator '" + name + "' has zero gear");
    for (int other = 0; other < k; ++other) {
      if (info_.actuated_dof[other] == m->jnt_dofadr[j]) {
        Fail(config_, "actuators", "two actuators drive the joint of '" + name + "'");
      }
    }
    info_.actuator_names.push_back(name);
    info_.actuated_dof.push_back(m->jnt_dofadr[j]);
    info_.gear(k) = gear;
    const bool limited = m->actuator_ctrllimited[a];
    info_.ctrl_min(k) = limited ? m->actuator_ctrlrange[2 * a] : -std::numeric_limits<double>::infinity();
    info_.ctrl_max(k) = limited ? m->actuator_ctrlrange[2 * a + 1] : std::numeric_limits<double>::infinity();
    info_.q_home(k) = key_qpos[m->jnt_qposadr[j]];
  }
  actuator_ids_ = ids;

  // contacts: sites or bodies on feet with collision geometry
  foot_of_body_.assign(m->nbody, -1);
  for (size_t i = 0; i < config_.contacts.size(); ++i) {
    const config::ContactConfig& cc = config_.contacts[i];
    const bool by_site = !cc.site.empty();
    const std::string key = "contacts[" + std::to_string(i) + (by_site ? "].site" : "].body");
    int site = -1;
    int foot = -1;
    if (by_site) {
      site = mj_name2id(m, mjOBJ_SITE, cc.site.c_str());
      if (site < 0) Fail(config_, key, "no site named '" + cc.site + "' in the model");
      foot = m->site_bodyid[site];
    } else {
      foot = mj_name2id(m, mjOBJ_BODY, cc.body.c_str());
      if (foot < 0) Fail(config_, key, "no body named '" + cc.body + "' in the model");
    }
    const std::string element = by_site ? "site '" + cc.site + "'" : "body '" + cc.body + "'";
    if (!InSubtree(m, foot, base_body_) || foot == base_body_) {
      Fail(config_, key, element + " is not on a limb of base '" + config_.base_body + "'");
    }
    // the contact frame is fixed to the foot body: so must its sole's geoms be
    if (const std::string joints = JointsBelowFoot(m, foot); !joints.empty()) {
      Fail(config_, key, element + (by_site ? " is on body '" + Name(m, mjOBJ_BODY, foot) + "', which" : "") +
                             " has collision geoms below joints " + joints +
                             ", which move them against the contact frame: name the foot body "
                             "below the joints");
    }
    double mu = 0;
    for (int gid = 0; gid < m->ngeom; ++gid) {
      if (!InSubtree(m, m->geom_bodyid[gid], foot)) continue;
      if (!IsCollisionGeom(m, gid)) continue;
      mu = std::max(mu, GeomFriction(m, gid));
    }
    if (mu <= 0) {
      const std::string where =
          by_site ? element + " is on body '" + Name(m, mjOBJ_BODY, foot) + "', which"
                  : element;
      Fail(config_, key, where + " has no collision geometry with friction (every friction "
                                 "coefficient of its geoms is 0)");
    }
    for (int b = 0; b < m->nbody; ++b) {
      if (!InSubtree(m, b, foot)) continue;
      if (foot_of_body_[b] >= 0) {
        Fail(config_, key, "feet of contacts '" + config_.contacts[foot_of_body_[b]].name +
                               "' and '" + cc.name + "' overlap");
      }
      foot_of_body_[b] = static_cast<int>(i);
    }
    // the contact frame in the foot frame, and the sole: given or derived from the geoms
    double length = cc.sole ? cc.sole->x() : 0.0;
    double width = cc.sole ? cc.sole->y() : 0.0;
    if (by_site) {
      p_FC_.emplace_back(Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * site));
      const mjtNum* q = m->site_quat + 4 * site;
      R_FC_.push_back(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix());
      if (!cc.sole) {
        const Eigen::Vector3d p_WC(data->site_xpos + 3 * site);
        const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_WC(data->site_xmat + 9 * site);
        const SoleGeometry sole = SoleAroundFrame(m, data.get(), foot, p_WC, R_WC);
        length = sole.length;
        width = sole.width;
      }
    } else {
      const SoleGeometry sole = DeriveSole(m, data.get(), foot, BaseHeading(data.get(), base_body_));
      p_FC_.push_back(sole.p_FC);
      R_FC_.push_back(sole.R_FC);
      if (!cc.sole) {
        length = sole.length;
        width = sole.width;
      }
    }
    if (length <= 0 || width <= 0) {
      throw FootNotAnArea(config_.config_path + ": " + key.substr(0, key.rfind('.')) +
                          ".sole: the sole derived from the collision geoms of " + element +
                          " (" + FootCollisionGeoms(m, foot) + ") is " + std::to_string(length) +
                          " x " + std::to_string(width) +
                          " m: not an area (a point or line foot); give sole: [length, width] "
                          "with a site at the sole centre, or add a box collision geom as the "
                          "sole");
    }
    contact_sites_.push_back(site);
    foot_bodies_.push_back(foot);
    control::ContactInfo ci;
    ci.name = cc.name;
    ci.sole.mu = mu;
    ci.sole.half_length = 0.5 * length;
    ci.sole.half_width = 0.5 * width;
    info_.contacts.push_back(ci);
  }

  // the legs: the limbs that carry a foot, each body tagged with its limb: the children of
  // the feet's lowest common ancestor (the base, or a waist or pelvis body below it, as on
  // robots whose legs hang from a waist joint)
  int hub = foot_bodies_.empty() ? base_body_ : foot_bodies_.front();
  for (int foot : foot_bodies_) {
    while (hub > 0 && !InSubtree(m, foot, hub)) hub = m->body_parentid[hub];
  }
  if (hub <= 0 || !InSubtree(m, hub, base_body_)) hub = base_body_;
  leg_of_body_.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    int limb = b;
    while (limb > 0 && m->body_parentid[limb] != hub) limb = m->body_parentid[limb];
    if (limb <= 0) continue;  // not below the hub
    for (int foot : foot_bodies_) {
      if (InSubtree(m, foot, limb)) leg_of_body_[b] = limb;
    }
  }

  // a keyframe whose soles sink into the floor (or float) starts with a contact impulse:
  // stand it on the floor, with the lowest sole centre (contact frame origin) at z = 0 (for
  // a flat sole its lowest point; a tilted one rocks flat about its centre)
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < foot_bodies_.size(); ++i) {
    lowest = std::min(lowest, ContactPosition(data.get(), static_cast<int>(i)).z());
  }
  if (std::isfinite(lowest) && std::abs(lowest) > kFloorTolerance) {
    standing_qpos_(2) -= lowest;
    floor_offset_ = lowest;
    ResetToKeyframe(data.get());
  }

  // straight legs at the keyframe: bent, the base lowered, the soles kept (leg_bend.h); the
  // joint posture the controller returns to is the bent one
  {
    std::vector<BendFoot> feet;
    for (size_t i = 0; i < foot_bodies_.size(); ++i) feet.push_back({foot_bodies_[i], p_FC_[i]});
    const double length = MeasureLeg(data.get()).length;
    bend_ = BendStraightLegs(m, data.get(), base_body_, feet, length, &standing_qpos_);
    for (int k = 0; k < info_.nu; ++k) {
      info_.q_home(k) = standing_qpos_(m->jnt_qposadr[m->actuator_trnid[2 * actuator_ids_[k]]]);
    }
    ResetToKeyframe(data.get());
  }

  info_.mass = m->body_subtreemass[base_body_];
  info_.gravity = std::abs(m->opt.gravity[2]);  // along -z (CheckModelForControl)

  // the model's size, which the qp preset's default gains are derived from
  scale_ = MeasureScale(data.get());
  if (!(scale_.com_height > 0)) {
    Fail(config_, key_ >= 0 ? "keyframe" : "base",
         "the COM is not above the soles at the keyframe (height " + std::to_string(scale_.com_height) +
             " m): is the robot upside down or its feet above the base?");
  }
  // each joint's own inertia M_jj (qM's diagonal) and the period, for the per-joint caps
  // (and its dry friction, which qp feeds forward)
  info_.joint_inertia.resize(info_.nu);
  info_.joint_friction.resize(info_.nu);
  for (int k = 0; k < info_.nu; ++k) {
    info_.joint_inertia(k) = data->qM[m->dof_Madr[info_.actuated_dof[k]]];
    info_.joint_friction(k) = m->dof_frictionloss[info_.actuated_dof[k]];
  }
  info_.timestep = m->opt.timestep;
  info_.friction_softness =
      m->opt.cone == mjCONE_ELLIPTIC ? 1.0 / std::max(m->opt.impratio, 1.0) : 1.0;

  leg_ = MeasureLeg(data.get());

  std::vector<bool> foot_body(m->nbody);
  for (int b = 0; b < m->nbody; ++b) foot_body[b] = foot_of_body_[b] >= 0;
  if (!HasFloorFor(m, foot_body)) throw config::ConfigError(NoFloorMessage(config_.model_path));
}

control::LegGeometry Robot::MeasureLeg(const mjData* d) const {
  const mjModel* m = model_.get();
  control::LegGeometry shortest;
  double reach = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < foot_bodies_.size(); ++i) {
    // the joints from the foot up to the base, and the hip pitch: the one nearest the base
    // whose axis lies within 30 degrees of the world's y axis at the keyframe
    const std::vector<int> chain = LegHinges(m, base_body_, foot_bodies_[i]);  // foot first
    int pitch = -1;
    for (size_t k = 0; k < chain.size(); ++k) {
      if (std::abs(d->xaxis[3 * chain[k] + 1]) >= std::cos(M_PI / 6)) pitch = static_cast<int>(k);
    }
    if (pitch < 0) return control::LegGeometry{};
    // the straight leg's length below it: the anchors' distances down to the sole centre
    const Eigen::Vector3d sole = ContactPosition(d, static_cast<int>(i));
    const auto anchor = [&](int k) { return Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * chain[k]); };
    double length = (sole - anchor(0)).norm();
    for (int k = 0; k < pitch; ++k) length += (anchor(k + 1) - anchor(k)).norm();
    const control::LegGeometry leg{length, anchor(pitch).z() - sole.z()};
    if (control::StepReach(leg, 0.0) < reach) {
      reach = control::StepReach(leg, 0.0);
      shortest = leg;
    }
  }
  return shortest;
}

control::ModelScale Robot::MeasureScale(mjData* d) const {
  const mjModel* m = model_.get();
  control::ModelScale s;
  s.mass = m->body_subtreemass[base_body_];
  s.gravity = info_.gravity;
  s.timestep = m->opt.timestep;
  const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * base_body_);
  // COM height above the mean contact frame origin
  double ground = 0;
  for (size_t i = 0; i < p_FC_.size(); ++i) ground += ContactPosition(d, static_cast<int>(i)).z();
  ground /= static_cast<double>(std::max<size_t>(1, p_FC_.size()));
  s.com_height = com.z() - ground;
  // rotational inertia about the COM: sum of each body's inertia and its parallel-axis term
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    if (!InSubtree(m, b, base_body_)) continue;
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R(d->ximat + 9 * b);
    const Eigen::Vector3d diag(m->body_inertia + 3 * b);
    const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b) - com;
    I += R * diag.asDiagonal() * R.transpose() +
         m->body_mass[b] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  s.rotational_inertia = 0.5 * (I(0, 0) + I(1, 1));
  // leg inertia: mean M_ii of the actuated joints between the base and a foot
  Eigen::MatrixXd M(m->nv, m->nv);
  mj_fullM(m, M.data(), d->qM);
  double sum = 0;
  int n = 0;
  for (int k = 0; k < info_.nu; ++k) {
    const int dof = info_.actuated_dof[k];
    const int body = m->dof_bodyid[dof];
    bool on_leg = false;
    for (const int foot : foot_bodies_) on_leg = on_leg || InSubtree(m, foot, body);
    if (!on_leg) continue;
    sum += M(dof, dof);
    ++n;
  }
  s.leg_inertia = n > 0 ? sum / n : 0;
  return s;
}

Eigen::Vector3d Robot::ContactPosition(const mjData* d, int i) const {
  if (contact_sites_.size() > static_cast<size_t>(i) && contact_sites_[i] >= 0) {
    return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * contact_sites_[i]);
  }
  const int b = foot_bodies_[i];
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_WF(d->xmat + 9 * b);
  return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) + R_WF * p_FC_[i];
}

Eigen::Matrix3d Robot::ContactRotation(const mjData* d, int i) const {
  if (contact_sites_.size() > static_cast<size_t>(i) && contact_sites_[i] >= 0) {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * contact_sites_[i]);
  }
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_WF(d->xmat + 9 * foot_bodies_[i]);
  return R_WF * R_FC_[i];
}

void Robot::ResetToKeyframe(mjData* d, const mjModel* m) const {
  if (m == nullptr) m = model_.get();
  if (key_ >= 0) {
    mj_resetDataKeyframe(m, d, key_);
  } else {
    mj_resetData(m, d);
  }
  // the keyframe's qpos, set on the floor; a run's time starts at 0 whatever the key's is
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = standing_qpos_(i);
  d->time = 0;
  mj_forward(m, d);
}

void Robot::ExtractState(mjData* d, control::RobotState* s) const {
  const mjModel* m = model_.get();
  const int nv = m->nv;
  s->time = d->time;
  // dynamics: qM from mj_fwdPosition, bias and passive forces from mj_fwdVelocity
  mj_fullM(m, s->M.data(), d->qM);
  for (int i = 0; i < nv; ++i) s->h(i) = d->qfrc_bias[i] - d->qfrc_passive[i];
  // whole-body COM (the base's subtree is the whole robot) and its Jacobian: the base's free
  // joint comes first, its translational dofs move every body of the subtree along the
  // world axes, so their rows of M are the subtree's linear momentum per unit velocity,
  // m J_WCom, plus the joint's armature on the diagonal (one subtraction instead of
  // mj_jacSubtreeCom's Jacobian per body, a tenth of Dodo's control step)
  s->p_WCom = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * base_body_);
  const double mass = m->body_subtreemass[base_body_];
  for (int r = 0; r < 3; ++r) {
    s->J_WCom.row(r) = s->M.row(r) / mass;
    s->J_WCom(r, r) -= m->dof_armature[r] / mass;
  }
  s->v = Eigen::Map<const Eigen::VectorXd>(d->qvel, nv);
  // with the copy, not with mjData's array: Eigen's vectorized product sums in an order that
  // depends on its operands' alignment, and the same state must give the same numbers
  // wherever an mjData put it (poise::Controller reads the state into its own)
  s->v_WCom.noalias() = s->J_WCom * s->v;
  // base orientation and world angular velocity
  const mjtNum* q = d->xquat + 4 * base_body_;
  s->q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, base_body_, vel, 0);
  s->w_WB = Eigen::Vector3d(vel[0], vel[1], vel[2]);
  // actuated joints
  for (int k = 0; k < info_.nu; ++k) {
    const int j = m->actuator_trnid[2 * actuator_ids_[k]];
    s->q_joint(k) = d->qpos[m->jnt_qposadr[j]];
    s->v_joint(k) = d->qvel[m->jnt_dofadr[j]];
  }
  // contact frames and their Jacobians (rows: linear, then angular)
  for (size_t i = 0; i < contact_sites_.size(); ++i) {
    const int site = contact_sites_[i];
    control::ContactState& c = s->contacts[i];
    if (site >= 0) {
      c.p_WC = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
      c.R_WC = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
      mj_jacSite(m, d, c.J_WC.data(), c.J_WC.data() + 3 * nv, site);
    } else {
      // a derived frame: a point fixed on the foot body
      const int b = foot_bodies_[i];
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WF(d->xmat + 9 * b);
      c.p_WC.noalias() = R_WF * p_FC_[i];
      c.p_WC += Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
      c.R_WC.noalias() = R_WF * R_FC_[i];
      mj_jac(m, d, c.J_WC.data(), c.J_WC.data() + 3 * nv, c.p_WC.data(), b);
    }
  }
}

void Robot::ApplyControls(const control::Command& cmd, mjData* d) const {
  ApplyControls(cmd.ctrl, d);
}

void Robot::ApplyControls(const Eigen::VectorXd& ctrl, mjData* d) const {
  for (int a = 0; a < model_->nu; ++a) d->ctrl[a] = 0;
  for (int k = 0; k < info_.nu; ++k) d->ctrl[actuator_ids_[k]] = ctrl(k);
}

int Robot::LegContacts(const mjData* d) const {
  const mjModel* m = model_.get();
  int n = 0;
  for (int j = 0; j < d->ncon; ++j) {
    const int leg1 = leg_of_body_[m->geom_bodyid[d->contact[j].geom1]];
    const int leg2 = leg_of_body_[m->geom_bodyid[d->contact[j].geom2]];
    if (leg1 >= 0 && leg2 >= 0 && leg1 != leg2) ++n;
  }
  return n;
}

bool Robot::LegsCanCollide() const {
  const mjModel* m = model_.get();
  const auto excluded = [m](int b1, int b2) {
    for (int k = 0; k < m->nexclude; ++k) {
      const int sig = m->exclude_signature[k];
      if (sig == ((std::min(b1, b2) + 1) << 16) + std::max(b1, b2) + 1) return true;
    }
    return false;
  };
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    const int b1 = m->geom_bodyid[g1], leg1 = leg_of_body_[b1];
    if (leg1 < 0) continue;
    for (int g2 = g1 + 1; g2 < m->ngeom; ++g2) {
      const int b2 = m->geom_bodyid[g2], leg2 = leg_of_body_[b2];
      if (leg2 < 0 || leg2 == leg1) continue;
      const bool bits = (m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
                        (m->geom_contype[g2] & m->geom_conaffinity[g1]);
      if (bits && !excluded(b1, b2)) return true;
    }
  }
  for (int k = 0; k < m->npair; ++k) {
    const int leg1 = leg_of_body_[m->geom_bodyid[m->pair_geom1[k]]];
    const int leg2 = leg_of_body_[m->geom_bodyid[m->pair_geom2[k]]];
    if (leg1 >= 0 && leg2 >= 0 && leg1 != leg2) return true;
  }
  return false;
}

void Robot::MeasureContactWrenches(const mjData* d, Eigen::VectorXd* wrenches,
                                   Eigen::VectorXi* contact_points) const {
  const mjModel* m = model_.get();
  wrenches->setZero();
  if (contact_points) contact_points->setZero();
  for (int j = 0; j < d->ncon; ++j) {
    const mjContact& con = d->contact[j];
    const int foot1 = foot_of_body_[m->geom_bodyid[con.geom1]];
    const int foot2 = foot_of_body_[m->geom_bodyid[con.geom2]];
    if ((foot1 < 0) == (foot2 < 0)) continue;  // not a foot, or foot against foot
    // a foot against the robot's own body (the other leg, a hand) is no ground reaction
    const int other = m->geom_bodyid[foot1 >= 0 ? con.geom2 : con.geom1];
    if (m->body_rootid[other] == m->body_rootid[base_body_]) continue;
    // force and torque in the contact frame; the frame's rows are its axes in W, the
    // first along the normal from geom1 to geom2, and the force acts on geom2
    mjtNum local[6];
    mj_contactForce(m, d, j, local);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
    Eigen::Vector3d f = frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]);
    Eigen::Vector3d tq = frame.transpose() * Eigen::Vector3d(local[3], local[4], local[5]);
    const int foot = foot2 >= 0 ? foot2 : foot1;
    if (foot1 >= 0) {
      f = -f;
      tq = -tq;
    }
    const Eigen::Vector3d p(con.pos[0], con.pos[1], con.pos[2]);
    const Eigen::Vector3d o = ContactPosition(d, foot);
    wrenches->segment<3>(6 * foot) += f;
    wrenches->segment<3>(6 * foot + 3) += (p - o).cross(f) + tq;
    if (contact_points) ++(*contact_points)(foot);
  }
}

}  // namespace poise::mujoco
