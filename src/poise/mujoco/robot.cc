#include "poise/mujoco/robot.h"

#include <cmath>
#include <limits>

namespace poise::mujoco {

namespace {

[[noreturn]] void Fail(const RobotConfig& c, const std::string& key, const std::string& what) {
  throw ConfigError(c.config_path + ": " + key + ": " + what);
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

Robot::Robot(RobotConfig config) : config_(std::move(config)) {
  model_ = LoadModel(config_.model_path);
  const mjModel* m = model_.get();

  // floating base: a body with a free joint
  base_body_ = mj_name2id(m, mjOBJ_BODY, config_.base_body.c_str());
  if (base_body_ < 0) Fail(config_, "base", "no body named '" + config_.base_body + "' in the model");
  const int jnt = m->body_jntadr[base_body_];
  if (m->body_jntnum[base_body_] < 1 || m->jnt_type[jnt] != mjJNT_FREE) {
    Fail(config_, "base", "body '" + config_.base_body + "' has no free joint");
  }
  if (m->jnt_qposadr[jnt] != 0 || m->jnt_dofadr[jnt] != 0) {
    Fail(config_, "base", "the free joint of '" + config_.base_body + "' must be the model's first joint");
  }

  key_ = mj_name2id(m, mjOBJ_KEY, config_.keyframe.c_str());
  if (key_ < 0) Fail(config_, "keyframe", "no keyframe named '" + config_.keyframe + "' in the model");

  // gravity must point down the world z axis
  const Eigen::Vector3d g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  if (g.norm() <= 0 || std::abs(g.x()) + std::abs(g.y()) > 1e-9 * g.norm() || g.z() >= 0) {
    throw ConfigError(config_.model_path + ": gravity must point along -z");
  }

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
  const mjtNum* key_qpos = m->key_qpos + key_ * m->nq;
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

  // contacts: sites on feet with collision geometry
  foot_of_body_.assign(m->nbody, -1);
  for (size_t i = 0; i < config_.contacts.size(); ++i) {
    const ContactConfig& cc = config_.contacts[i];
    const std::string key = "contacts[" + std::to_string(i) + "].site";
    const int site = mj_name2id(m, mjOBJ_SITE, cc.site.c_str());
    if (site < 0) Fail(config_, key, "no site named '" + cc.site + "' in the model");
    const int foot = m->site_bodyid[site];
    if (!InSubtree(m, foot, base_body_) || foot == base_body_) {
      Fail(config_, key, "site '" + cc.site + "' is not on a limb of base '" + config_.base_body + "'");
    }
    double mu = 0;
    for (int gid = 0; gid < m->ngeom; ++gid) {
      if (!InSubtree(m, m->geom_bodyid[gid], foot)) continue;
      if (m->geom_contype[gid] == 0 && m->geom_conaffinity[gid] == 0) continue;
      mu = std::max(mu, m->geom_friction[3 * gid]);
    }
    if (mu <= 0) {
      Fail(config_, key, "site '" + cc.site + "' is on body '" + Name(m, mjOBJ_BODY, foot) +
                             "', which has no collision geometry with friction");
    }
    for (int b = 0; b < m->nbody; ++b) {
      if (!InSubtree(m, b, foot)) continue;
      if (foot_of_body_[b] >= 0) {
        Fail(config_, key, "feet of contacts '" + config_.contacts[foot_of_body_[b]].name +
                               "' and '" + cc.name + "' overlap");
      }
      foot_of_body_[b] = static_cast<int>(i);
    }
    contact_sites_.push_back(site);
    foot_bodies_.push_back(foot);
    control::ContactInfo ci;
    ci.name = cc.name;
    ci.sole.mu = mu;
    ci.sole.half_length = 0.5 * cc.length;
    ci.sole.half_width = 0.5 * cc.width;
    info_.contacts.push_back(ci);
  }

  info_.mass = m->body_subtreemass[base_body_];
  info_.gravity = g.norm();
}

void Robot::ResetToKeyframe(mjData* d, const mjModel* m) const {
  if (m == nullptr) m = model_.get();
  mj_resetDataKeyframe(m, d, key_);
  mj_forward(m, d);
}

void Robot::ExtractState(mjData* d, control::RobotState* s) const {
  const mjModel* m = model_.get();
  const int nv = m->nv;
  s->time = d->time;
  // whole-body COM and its Jacobian (the base's subtree is the whole robot)
  s->p_WCom = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * base_body_);
  mj_jacSubtreeCom(m, d, s->J_WCom.data(), base_body_);
  const Eigen::Map<const Eigen::VectorXd> qvel(d->qvel, nv);
  s->v = qvel;
  s->v_WCom.noalias() = s->J_WCom * qvel;
  // dynamics: qM from mj_fwdPosition, bias and passive forces from mj_fwdVelocity
  mj_fullM(m, s->M.data(), d->qM);
  for (int i = 0; i < nv; ++i) s->h(i) = d->qfrc_bias[i] - d->qfrc_passive[i];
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
    c.p_WC = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
    c.R_WC = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    mj_jacSite(m, d, c.J_WC.data(), c.J_WC.data() + 3 * nv, site);
  }
}

void Robot::ApplyControls(const control::Command& cmd, mjData* d) const {
  ApplyControls(cmd.ctrl, d);
}

void Robot::ApplyControls(const Eigen::VectorXd& ctrl, mjData* d) const {
  for (int a = 0; a < model_->nu; ++a) d->ctrl[a] = 0;
  for (int k = 0; k < info_.nu; ++k) d->ctrl[actuator_ids_[k]] = ctrl(k);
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
    const Eigen::Vector3d o = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * contact_sites_[foot]);
    wrenches->segment<3>(6 * foot) += f;
    wrenches->segment<3>(6 * foot + 3) += (p - o).cross(f) + tq;
    if (contact_points) ++(*contact_points)(foot);
  }
}

}  // namespace poise::mujoco
