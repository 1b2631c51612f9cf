#include "poise/sim/csv_log.h"

#include <fmt/format.h>

#include <stdexcept>

#include <Eigen/Geometry>

namespace poise::sim {

namespace {

const char* kAxes[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

}  // namespace

CsvLog::CsvLog(const std::string& path, const Runner& runner, int every_n, bool timing)
    : out_(path), every_n_(every_n), timing_(timing) {
  if (every_n_ < 1) throw std::invalid_argument("log decimation must be >= 1");
  const control::RobotInfo& info = runner.robot().info();
  std::string h = "t,phase,com_x,com_y,com_z,com_err_x,com_err_y,com_err_z";
  for (const char* a : kAxes) h += fmt::format(",Fd_{}", a);
  h += ",cop_cmd_x,cop_cmd_y";
  for (const control::ContactInfo& c : info.contacts) {
    for (const char* a : kAxes) h += fmt::format(",plan_{}_{}", c.name, a);
  }
  for (const control::ContactInfo& c : info.contacts) {
    for (const char* a : kAxes) h += fmt::format(",meas_{}_{}", c.name, a);
  }
  for (const std::string& a : info.actuator_names) h += fmt::format(",tau_{}", a);
  h += ",saturated,status,qp_status,qp_iterations,force_residual,moment_residual";
  if (timing_) h += ",control_us";
  h += ",push_fx,push_fy,push_fz,push_tx,push_ty,push_tz";
  for (const control::ContactInfo& c : info.contacts) {
    for (const char* a : {"x", "y", "z"}) h += fmt::format(",foot_{}_{}", c.name, a);
  }
  h += ",base_err_x,base_err_y,base_err_z";
  for (const control::ContactInfo& c : info.contacts) {
    for (const char* a : {"x", "y", "z"}) h += fmt::format(",foot_{}_ref_{}", c.name, a);
  }
  for (const control::ContactInfo& c : info.contacts) {
    for (const char* a : {"x", "y", "z"}) h += fmt::format(",foot_{}_rot_{}", c.name, a);
  }
  h += '\n';
  out_.Write(h);
}

void CsvLog::Write(const Runner& r) {
  if (tick_++ % every_n_ != 0) return;
  const control::RobotState& s = r.state();
  const control::Command& c = r.command();
  const control::RobotInfo& info = r.robot().info();
  const Eigen::Vector3d err =
      c.phase == control::Phase::kBalance ? Eigen::Vector3d(r.controller().com_target() - s.p_WCom)
                                          : Eigen::Vector3d::Zero();
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "{:.4f},{}", s.time, control::ToString(c.phase));
  for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", s.p_WCom(k));
  for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", err(k));
  for (int k = 0; k < 6; ++k) fmt::format_to(out, ",{:.6g}", c.wrench_desired(k));
  // the capture-point law's centre of pressure; empty without it
  if (c.phase == control::Phase::kBalance && r.controller().preset().capture_point) {
    fmt::format_to(out, ",{:.6g},{:.6g}", c.cop_command.x(), c.cop_command.y());
  } else {
    fmt::format_to(out, ",,");
  }
  for (Eigen::Index k = 0; k < c.distribution.wrenches.size(); ++k) {
    fmt::format_to(out, ",{:.6g}", c.distribution.wrenches(k));
  }
  for (Eigen::Index k = 0; k < r.measured_wrenches().size(); ++k) {
    fmt::format_to(out, ",{:.6g}", r.measured_wrenches()(k));
  }
  for (int k = 0; k < info.nu; ++k) fmt::format_to(out, ",{:.6g}", c.ctrl(k) * info.gear(k));
  fmt::format_to(out, ",{},{},{},{},{:.6g},{:.6g}", c.saturated, control::ToString(c.status),
                 qp::ToString(c.distribution.qp_status), c.distribution.qp_iterations,
                 c.distribution.force_residual, c.distribution.moment_residual);
  if (timing_) fmt::format_to(out, ",{:.2f}", c.compute_us);
  for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", r.push_force()(k));
  for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", r.push_torque()(k));
  // where each foot is: its contact frame's origin (W, m)
  for (const control::ContactState& f : s.contacts) {
    for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", f.p_WC(k));
  }
  // the base's orientation error: the rotation (W, angle x axis, rad) taking it to its target
  Eigen::Vector3d base_err = Eigen::Vector3d::Zero();
  if (c.phase == control::Phase::kBalance) {
    const Eigen::AngleAxisd e(r.controller().targets().q_WB * s.q_WB.conjugate());
    base_err = e.angle() * e.axis();
  }
  for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", base_err(k));
  // where each foot is sent (its held position plus the schedule's offset, W, m) and its
  // frame's rotation from the held orientation (W, angle x axis, rad): a swing's tracking.
  // Empty before balancing, when nothing is held yet.
  const control::BalanceController& controller = r.controller();
  if (c.phase != control::Phase::kBalance) {
    for (size_t i = 0; i < 6 * s.contacts.size(); ++i) b.push_back(',');
    b.push_back('\n');
    out_.Write(std::string_view(b.data(), b.size()));
    return;
  }
  for (size_t i = 0; i < s.contacts.size(); ++i) {
    const int ci = static_cast<int>(i);
    const Eigen::Vector3d ref =
        controller.foot_hold_position(ci) + controller.foot_reference(ci).offset;
    for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", ref(k));
  }
  for (size_t i = 0; i < s.contacts.size(); ++i) {
    const Eigen::AngleAxisd e(s.contacts[i].R_WC *
                              controller.foot_hold_orientation(static_cast<int>(i)).transpose());
    for (int k = 0; k < 3; ++k) fmt::format_to(out, ",{:.6g}", e.angle() * e.axis()(k));
  }
  b.push_back('\n');
  out_.Write(std::string_view(b.data(), b.size()));
}

}  // namespace poise::sim
