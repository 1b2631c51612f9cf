#include "poise/sim/balance_picture.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "poise/math/support_polygon.h"
#include "poise/math/wrench_cone.h"

namespace poise::sim {

Eigen::Vector2d CapturePoint(const Eigen::Vector2d& p_xy, const Eigen::Vector2d& v_xy,
                             double height, double gravity) {
  // xi = x + x' / w,  w = sqrt(g / z)
  const double w = std::sqrt(gravity / std::max(height, 0.05));
  return p_xy + v_xy / w;
}

namespace {

// the heading of contact site i: its forward (x) axis in the ground plane
double SoleYaw(const Runner& runner, size_t i) {
  const double* R = runner.data()->site_xmat + 9 * runner.robot().contact_sites()[i];
  return std::atan2(R[3], R[0]);  // row-major: (R10, R00)
}

SolePicture SoleAt(const Runner& runner, size_t i, const Eigen::Vector2d& p_xy, double ground_z) {
  const math::SoleLimits& sole = runner.robot().info().contacts[i].sole;
  SolePicture s;
  s.p_WC = Eigen::Vector3d(p_xy.x(), p_xy.y(), ground_z);
  s.yaw = SoleYaw(runner, i);
  s.half_length = sole.half_length;
  s.half_width = sole.half_width;
  return s;
}

// the stepper's plan (sim/step_planner.h) and the steps so far, as ContactScheduler has them
StepPicture DescribeSteps(const Runner& runner, const BalancePicture& pic) {
  const ContactScheduler& scheduler = runner.scheduler();
  StepPicture step;
  if (!scheduler.stepping_enabled()) return step;
  step.stepping = true;
  const control::RobotInfo& info = runner.robot().info();
  auto index_of = [&info](const std::string& name) {
    for (size_t i = 0; i < info.contacts.size(); ++i) {
      if (info.contacts[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };
  // the steps taken: footprints where they landed, the last one's length
  step.steps = static_cast<int>(scheduler.steps().size());
  for (const StepRecord& r : scheduler.steps()) {
    const int i = index_of(r.foot);
    if (r.touchdown < 0 || i < 0) continue;
    step.footprints.push_back(SoleAt(runner, static_cast<size_t>(i), r.landed, pic.ground_z));
    step.last_length = (r.landed - r.start).norm();
  }
  // the foot in the air: its target, its path, the stance foot's reach (two feet: stepping
  // refuses other robots)
  const int swing = scheduler.swing_contact();
  if (!scheduler.swinging() || swing < 0 || swing > 1 || pic.feet.size() != 2) return step;
  const SwingPlan& plan = scheduler.swing();
  step.in_air = true;
  step.swing_foot = swing;
  step.touchdown = plan.lift_off + plan.duration;
  step.target = SoleAt(runner, static_cast<size_t>(swing), plan.target.head<2>(), pic.ground_z);
  step.path.reserve(kSwingPathPoints);
  for (int k = 0; k < kSwingPathPoints; ++k) {
    const double s = static_cast<double>(k) / (kSwingPathPoints - 1);
    step.path.push_back(EvaluateSwing(plan, plan.lift_off + s * plan.duration).position);
  }
  const Eigen::Vector3d& stance = pic.feet[static_cast<size_t>(1 - swing)].p_WC;
  step.p_WReachCentre = Eigen::Vector3d(stance.x(), stance.y(), pic.ground_z);
  step.reach = scheduler.step_reach();
  return step;
}

}  // namespace

BalancePicture DescribeBalance(const Runner& runner) {
  const mujoco::Robot& robot = runner.robot();
  const mjData* d = runner.data();
  const control::RobotInfo& info = robot.info();
  const control::Command& cmd = runner.command();
  BalancePicture pic;
  const int base = robot.base_body();
  pic.p_WCom = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * base);
  if (runner.controller().balancing()) {
    pic.com_error = runner.controller().com_target() - pic.p_WCom;
  }

  // feet: contact frames from the simulation (site poses), wrenches planned and measured
  const size_t m = robot.contact_sites().size();
  pic.feet.resize(m);
  std::vector<Eigen::Vector2d> corners;
  double z_contact = 0, z_all = 0;
  int n_contact = 0;
  for (size_t i = 0; i < m; ++i) {
    FootPicture& foot = pic.feet[i];
    const int site = robot.contact_sites()[i];
    foot.p_WC = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
    const Eigen::Matrix3d R_WC =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    const Eigen::Index r = 6 * static_cast<Eigen::Index>(i);
    if (cmd.distribution.wrenches.size() >= r + 6) {
      foot.f_planned_W = cmd.distribution.wrenches.segment<3>(r);
    }
    const Vector6d w_W = runner.measured_wrenches().segment<6>(r);
    foot.f_measured_W = w_W.head<3>();
    foot.in_contact = runner.contact_points()(static_cast<Eigen::Index>(i)) > 0;
    z_all += foot.p_WC.z();
    if (!foot.in_contact) continue;
    z_contact += foot.p_WC.z();
    ++n_contact;
    // the measured wrench in the contact frame: (R^T f; R^T m), then its CoP on the sole
    Vector6d w_S;
    w_S << R_WC.transpose() * w_W.head<3>(), R_WC.transpose() * w_W.tail<3>();
    if (w_S(2) > kMinCopForce) {
      const Eigen::Vector2d cop_S = math::CenterOfPressure(w_S);
      foot.p_WCop = foot.p_WC + R_WC * Eigen::Vector3d(cop_S.x(), cop_S.y(), 0.0);
      foot.has_cop = true;
    }
    // the whole sole's corners
    math::AppendSoleCorners(info.contacts[i].sole, foot.p_WC, R_WC, 1.0, &corners);
  }
  pic.ground_z = n_contact > 0 ? z_contact / n_contact : (m > 0 ? z_all / m : 0.0);
  if (n_contact > 0) pic.support_polygon = math::ConvexHull(corners);
  pic.p_WComGround = Eigen::Vector3d(pic.p_WCom.x(), pic.p_WCom.y(), pic.ground_z);

  // the capture point, where the controller feeds it back
  const control::Preset& preset = runner.controller().preset();
  if (preset.capture_point) {
    const Eigen::Vector3d v_WCom = runner.state().v_WCom;
    const Eigen::Vector2d xi = CapturePoint(pic.p_WCom.head<2>(), v_WCom.head<2>(),
                                            pic.p_WCom.z() - pic.ground_z, info.gravity);
    pic.has_capture_point = true;
    pic.p_WCapture = Eigen::Vector3d(xi.x(), xi.y(), pic.ground_z);
    pic.p_WCopCommand = Eigen::Vector3d(cmd.cop_command.x(), cmd.cop_command.y(), pic.ground_z);
  }
  pic.step = DescribeSteps(runner, pic);
  return pic;
}

}  // namespace poise::sim
