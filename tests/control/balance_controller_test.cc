// The balance controller's contracts on the hand-built biped: settle phase, target capture,
// invalid states, configuration errors and actuator limits.

#include "poise/control/balance_controller.h"
#include "poise/control/inverse_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/fictitious_biped.h"
#include "poise/control/distributor.h"
#include "poise/control/torque_mapper.h"
#include "poise/control/wrench_law.h"

namespace poise::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// PD torques and ctrl = tau / gear: a product, a sum and a division of O(100) numbers.
constexpr double kTorqueTol = 1e-12;
// F_d at the captured targets: the spring sees q q^-1 of the twice-normalized base
// orientation, eps at rounding level, times K_r ~ 100: ~1e-14 N m.
constexpr double kAtTargetTol = 1e-12;
// the controller's chain vs the same steps called here: identical operations on identical
// inputs, so only rounding-level differences (if any) are allowed.
constexpr double kChainRelTol = 1e-12;

constexpr double kSettleDuration = 0.2;

SettleConfig TestSettle() {
  SettleConfig s;
  s.duration = kSettleDuration;
  s.kp = 50.0;
  s.kd = 1.0;
  return s;
}

class BalanceControllerTest : public ::testing::Test {
 protected:
  BalanceControllerTest() : state_(testing::MakeBipedState(info_, rng_)) {}

  // A random state near standing: COM, base tilt, velocities and joints perturbed.
  RobotState RandomState(double scale) {
    RobotState s = state_;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    s.time = 1.0;
    s.p_WCom += scale * Eigen::Vector3d(0.05 * u(rng_), 0.05 * u(rng_), 0.05 * u(rng_));
    s.v_WCom = scale * Eigen::Vector3d(u(rng_), u(rng_), 0.5 * u(rng_));
    const Eigen::Vector3d tilt = scale * Eigen::Vector3d(0.3 * u(rng_), 0.3 * u(rng_), u(rng_));
    s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()));
    s.w_WB = scale * Eigen::Vector3d(2 * u(rng_), 2 * u(rng_), 2 * u(rng_));
    for (int k = 0; k < info_.nu; ++k) {
      s.q_joint(k) += scale * 0.5 * u(rng_);
      s.v_joint(k) = scale * 3.0 * u(rng_);
      s.v(6 + k) = s.v_joint(k);
    }
    for (int i = 0; i < 6; ++i) s.v(i) = scale * u(rng_);
    s.J_WCom = testing::RandomMatrix(rng_, 3, info_.nv, scale);
    for (ContactState& c : s.contacts) {
      c.J_WC = testing::RandomMatrix(rng_, 6, info_.nv, scale);
      c.p_WC += scale * Eigen::Vector3d(0.03 * u(rng_), 0.03 * u(rng_), 0.01 * u(rng_));
    }
    return s;
  }

  std::mt19937 rng_{81};
  RobotInfo info_ = testing::MakeBipedInfo();
  RobotState state_;
};

TEST_F(BalanceControllerTest, SettlePhaseIsJointPdToHome) {
  BalanceController controller(info_, FindBuiltinPreset("qp"), TestSettle());
  Command cmd = controller.MakeCommand();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = state_;
  s.time = 0.05;
  for (int k = 0; k < info_.nu; ++k) {
    // a few joints far enough from home to saturate
    s.q_joint(k) = info_.q_home(k) + (k % 5 == 0 ? 3.0 : 0.2) * u(rng_);
    s.v_joint(k) = 0.5 * u(rng_);
  }
  controller.Compute(s, &cmd);
  EXPECT_EQ(cmd.phase, Phase::kSettle);
  EXPECT_EQ(cmd.status, ControlStatus::kOk);
  EXPECT_FALSE(controller.balancing());
  EXPECT_EQ(cmd.wrench_desired, Vector6d::Zero());
  EXPECT_EQ(cmd.distribution.wrenches, Eigen::VectorXd::Zero(12));
  EXPECT_EQ(cmd.tau.head<6>(), Vector6d::Zero());
  int saturated = 0;
  for (int k = 0; k < info_.nu; ++k) {
    const double tau = 50.0 * (info_.q_home(k) - s.q_joint(k)) - 1.0 * s.v_joint(k);
    EXPECT_NEAR(cmd.tau(6 + k), tau, kTorqueTol) << "joint " << k;
    const double u_k = tau / info_.gear(k);
    EXPECT_NEAR(cmd.ctrl_unclamped(k), u_k, kTorqueTol) << "joint " << k;
    EXPECT_NEAR(cmd.ctrl(k), std::clamp(u_k, info_.ctrl_min(k), info_.ctrl_max(k)), kTorqueTol);
    saturated += (u_k < info_.ctrl_min(k) || u_k > info_.ctrl_max(k)) ? 1 : 0;
  }
  EXPECT_GT(saturated, 0);
  EXPECT_EQ(cmd.saturated, saturated);
}

