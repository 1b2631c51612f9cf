#include "poise/sim/disturbances.h"

#include <stdexcept>

#include <Eigen/Geometry>

namespace poise::sim {

Disturbances::Disturbances(const mjModel* m, int base_body, const std::vector<Push>& pushes)
    : model_(m), base_body_(base_body) {
  for (size_t i = 0; i < pushes.size(); ++i) {
    bodies_.push_back(ResolveBody(pushes[i], "push " + std::to_string(i + 1)));
  }
  pushes_ = pushes;
  scenario_pushes_ = pushes_.size();
}

int Disturbances::ResolveBody(const Push& p, const std::string& what) const {
  ValidatePush(p, what);
  if (p.body.empty()) return -1;
  const int body = mj_name2id(model_, mjOBJ_BODY, p.body.c_str());
  if (body <= 0) throw std::invalid_argument(what + ": no body named '" + p.body + "'");
  return body;
}

void Disturbances::Reset() {
  pushes_.resize(scenario_pushes_);
  bodies_.resize(scenario_pushes_);
  perturbation_body_ = 0;
  perturbation_.setZero();
  force_W_.setZero();
  torque_W_.setZero();
}

void Disturbances::Add(const Push& push) {
  const int body = ResolveBody(push, "push " + std::to_string(pushes_.size() + 1));
  pushes_.push_back(push);
  bodies_.push_back(body);
}

void Disturbances::SetPerturbation(int body, const Eigen::Vector3d& force_W,
                                   const Eigen::Vector3d& torque_W) {
  if (body < 0 || body >= model_->nbody) {
    throw std::invalid_argument("perturbation: no body with id " + std::to_string(body));
  }
  perturbation_body_ = body;
  perturbation_ << force_W, torque_W;
}

void Disturbances::Apply(mjData* d) {
  mju_zero(d->xfrc_applied, 6 * model_->nbody);
  force_W_.setZero();
  torque_W_.setZero();
  const int base = base_body_;
  for (size_t i = 0; i < pushes_.size(); ++i) {
    const Push& p = pushes_[i];
    if (!p.ActiveAt(d->time)) continue;
    const int body = bodies_[i] >= 0 ? bodies_[i] : base;
    double* frc = d->xfrc_applied + 6 * body;
    const Eigen::Vector3d v = p.vector();
    if (p.kind == PushKind::kForce) {
      // xfrc_applied acts at the body's COM; a force at the whole-body COM adds the
      // moment (p_Com - p_BodyCom) x f about it
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      if (bodies_[i] < 0) {
        const Eigen::Vector3d p_com(d->subtree_com + 3 * base);
        const Eigen::Vector3d p_body(d->xipos + 3 * body);
        moment = (p_com - p_body).cross(v);
      }
      for (int k = 0; k < 3; ++k) {
        frc[k] += v(k);
        frc[3 + k] += moment(k);
      }
      force_W_ += v;
    } else {
      for (int k = 0; k < 3; ++k) frc[3 + k] += v(k);
      torque_W_ += v;
    }
  }
  // the perturbation, on top of the pushes
  if (perturbation_body_ > 0) {
    for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * perturbation_body_ + k] += perturbation_(k);
  }
}

}  // namespace poise::sim
