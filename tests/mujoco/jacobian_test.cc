// The adapter's Jacobians against central finite differences of positions, with the free
// joint perturbed on its manifold (mj_integratePos).

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <sstream>

#include <Eigen/Geometry>

#include "poise/mujoco/robot.h"
#include "support/paths.h"

namespace poise::mujoco {
namespace {

// central-difference step: truncation error ~ h^2 |d3x/dq3| (~1e-12 for limbs of ~1 m),
// round-off ~ eps |x| / h (~1e-10); the tolerance sits well above both
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-7;

// Dodo with both feet given by body: contact frames derived from the sole geoms, whose
// Jacobians come from mj_jac at a point on the foot rather than mj_jacSite.
std::string DodoByBodyConfig() {
  std::ifstream in(testing::DodoConfig());
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"model: dodo.xml", "model: " + testing::SourcePath("models/dodo/dodo.xml")},
        {"site: l_sole, sole: [0.150, 0.075]", "body: l_foot"},
        {"site: r_sole, sole: [0.150, 0.075]", "body: r_foot"}}) {
    s.replace(s.find(from), from.size(), to);
  }
  return testing::WriteTempFile("jacobian_by_body.yaml", s);
}

struct Fixture {
  explicit Fixture(const std::string& config = testing::DodoConfig())
      : robot(config::LoadRobotConfig(config)) {}
  Robot robot;
  DataPtr data = MakeData(robot.model());
  control::RobotState state;
};

// A configuration away from the keyframe: tilted, shifted base and bent joints.
void RandomPose(const mjModel* m, mjData* d, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<double> dq(m->nv);
  for (double& v : dq) v = u(*rng);
  mj_integratePos(m, d->qpos, dq.data(), 1.0);
  mj_forward(m, d);
}

// Positions of what the Jacobians describe, at qpos.
struct Positions {
  Eigen::Vector3d com;
  std::vector<Eigen::Vector3d> site_pos;
  std::vector<Eigen::Quaterniond> site_quat;
};

Positions Measure(const Robot& robot, mjData* d) {
  const mjModel* m = robot.model();
  mj_forward(m, d);
  Positions p;
  p.com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * robot.base_body());
  for (size_t i = 0; i < robot.contact_sites().size(); ++i) {
    p.site_pos.emplace_back(robot.ContactPosition(d, static_cast<int>(i)));
    p.site_quat.emplace_back(robot.ContactRotation(d, static_cast<int>(i)));
  }
  return p;
}

void ExpectJacobiansMatchCentralDifferences(const std::string& config) {
  Fixture f(config);
  const mjModel* m = f.robot.model();
  mjData* d = f.data.get();
  f.state.Resize(f.robot.info());
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    f.robot.ResetToKeyframe(d);
    RandomPose(m, d, &rng);
    f.robot.ExtractState(d, &f.state);
    const std::vector<double> q0(d->qpos, d->qpos + m->nq);
    double max_abs_jacobian_entry = 0;
    double max_fd_difference = 0;
    for (int i = 0; i < m->nv; ++i) {
      // q(+h e_i) and q(-h e_i) on the configuration manifold
      std::vector<double> dq(m->nv, 0.0);
      dq[i] = 1.0;
      std::copy(q0.begin(), q0.end(), d->qpos);
      mj_integratePos(m, d->qpos, dq.data(), kStep);
      const Positions plus = Measure(f.robot, d);
      std::copy(q0.begin(), q0.end(), d->qpos);
      mj_integratePos(m, d->qpos, dq.data(), -kStep);
      const Positions minus = Measure(f.robot, d);

      const Eigen::Vector3d com_fd = (plus.com - minus.com) / (2 * kStep);
      EXPECT_LT((com_fd - f.state.J_WCom.col(i)).norm(), kTolerance) << "COM, dof " << i;
      for (size_t c = 0; c < plus.site_pos.size(); ++c) {
        const Eigen::Vector3d lin_fd = (plus.site_pos[c] - minus.site_pos[c]) / (2 * kStep);
        // world angular velocity: log(R+ R-^T) / 2h
        const Eigen::AngleAxisd aa(plus.site_quat[c] * minus.site_quat[c].conjugate());
        const Eigen::Vector3d ang_fd = aa.angle() * aa.axis() / (2 * kStep);
        const auto J = f.state.contacts[c].J_WC;
        EXPECT_LT((lin_fd - J.block<3, 1>(0, i)).norm(), kTolerance) << "site " << c << " dof " << i;
        EXPECT_LT((ang_fd - J.block<3, 1>(3, i)).norm(), kTolerance) << "site " << c << " dof " << i;
        max_abs_jacobian_entry = std::max(max_abs_jacobian_entry, J.col(i).cwiseAbs().maxCoeff());
        max_fd_difference = std::max(max_fd_difference, (lin_fd - J.block<3, 1>(0, i)).norm());
      }
    }
    EXPECT_GT(max_abs_jacobian_entry, 0.1) << "Jacobians are suspiciously small";
    // differences that equal the analytic values bit for bit would mean we compared a value
    // with itself
    EXPECT_GT(max_fd_difference, 0.0) << "finite differences identical to the Jacobian";
    std::copy(q0.begin(), q0.end(), d->qpos);
  }
}