// The push observer reads the ground forces the state measured when it has them: a robot
// at rest whose feet measure a steady horizontal force is being pushed by its opposite
// (the momentum does not change); without measurements the planned forces are used, and
// at rest they hold no unexplained force.
TEST_F(BalanceControllerTest, PushObserverUsesMeasuredGroundForces) {
  const Eigen::Vector3d ground(2.0, -3.0, testing::kBipedMass * info_.gravity);  // N
  for (const bool measured : {true, false}) {
    BalanceController controller(info_, FindBuiltinPreset("qp"), TestSettle());
    Command cmd = controller.MakeCommand();
    RobotState s = state_;
    s.v_WCom.setZero();
    s.has_measured_ground_force = measured;
    s.measured_ground_force = ground;
    // 0.2 s of balancing at 1 kHz: 20 time constants of the observer (gain 100 1/s)
    for (int k = 0; k <= 200; ++k) {
      s.time = kSettleDuration + 0.001 * k;
      controller.Compute(s, &cmd);
    }
    ASSERT_EQ(cmd.phase, Phase::kBalance);
    if (measured) {
      // the estimate settles at -ground to the discrete observer's rounding
      EXPECT_LT((cmd.push_estimate + ground.head<2>()).norm(), 1e-6) << cmd.push_estimate.transpose();
    } else {
      // the planned forces answer the desired wrench; what is left unexplained is the
      // plan's own horizontal force, far from the measured one above
      EXPECT_GT((cmd.push_estimate + ground.head<2>()).norm(), 1.0) << cmd.push_estimate.transpose();
    }
  }
}

TEST_F(BalanceControllerTest, CapturesTargetsAtFirstTickAfterSettle) {
  const Preset preset = FindBuiltinPreset("report-pinv");
  BalanceController controller(info_, preset, TestSettle());
  Command cmd = controller.MakeCommand();
  RobotState s = state_;
  for (double t : {0.0, 0.1, 0.199}) {
    s.time = t;
    s.p_WCom = Eigen::Vector3d(0.5, 0.5, 0.5);  // would be captured if balancing started
    controller.Compute(s, &cmd);
    EXPECT_EQ(cmd.phase, Phase::kSettle) << "t " << t;
    EXPECT_FALSE(controller.balancing());
  }
  // the first tick with time >= duration: capture, at rest, from an unnormalized quaternion
  s.time = kSettleDuration;
  s.p_WCom = Eigen::Vector3d(0.01, -0.02, 0.41);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 2, 3).normalized()));
  s.q_WB = Eigen::Quaterniond(2.0 * q.coeffs());
  s.w_WB.setZero();
  s.v_WCom.setZero();
  controller.Compute(s, &cmd);
  EXPECT_EQ(cmd.phase, Phase::kBalance);
  EXPECT_EQ(cmd.status, ControlStatus::kOk);
  ASSERT_TRUE(controller.balancing());
  EXPECT_EQ(controller.targets().p_WCom, s.p_WCom);
  EXPECT_LT((controller.targets().q_WB.coeffs() - q.coeffs()).norm(), kAtTargetTol);
  EXPECT_EQ(controller.targets().w_WB, Eigen::Vector3d::Zero());
  Vector6d weight;
  weight << 0, 0, info_.mass * info_.gravity, 0, 0, 0;
  EXPECT_LT((cmd.wrench_desired - weight).norm(), kAtTargetTol);

  // later ticks keep the targets, even if the clock goes back below the settle duration
  const Eigen::Vector3d e(0.02, 0.01, -0.01);
  const Eigen::Vector3d captured = s.p_WCom;
  s.p_WCom += e;
  s.time = 0.1;
  controller.Compute(s, &cmd);
  EXPECT_EQ(cmd.phase, Phase::kBalance);
  EXPECT_EQ(controller.targets().p_WCom, captured);
  EXPECT_LT((cmd.wrench_desired.head<3>() - weight.head<3>() + preset.wrench.K_t.cwiseProduct(e)).norm(),
            kAtTargetTol * preset.wrench.K_t.maxCoeff());

  // Reset: settle again, then capture the new COM
  controller.Reset();
  controller.Compute(s, &cmd);
  EXPECT_EQ(cmd.phase, Phase::kSettle);
  s.time = 0.3;
  controller.Compute(s, &cmd);
  EXPECT_EQ(cmd.phase, Phase::kBalance);
  EXPECT_EQ(controller.targets().p_WCom, captured + e);
}

