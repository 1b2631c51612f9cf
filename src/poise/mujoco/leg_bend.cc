#include "poise/mujoco/leg_bend.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace poise::mujoco {

namespace {

// Gauss-Newton iterations per drop, the damping of its least squares, and the sole pose error
// (m, rad) it must reach for the drop to count.
constexpr int kIterations = 40;
constexpr double kDamping = 1e-8;
constexpr double kTolerance = 1e-7;
// The drop's step, as a share of the leg's length.
constexpr double kDropStep = 0.01;
// How far (rad) a singular leg's seed bends its joint that moves most.
constexpr double kSeedBend = 0.1;

Eigen::Vector3d SolePosition(const mjData* d, const BendFoot& f) {
  const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * f.body);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * f.body);
  return p + R * f.p_BodySole;
}

Eigen::Matrix3d SoleRotation(const mjData* d, const BendFoot& f) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * f.body);
}

// The sole's Jacobian (rows: 3 linear, 3 angular; W) over the given joints' dofs.
Eigen::MatrixXd SoleJacobian(const mjModel* m, mjData* d, const BendFoot& f,
                             const std::vector<int>& joints) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
  const Eigen::Vector3d p = SolePosition(d, f);
  mj_jac(m, d, jp.data(), jr.data(), p.data(), f.body);
  Eigen::MatrixXd J(6, joints.size());
  for (size_t k = 0; k < joints.size(); ++k) {
    const int dof = m->jnt_dofadr[joints[k]];
    J.block<3, 1>(0, k) = jp.col(dof);
    J.block<3, 1>(3, k) = jr.col(dof);
  }
  return J;
}

// The singular value decomposition of the sole's Jacobian over the leg's joints, its angular
// rows x leg_length (both in m/rad), and the index of the leg's least singular value (its
// last, or the 6th of a leg with more joints).
struct LegSvd {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  int last = 0;
  double Least() const { return svd.singularValues()(last); }
};

LegSvd DecomposeLeg(const mjModel* m, mjData* d, const BendFoot& f, const std::vector<int>& joints,
                    double leg_length, bool with_v) {
  Eigen::MatrixXd J = SoleJacobian(m, d, f, joints);
  J.bottomRows<3>() *= leg_length;
  return {Eigen::JacobiSVD<Eigen::MatrixXd>(J, with_v ? Eigen::ComputeFullV : 0),
          std::min<int>(6, static_cast<int>(joints.size())) - 1};
}

void Kinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos) {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = qpos(i);
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

}  // namespace

std::vector<int> LegHinges(const mjModel* m, int base_body, int foot) {
  std::vector<int> joints;
  for (int b = foot; b > 0 && b != base_body; b = m->body_parentid[b]) {
    for (int j = m->body_jntadr[b] + m->body_jntnum[b] - 1; j >= m->body_jntadr[b]; --j) {
      if (m->jnt_type[j] == mjJNT_HINGE) joints.push_back(j);
    }
  }
  return joints;
}

double LeastLever(const mjModel* m, mjData* d, int base_body, const std::vector<BendFoot>& feet,
                  double leg_length) {
  double least = std::numeric_limits<double>::infinity();
  for (const BendFoot& f : feet) {
    const std::vector<int> joints = LegHinges(m, base_body, f.body);
    if (joints.empty()) return 0;
    least = std::min(least, DecomposeLeg(m, d, f, joints, leg_length, false).Least());
  }
  return std::isfinite(least) ? least : 0.0;
}