TEST(Jacobian, MatchesCentralDifferences) {
  ExpectJacobiansMatchCentralDifferences(testing::DodoConfig());
}

TEST(Jacobian, DerivedContactFramesMatchCentralDifferences) {
  ExpectJacobiansMatchCentralDifferences(DodoByBodyConfig());
}

// The COM Jacobian is read from the free joint's rows of the mass matrix, less the joint's
// armature: with armature on the free joint it must still match the differences.
TEST(Jacobian, ComJacobianIgnoresTheFreeJointsArmature) {
  std::ifstream in(testing::SourcePath("models/dodo/dodo.xml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string from = "<freejoint name=\"root\"/>";
  ASSERT_NE(xml.find(from), std::string::npos);
  xml.replace(xml.find(from), from.size(), "<joint name=\"root\" type=\"free\" armature=\"0.7\"/>");
  const std::string model = testing::WriteTempFile("dodo_free_armature.xml", xml);
  std::ifstream cin(testing::DodoConfig());
  std::stringstream ctext;
  ctext << cin.rdbuf();
  std::string config = ctext.str();
  const std::string line = "model: dodo.xml";
  ASSERT_NE(config.find(line), std::string::npos);
  config.replace(config.find(line), line.size(), "model: " + model);
  const std::string path = testing::WriteTempFile("dodo_free_armature.yaml", config);
  ASSERT_EQ(Robot(config::LoadRobotConfig(path)).model()->dof_armature[0], 0.7);
  ExpectJacobiansMatchCentralDifferences(path);
}

TEST(Jacobian, StateVelocitiesAreJacobianTimesQvel) {
  Fixture f;
  const mjModel* m = f.robot.model();
  mjData* d = f.data.get();
  f.state.Resize(f.robot.info());
  std::mt19937 rng(11);
  f.robot.ResetToKeyframe(d);
  RandomPose(m, d, &rng);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = n(rng);
  mj_forward(m, d);
  f.robot.ExtractState(d, &f.state);
  // base angular velocity in W = R_WB * (free joint's local angular velocity)
  const Eigen::Vector3d w_local(d->qvel[3], d->qvel[4], d->qvel[5]);
  // products of O(1) numbers: a few ulps of round-off
  constexpr double kRoundOff = 1e-12;
  EXPECT_LT((f.state.q_WB.toRotationMatrix() * w_local - f.state.w_WB).norm(), kRoundOff);
  // COM velocity against a finite difference along qvel
  const std::vector<double> q0(d->qpos, d->qpos + m->nq);
  const std::vector<double> v(d->qvel, d->qvel + m->nv);
  mj_integratePos(m, d->qpos, v.data(), kStep);
  const Eigen::Vector3d plus = Measure(f.robot, d).com;
  std::copy(q0.begin(), q0.end(), d->qpos);
  mj_integratePos(m, d->qpos, v.data(), -kStep);
  const Eigen::Vector3d minus = Measure(f.robot, d).com;
  EXPECT_LT(((plus - minus) / (2 * kStep) - f.state.v_WCom).norm(), 10 * kTolerance);
}

}  // namespace
}  // namespace poise::mujoco