// A balance tick is step 1, the contact map, step 2 and step 3 in a row.
TEST_F(BalanceControllerTest, BalanceTickChainsTheThreeSteps) {
  for (Preset preset : BuiltinPresets()) {
    // a fresh distributor below has no history for the load-aware tangential term
    preset.distribution.tangential_weight.reset();
    // step 1 as the report's eq. 3-5 alone: the capture-point law (which replaces the
    // horizontal force) is checked on its own in capture_point_test.cc
    preset.capture_point.reset();
    preset.push_observer_gain.reset();
    SCOPED_TRACE(preset.name);
    BalanceController controller(info_, preset, TestSettle());
    Command cmd = controller.MakeCommand();
    controller.Compute(state_, &cmd);  // captures the targets
    const RobotState s = RandomState(0.5);
    controller.Compute(s, &cmd);
    ASSERT_EQ(cmd.status, ControlStatus::kOk);
    const Vector6d F_d = DesiredComWrench(info_, preset.wrench, controller.targets(), s);
    EXPECT_LT((cmd.wrench_desired - F_d).norm(), kChainRelTol * F_d.norm());
    auto distributor = MakeDistributor(preset.distribution, info_);
    DistributionResult r;
    r.wrenches.setZero(12);
    Eigen::VectorXd tau(info_.nv);
    if (preset.torques.method == TorqueMapping::kInverseDynamics) {
      // the same history as the controller's: captured and prepared once at state_; the
      // distribution sees the torque map
      InverseDynamics id(info_);
      id.Capture(state_);
      id.Prepare(preset.torques.inverse_dynamics, preset.torques.joint_damping, state_);
      id.Prepare(preset.torques.inverse_dynamics, preset.torques.joint_damping, s);
      const TorqueMap map{&id.T(), &id.t0(), &id.K(), &id.k()};
      distributor->Distribute(F_d, testing::ContactMapOf(s), s, &map, &r);
      id.Torques(r.wrenches, &tau);
    } else {
      distributor->Distribute(F_d, testing::ContactMapOf(s), s, &r);
      ContactWrenchesToTorques(s, r.wrenches, &tau);
      for (int k = 0; k < info_.nu; ++k) tau(6 + k) -= preset.torques.joint_damping * s.v_joint(k);
    }
    EXPECT_LT((cmd.distribution.wrenches - r.wrenches).norm(), kChainRelTol * r.wrenches.norm());
    EXPECT_LT((cmd.tau - tau).norm(), kChainRelTol * tau.norm());
  }
}

