#include "poise/sim/contact_scheduler.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace poise::sim {

ContactScheduler::ContactScheduler(const control::RobotInfo& info, double settle_duration,
                                   OneFootStance schedule)
    : schedule_(std::move(schedule)),
      weight_(info.mass * info.gravity),
      planted_(info.contacts.size(), true) {
  if (schedule_.foot.empty()) return;
  ValidateOneFootStance(schedule_);
  // the stance foot, by contact name
  std::string known;
  for (size_t i = 0; i < info.contacts.size(); ++i) {
    if (info.contacts[i].name == schedule_.foot) stance_contact_ = static_cast<int>(i);
    known += (i ? ", " : "") + info.contacts[i].name;
  }
  if (stance_contact_ < 0) {
    throw std::invalid_argument("one-foot stance: no contact named '" + schedule_.foot +
                                "' (known: " + known + ")");
  }
  ResolveStart(settle_duration, &schedule_);
}

void ContactScheduler::Reset(control::BalanceController* controller) {
  controller->SetComOffset(Eigen::Vector3d::Zero());
  for (size_t i = 0; i < planted_.size(); ++i) {
    controller->SetFootReference(static_cast<int>(i), control::FootReference{});
    planted_[i] = true;
  }
  shift_captured_ = false;
  swing_reference_ = control::FootReference{};
}

void ContactScheduler::Apply(control::RobotState* state, control::BalanceController* controller) {
  if (stance_contact_ < 0) return;
  StanceSetpoint sp = Evaluate(schedule_, state->time);
  if (sp.scheduled && !shift_captured_ && controller->balancing()) {
    // the COM target moves over the stance sole's centre
    stance_shift_ = state->contacts[stance_contact_].p_WC.head<2>() -
                    controller->targets().p_WCom.head<2>();
    shift_captured_ = true;
  }
  if (!shift_captured_) sp = StanceSetpoint{};
  controller->SetComOffset(Eigen::Vector3d(sp.com_share * stance_shift_.x(),
                                           sp.com_share * stance_shift_.y(), 0.0));
  // the other feet: rising by the schedule's height, carrying load_share of the weight
  control::FootReference& foot = swing_reference_;
  foot.swing = sp.scheduled && shift_captured_;
  foot.offset = Eigen::Vector3d(0, 0, sp.height);
  foot.velocity = Eigen::Vector3d(0, 0, sp.height_rate);
  for (size_t i = 0; i < state->contacts.size(); ++i) {
    if (static_cast<int>(i) == stance_contact_) continue;
    control::ContactState& c = state->contacts[i];
    c.active = !sp.lifted;  // the MuJoCo adapter leaves the flag to the schedule
    c.max_normal_force =
        sp.load_share >= 1 ? std::numeric_limits<double>::infinity() : sp.load_share * weight_;
    controller->SetFootReference(static_cast<int>(i), foot);
    planted_[i] = !sp.lifted;
  }
}

}  // namespace poise::sim
