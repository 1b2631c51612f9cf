// Static stance: hand-built robots whose holding torques have closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "poise/control/static_stance.h"

namespace poise::control {
namespace {

// The solve is a dense linear system of size < 20 with unit-scale entries: rounding only.
constexpr double kTolerance = 1e-9;

// The Jacobian (6 x nv) of a contact frame fixed on a floating base at (0, y, 0) from the
// base origin: v_C = v_B + w_B x r on the linear rows, w_C = w_B on the angular ones.
MatrixXdR ContactOnBase(int nv, double y) {
  MatrixXdR J = MatrixXdR::Zero(6, nv);
  J.block<3, 3>(0, 0).setIdentity();
  J(0, 5) = -y;  // v_x += -w_z y
  J(2, 3) = y;   // v_z += w_x y
  J.block<3, 3>(3, 3).setIdentity();
  return J;
}

// A floating base (6 dofs) with one actuated joint of limit 10 N m, and two contacts
// whose frames sit at the base origin +-0.1 m along y (base rows of J: the rigid-body
// map of a point fixed on the base). The joint rotates the right contact about x; the
// joint's static load is h_joint.
struct TwoFootRobot {
  RobotInfo info;
  RobotState state;
  TwoFootRobot(double mass, double h_joint) {
    info.nv = 7;
    info.nu = 1;
    info.mass = mass;
    info.actuator_names = {"j"};
    info.actuated_dof = {6};
    info.gear = Eigen::VectorXd::Ones(1);
    info.ctrl_min = Eigen::VectorXd::Constant(1, -10);
    info.ctrl_max = Eigen::VectorXd::Constant(1, 10);
    info.q_home = Eigen::VectorXd::Zero(1);
    info.contacts.resize(2);
    state.Resize(info);
    for (int i = 0; i < 2; ++i) state.contacts[i].J_WC = ContactOnBase(7, i == 0 ? 0.1 : -0.1);
    // the right foot's frame turns with the joint about x
    state.contacts[1].J_WC(3, 6) = 1.0;
    state.h.setZero();
    state.h(2) = mass * 9.81;
    state.h(6) = h_joint;
  }
};

TEST(StaticStance, HoldsTheWeightAndMinimisesTheJointTorque) {
  const TwoFootRobot r(10.0, 0.0);
  const StaticStance s = SolveStaticStance(r.info, r.state);
  // the feet carry the weight; the joint needs no torque (the right foot's roll moment,
  // which it would carry, is chosen zero)
  EXPECT_NEAR(s.wrenches(2) + s.wrenches(8), 10.0 * 9.81, kTolerance);
  EXPECT_NEAR(s.tau(0), 0.0, kTolerance);
  EXPECT_NEAR(s.residual, 0.0, kTolerance);
  EXPECT_EQ(s.worst, 0);
}

TEST(StaticStance, ALoadedJointRedistributesTheMomentToTheFoot) {
  // tau = h_j - (J^T F)_j = h_j - M_x,right: the foot can take the joint's load only by a
  // roll moment, which must be balanced by the left foot's; the cheapest torque is 0
  const TwoFootRobot r(10.0, 4.0);
  const StaticStance s = SolveStaticStance(r.info, r.state);
  EXPECT_NEAR(s.tau(0), 0.0, 1e-6);  // the wrench regulariser leaves a residue ~ eps
  EXPECT_NEAR(s.wrenches(9), 4.0, 1e-6);
  EXPECT_NEAR(s.residual, 0.0, kTolerance);
}

TEST(StaticStance, NoContactCannotHoldTheBase) {
  TwoFootRobot r(10.0, 1.0);
  r.state.contacts[0].active = false;
  r.state.contacts[1].active = false;
  const StaticStance s = SolveStaticStance(r.info, r.state);
  // nothing holds the weight: the base rows stay unbalanced by m g
  EXPECT_NEAR(s.residual, 10.0 * 9.81, kTolerance);
  // and the joint holds its own load, 1 of 10 N m
  EXPECT_NEAR(s.tau(0), 1.0, kTolerance);
  EXPECT_NEAR(s.worst_share, 0.1, kTolerance);
}

// A floating base whose origin is on the ground, with two feet at +-0.1 m along y, each
// on an actuated ankle that turns it about y (so the ankle torque is the foot's pitch
// moment), and the COM 0.5 m above the base origin. A push f along x at the COM is held
// when f z = m_y,left + m_y,right: by the soles' centre of pressure up to X = 0.1 m,
// f = m g X / z, or by the ankles' limits L, f = 2 L / z.
struct AnkleRobot {
  static constexpr double kMass = 10.0, kZ = 0.5, kX = 0.1;
  RobotInfo info;
  RobotState state;
  explicit AnkleRobot(double ankle_limit) {
    info.nv = 8;
    info.nu = 2;
    info.mass = kMass;
    info.actuator_names = {"left_ankle", "right_ankle"};
    info.actuated_dof = {6, 7};
    info.gear = Eigen::VectorXd::Ones(2);
    info.ctrl_min = Eigen::VectorXd::Constant(2, -ankle_limit);
    info.ctrl_max = Eigen::VectorXd::Constant(2, ankle_limit);
    info.q_home = Eigen::VectorXd::Zero(2);
    info.contacts.resize(2);
    for (ContactInfo& c : info.contacts) {
      c.sole.mu = 1.0;
      c.sole.half_length = kX;
      c.sole.half_width = 0.05;
    }
    state.Resize(info);
    for (int i = 0; i < 2; ++i) {
      state.contacts[i].J_WC = ContactOnBase(8, i == 0 ? 0.1 : -0.1);
      state.contacts[i].J_WC(4, 6 + i) = 1.0;  // the ankle turns the foot about y
    }
    // v_com = v_B + w_B x (0, 0, z)
    state.J_WCom.setZero(3, 8);
    state.J_WCom.block<3, 3>(0, 0).setIdentity();
    state.J_WCom(0, 4) = kZ;
    state.J_WCom(1, 3) = -kZ;
    state.h.setZero();
    state.h(2) = kMass * 9.81;
  }
};

// the bisection's resolution, N: the answers are good to it
constexpr double kPushResolution = 1e-4;

TEST(MaxStaticPush, SolesOrAnklesLimitIt) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const double soles = AnkleRobot::kMass * 9.81 * AnkleRobot::kX / AnkleRobot::kZ;  // 19.62 N
  // strong ankles: the soles' edge limits it, with or without the torque limits
  const AnkleRobot strong(100.0);
  EXPECT_NEAR(MaxStaticPush(strong.info, strong.state, x, 100.0, kPushResolution), soles,
              kPushResolution);
  EXPECT_NEAR(MaxStaticPush(strong.info, strong.state, x, 100.0, kPushResolution, false), soles,
              kPushResolution);
  // 2 N m ankles hold 2 x 2 / 0.5 = 8 N, the soles still 19.62 N
  const AnkleRobot weak(2.0);
  EXPECT_NEAR(MaxStaticPush(weak.info, weak.state, x, 100.0, kPushResolution), 8.0,
              kPushResolution);
  EXPECT_NEAR(MaxStaticPush(weak.info, weak.state, -x, 100.0, kPushResolution), 8.0,
              kPushResolution);
  EXPECT_NEAR(MaxStaticPush(weak.info, weak.state, x, 100.0, kPushResolution, false), soles,
              kPushResolution);
  // a bracket below the answer is returned as it is
  EXPECT_EQ(MaxStaticPush(weak.info, weak.state, x, 5.0, kPushResolution), 5.0);
}

TEST(MaxStaticPush, RefusesAVerticalDirectionOrABadBracket) {
  const AnkleRobot r(2.0);
  EXPECT_THROW(MaxStaticPush(r.info, r.state, Eigen::Vector3d::UnitZ(), 100.0, 1e-3),
               std::invalid_argument);
  EXPECT_THROW(MaxStaticPush(r.info, r.state, Eigen::Vector3d::UnitX(), 0.0, 1e-3),
               std::invalid_argument);
  EXPECT_THROW(MaxStaticPush(r.info, r.state, Eigen::Vector3d::UnitX(), 100.0, std::nan("")),
               std::invalid_argument);
}

}  // namespace
}  // namespace poise::control