// Every number of the state, one at a time, set to NaN (or infinity): zero, finite ctrl.
TEST_F(BalanceControllerTest, NonFiniteStateGivesInvalidStateAndZeroCtrl) {
  using Poison = std::function<void(RobotState*, double)>;
  const std::vector<std::pair<std::string, Poison>> fields = {
      {"time", [](RobotState* s, double x) { s->time = x; }},
      {"p_WCom", [](RobotState* s, double x) { s->p_WCom.y() = x; }},
      {"v_WCom", [](RobotState* s, double x) { s->v_WCom.z() = x; }},
      {"J_WCom", [](RobotState* s, double x) { s->J_WCom(2, 11) = x; }},
      {"q_WB", [](RobotState* s, double x) { s->q_WB.x() = x; }},
      {"w_WB", [](RobotState* s, double x) { s->w_WB.x() = x; }},
      {"q_joint", [](RobotState* s, double x) { s->q_joint(7) = x; }},
      {"v_joint", [](RobotState* s, double x) { s->v_joint(3) = x; }},
      {"v", [](RobotState* s, double x) { s->v(4) = x; }},
      {"M", [](RobotState* s, double x) { s->M(9, 2) = x; }},
      {"h", [](RobotState* s, double x) { s->h(13) = x; }},
      {"left p_WC", [](RobotState* s, double x) { s->contacts[0].p_WC.x() = x; }},
      {"right R_WC", [](RobotState* s, double x) { s->contacts[1].R_WC(1, 2) = x; }},
      {"right J_WC", [](RobotState* s, double x) { s->contacts[1].J_WC(5, 17) = x; }},
      {"inactive left J_WC",
       [](RobotState* s, double x) {
         s->contacts[0].active = false;
         s->contacts[0].J_WC(0, 0) = x;
       }},
  };
  for (const Preset& preset : BuiltinPresets()) {
    for (bool balancing : {false, true}) {
      BalanceController controller(info_, preset, TestSettle());
      Command cmd = controller.MakeCommand();
      RobotState good = RandomState(0.5);
      good.time = balancing ? 1.0 : 0.1;
      controller.Compute(good, &cmd);  // a normal tick first: non-zero ctrl
      ASSERT_EQ(cmd.status, ControlStatus::kOk);
      ASSERT_GT(cmd.ctrl.norm(), 0.0);
      for (const auto& [name, poison] : fields) {
        for (double bad : {kNaN, kInf, -kInf}) {
          SCOPED_TRACE(preset.name + (balancing ? ", balancing" : ", settling") + ", " + name +
                       " = " + std::to_string(bad));
          RobotState s = good;
          poison(&s, bad);
          controller.Compute(s, &cmd);
          EXPECT_EQ(cmd.status, ControlStatus::kInvalidState);
          EXPECT_EQ(cmd.ctrl, Eigen::VectorXd::Zero(info_.nu));
          EXPECT_EQ(cmd.tau, Eigen::VectorXd::Zero(info_.nv));
          EXPECT_EQ(cmd.saturated, 0);
          // the next finite state is served normally again
          controller.Compute(good, &cmd);
          EXPECT_EQ(cmd.status, ControlStatus::kOk);
          EXPECT_TRUE(cmd.ctrl.allFinite());
        }
      }
      // a broken tick does not start balancing or capture targets from it
      EXPECT_EQ(controller.balancing(), balancing);
    }
  }
}

TEST_F(BalanceControllerTest, ZeroQuaternionGivesInvalidState) {
  // an all-zero orientation is finite but no orientation; capturing it as the target would
  // silence the orientation spring for the rest of the run
  for (const Preset& preset : BuiltinPresets()) {
    SCOPED_TRACE(preset.name);
    BalanceController controller(info_, preset, TestSettle());
    Command cmd = controller.MakeCommand();
    RobotState s = RandomState(0.5);
    s.time = 1.0;
    s.q_WB.coeffs().setZero();
    controller.Compute(s, &cmd);
    EXPECT_EQ(cmd.status, ControlStatus::kInvalidState);
    EXPECT_EQ(cmd.ctrl, Eigen::VectorXd::Zero(info_.nu));
    EXPECT_FALSE(controller.balancing());
  }
}