LegBend BendStraightLegs(const mjModel* m, mjData* d, int base_body, const std::vector<BendFoot>& feet,
                         double leg_length, Eigen::VectorXd* qpos) {
  LegBend r;
  Kinematics(m, d, *qpos);
  r.lever = r.lever_after = LeastLever(m, d, base_body, feet, leg_length);
  const double want = kMinLever * leg_length;
  if (!(leg_length > 0) || r.lever >= kSingularLever * leg_length || feet.empty()) return r;
  // the soles' poses to keep, and each leg's joints
  std::vector<Eigen::Vector3d> p0;
  std::vector<Eigen::Matrix3d> R0;
  std::vector<std::vector<int>> legs;
  for (const BendFoot& f : feet) {
    p0.push_back(SolePosition(d, f));
    R0.push_back(SoleRotation(d, f));
    legs.push_back(LegHinges(m, base_body, f.body));
  }
  // a leg at its singularity (a straight knee) cannot be moved out of it by least squares:
  // its joints' first-order motion has no vertical part. Start it bent along the joint motion
  // that moves the sole least (the Jacobian's last right singular vector: hip, knee and ankle
  // together), kSeedBend rad for the joint that moves most, the way that leaves every joint
  // farthest inside its range (a knee at its stop bends away from the stop)
  Eigen::VectorXd best = *qpos;
  for (size_t i = 0; i < feet.size(); ++i) {
    const LegSvd leg = DecomposeLeg(m, d, feet[i], legs[i], leg_length, true);
    if (leg.Least() >= kSingularLever * leg_length) continue;
    Eigen::VectorXd v = leg.svd.matrixV().col(leg.last);
    v *= kSeedBend / v.cwiseAbs().maxCoeff();
    double margin[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int sign = 0; sign < 2; ++sign) {
      for (size_t c = 0; c < legs[i].size(); ++c) {
        const int j = legs[i][c];
        if (!m->jnt_limited[j]) continue;
        const double q = best(m->jnt_qposadr[j]) + (sign ? -v(c) : v(c));
        margin[sign] = std::min({margin[sign], q - m->jnt_range[2 * j], m->jnt_range[2 * j + 1] - q});
      }
    }
    if (margin[1] > margin[0]) v = -v;
    for (size_t c = 0; c < legs[i].size(); ++c) best(m->jnt_qposadr[legs[i][c]]) += v(c);
  }
  const double z0 = (*qpos)(2);
  for (double drop = kDropStep * leg_length; drop <= kMaxBendDrop * leg_length + 1e-12;
       drop += kDropStep * leg_length) {
    Eigen::VectorXd q = best;
    q(2) = z0 - drop;
    double error = std::numeric_limits<double>::infinity();
    for (int it = 0; it < kIterations && error > kTolerance; ++it) {
      Kinematics(m, d, q);
      error = 0;
      for (size_t i = 0; i < feet.size(); ++i) {
        Eigen::Matrix<double, 6, 1> e;
        e.head<3>() = p0[i] - SolePosition(d, feet[i]);
        const Eigen::AngleAxisd turn(R0[i] * SoleRotation(d, feet[i]).transpose());
        e.tail<3>() = turn.angle() * turn.axis();
        error = std::max(error, e.cwiseAbs().maxCoeff());
        const Eigen::MatrixXd J = SoleJacobian(m, d, feet[i], legs[i]);
        const Eigen::MatrixXd JJt = J * J.transpose() + kDamping * Eigen::MatrixXd::Identity(6, 6);
        const Eigen::VectorXd dq = J.transpose() * JJt.partialPivLu().solve(e);
        for (size_t k = 0; k < legs[i].size(); ++k) {
          const int j = legs[i][k];
          double& v = q(m->jnt_qposadr[j]);
          v += dq(k);
          if (m->jnt_limited[j]) v = std::clamp(v, m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
        }
      }
    }
    Kinematics(m, d, q);
    if (error > 1e-5) break;  // the soles cannot stay put this low: keep the last pose that could
    best = q;
    r.drop = drop;
    r.lever_after = LeastLever(m, d, base_body, feet, leg_length);
    if (r.lever_after >= want) break;
  }
  *qpos = best;
  Kinematics(m, d, *qpos);
  return r;
}

}  // namespace poise::mujoco
