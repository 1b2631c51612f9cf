// The model faults: a copy of the robot's model with other masses, a payload, another
// friction, a tilted floor or weaker motors, and the robot placed on that floor.

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "poise/sim/faults.h"

namespace poise::sim {

namespace {

// The point between the contact frames at the keyframe (where the feet touch the floor).
Eigen::Vector3d FeetCentre(const mujoco::Robot& robot, const mjData* d) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < robot.contact_sites().size(); ++i) {
    c += robot.ContactPosition(d, static_cast<int>(i));
  }
  return c / static_cast<double>(robot.contact_sites().size());
}

Eigen::Matrix3d TiltRotation(double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
}

// Adds a point mass at p (body frame) to body b, keeping its inertia exact: the combined
// inertia about the new COM, diagonalised again into body_inertia and body_iquat.
void AddPointMass(mjModel* m, int b, double mass, const Eigen::Vector3d& p) {
  const double M = m->body_mass[b];
  const Eigen::Vector3d c(m->body_ipos + 3 * b);
  const Eigen::Quaterniond iq(m->body_iquat[4 * b], m->body_iquat[4 * b + 1],
                              m->body_iquat[4 * b + 2], m->body_iquat[4 * b + 3]);
  const Eigen::Matrix3d R = iq.normalized().toRotationMatrix();
  const Eigen::Vector3d diag(m->body_inertia + 3 * b);
  const double total = M + mass;
  const Eigen::Vector3d c_new = (M * c + mass * p) / total;
  const auto shift = [](double k, const Eigen::Vector3d& r) {
    return k * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  const Eigen::Matrix3d I = R * diag.asDiagonal() * R.transpose() + shift(M, c - c_new) +
                            shift(mass, p - c_new);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const Eigen::Quaterniond q(axes);
  m->body_mass[b] = total;
  for (int k = 0; k < 3; ++k) {
    m->body_ipos[3 * b + k] = c_new(k);
    m->body_inertia[3 * b + k] = eig.eigenvalues()(k);
  }
  m->body_iquat[4 * b] = q.w();
  m->body_iquat[4 * b + 1] = q.x();
  m->body_iquat[4 * b + 2] = q.y();
  m->body_iquat[4 * b + 3] = q.z();
}

}  // namespace

mujoco::ModelPtr MakeFaultyModel(const mujoco::Robot& robot, const Faults& f) {
  ValidateFaults(f);
  mujoco::ModelPtr model(mj_copyModel(nullptr, robot.model()));
  if (!model) throw std::runtime_error("MuJoCo could not copy the model");
  mjModel* m = model.get();
  for (int b = 1; b < m->nbody; ++b) {
    m->body_mass[b] *= f.mass_scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= f.mass_scale;
  }
  if (f.payload_mass > 0) {
    const int base = robot.base_body();
    const Eigen::Vector3d p = Eigen::Vector3d(m->body_ipos + 3 * base) + f.payload_offset;
    AddPointMass(m, base, f.payload_mass, p);
  }
  if (f.floor_friction > 0) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) {
        m->geom_friction[3 * g] = f.floor_friction;
      }
    }
  }
  for (int a = 0; a < m->nu; ++a) {
    for (int k = 0; k < 2; ++k) {
      m->actuator_ctrlrange[2 * a + k] *= f.torque_scale;
      m->actuator_forcerange[2 * a + k] *= f.torque_scale;
    }
  }
  mujoco::DataPtr d = mujoco::MakeData(m);
  mj_setConst(m, d.get());
  if (f.floor_tilt_deg != 0) {
    robot.ResetToKeyframe(d.get(), m);
    const Eigen::Vector3d c = FeetCentre(robot, d.get());
    const Eigen::Quaterniond q(TiltRotation(f.floor_tilt_deg));
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_PLANE) continue;
      for (int k = 0; k < 3; ++k) m->geom_pos[3 * g + k] = c(k);
      m->geom_quat[4 * g] = q.w();
      m->geom_quat[4 * g + 1] = q.x();
      m->geom_quat[4 * g + 2] = q.y();
      m->geom_quat[4 * g + 3] = q.z();
    }
  }
  return model;
}

void PlaceOnFloor(const mujoco::Robot& robot, const Faults& f, const mjModel* m, mjData* d) {
  if (f.floor_tilt_deg == 0) return;
  const Eigen::Vector3d c = FeetCentre(robot, d);
  const Eigen::Matrix3d R = TiltRotation(f.floor_tilt_deg);
  const int j = m->body_jntadr[robot.base_body()];
  const int a = m->jnt_qposadr[j];
  Eigen::Map<Eigen::Vector3d> p(d->qpos + a);
  p = c + R * (p - c);
  Eigen::Quaterniond q(d->qpos[a + 3], d->qpos[a + 4], d->qpos[a + 5], d->qpos[a + 6]);
  q = (Eigen::Quaterniond(R) * q).normalized();
  d->qpos[a + 3] = q.w();
  d->qpos[a + 4] = q.x();
  d->qpos[a + 5] = q.y();
  d->qpos[a + 6] = q.z();
  mj_forward(m, d);
}

}  // namespace poise::sim