TEST_F(BalanceControllerTest, ConstructorRejectsBadConfiguration) {
  struct Case {
    std::string field;  // the error message must name it: "preset '<name>': <field>..."
    std::string base;
    std::function<void(Preset*)> mutate;
  };
  std::vector<Case> cases;
  for (double bad : {-1.0, kNaN, kInf}) {
    cases.push_back({"K_t", "qp", [bad](Preset* p) { p->wrench.K_t.y() = bad; }});
    cases.push_back({"D_t", "report-pinv", [bad](Preset* p) { p->wrench.D_t.z() = bad; }});
    cases.push_back({"K_r", "report-qp", [bad](Preset* p) { p->wrench.K_r.x() = bad; }});
    cases.push_back({"D_r", "qp", [bad](Preset* p) { p->wrench.D_r.y() = bad; }});
    cases.push_back({"Q", "qp", [bad](Preset* p) { p->distribution.Q(4) = bad; }});
    cases.push_back({"alpha", "report-qp", [bad](Preset* p) { p->distribution.alpha = bad; }});
    cases.push_back({"mu", "qp", [bad](Preset* p) { p->distribution.fixed_mu = bad; }});
    cases.push_back({"joint_damping", "qp", [bad](Preset* p) { p->torques.joint_damping = bad; }});
    cases.push_back({"dcm_gain", "qp", [bad](Preset* p) { p->capture_point->gain = bad; }});
    cases.push_back({"hip_max_tilt", "qp-hip",
                     [bad](Preset* p) { p->capture_point->hip->max_tilt = bad; }});
  }
  // an optional feature that is on needs a value > 0: off is the way to turn it off
  cases.push_back({"mu", "qp", [](Preset* p) { p->distribution.fixed_mu = 0.0; }});
  cases.push_back({"dcm_gain", "qp", [](Preset* p) { p->capture_point->gain = 0.0; }});
  cases.push_back({"hip_reach", "qp-hip", [](Preset* p) { p->capture_point->hip->reach = 0.0; }});
  cases.push_back({"push_observer_gain", "qp", [](Preset* p) { p->push_observer_gain = 0.0; }});
  cases.push_back({"qp_max_iterations", "qp", [](Preset* p) { p->distribution.max_iterations = 0; }});
  cases.push_back({"alpha", "qp", [](Preset* p) { p->distribution.alpha = 0.0; }});
  cases.push_back({"alpha", "report-qp", [](Preset* p) { p->distribution.alpha = 0.0; }});
  for (double bad : {0.0, -0.5, 1.0001, kNaN, kInf}) {
    cases.push_back({"friction_margin", "qp",
                     [bad](Preset* p) { p->distribution.friction_margin = bad; }});
    cases.push_back({"sole_margin", "qp", [bad](Preset* p) { p->distribution.sole_margin = bad; }});
  }
  for (const Case& c : cases) {
    Preset p = FindBuiltinPreset(c.base);
    c.mutate(&p);
    SCOPED_TRACE(c.base + " with a bad " + c.field);
    try {
      BalanceController controller(info_, p, TestSettle());
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("': " + c.field), std::string::npos) << e.what();
    }
  }
  // the bad settle gains
  for (double bad : {-1.0, kNaN}) {
    SettleConfig s = TestSettle();
    s.kp = bad;
    EXPECT_THROW(BalanceController(info_, FindBuiltinPreset("qp"), s), std::invalid_argument);
    s = TestSettle();
    s.kd = bad;
    EXPECT_THROW(BalanceController(info_, FindBuiltinPreset("qp"), s), std::invalid_argument);
  }
  // the edges of the valid ranges are accepted
  Preset edge = FindBuiltinPreset("qp");
  edge.distribution.friction_margin = 1.0;
  edge.distribution.sole_margin = 1.0;
  EXPECT_NO_THROW(BalanceController(info_, edge, TestSettle()));
  Preset pinv = FindBuiltinPreset("report-pinv");
  pinv.distribution.alpha = 0.0;  // the pseudo-inverse has no regularizer
  EXPECT_NO_THROW(BalanceController(info_, pinv, TestSettle()));
}

TEST_F(BalanceControllerTest, CtrlStaysWithinRangeOnRandomStates) {
  for (const Preset& preset : BuiltinPresets()) {
    SCOPED_TRACE(preset.name);
    BalanceController controller(info_, preset, TestSettle());
    Command cmd = controller.MakeCommand();
    int saturated_ticks = 0;
    for (int tick = 0; tick < 200; ++tick) {
      // mostly near standing, some far from it (large offsets, velocities, Jacobians)
      RobotState s = RandomState(tick % 3 == 0 ? 4.0 : 1.0);
      s.time = 0.01 * tick;  // the first 20 ticks settle
      if (tick % 17 == 0) s.contacts[tick % 2].active = false;
      controller.Compute(s, &cmd);
      ASSERT_NE(cmd.status, ControlStatus::kInvalidState) << "tick " << tick;
      ASSERT_TRUE(cmd.ctrl.allFinite()) << "tick " << tick;
      int outside = 0;
      for (int k = 0; k < info_.nu; ++k) {
        EXPECT_GE(cmd.ctrl(k), info_.ctrl_min(k)) << "tick " << tick << " actuator " << k;
        EXPECT_LE(cmd.ctrl(k), info_.ctrl_max(k)) << "tick " << tick << " actuator " << k;
        const double u = cmd.ctrl_unclamped(k);
        outside += (u < info_.ctrl_min(k) || u > info_.ctrl_max(k)) ? 1 : 0;
      }
      EXPECT_EQ(cmd.saturated, outside) << "tick " << tick;
      saturated_ticks += outside > 0 ? 1 : 0;
    }
    // the limits were really exercised
    EXPECT_GT(saturated_ticks, 20);
  }
}

}  // namespace
}  // namespace poise::control
