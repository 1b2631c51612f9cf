#pragma once
// The one-foot contact schedule (sim/stance_schedule.h) applied tick by tick: which feet
// carry load and how much (RobotState::ContactState active and max_normal_force), where
// the COM goes (the controller's COM offset) and where the other feet go (their foot
// references).
//
// The COM shift is captured at the first scheduled tick on which the controller balances:
// the horizontal vector from its captured COM target to the stance sole's centre (W, m).
// Until then, and without a schedule, every foot is a contact with no load limit, the COM
// offset is zero and the foot references are the captured poses. The other feet's load
// limit is load_share times the weight m g (N, infinite at a share of 1).
//
// With stepping enabled (EnableStepping) it runs the steps of sim/step_planner.h instead,
// through the same load limits, foot references and COM offset: the swing foot's limit
// ramps down, it swings as a lifted foot with a moving reference, lands and is loaded again.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/control/balance_controller.h"
#include "poise/control/robot_state.h"
#include "poise/control/stepping.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/stance_schedule.h"
#include "poise/sim/step_planner.h"

namespace poise::sim {


// The steps a run records (steps()) without allocating: room for this many is reserved when
// stepping is enabled (a contact's name is copied into its record: names of up to 15
// characters, the small-string size, take no heap either).
inline constexpr size_t kRecordedStepsReserved = 256;

class ContactScheduler {
 public:
  // For a robot with these contacts; its controller's settle phase lasts settle_duration
  // s. An empty schedule.foot means no schedule. Otherwise validates the schedule, resolves
  // its start (ResolveStart) and finds its stance foot by contact name; throws
  // std::invalid_argument naming the bad field or the unknown foot (with the known ones).
  ContactScheduler(const control::RobotInfo& info, double settle_duration, OneFootStance schedule);

  // Back to double support before the schedule: every foot planted, the shift to be
  // captured again, the controller's COM offset and foot references cleared.
  void Reset(control::BalanceController* controller);
  // This tick's part of the schedule at state->time: sets the other contacts' active flag
  // and load limit in *state, and the COM offset and the other feet's references in
  // *controller (its targets captured when it balances). Does nothing without a schedule.
  // Does not allocate.
  // push_estimate: the push observer's horizontal force of the last tick (W, N), for the
  // step target.
  void Apply(control::RobotState* state, control::BalanceController* controller,
             const Eigen::Vector2d& push_estimate = Eigen::Vector2d::Zero());

  // Steps with these parameters for a robot with this (shortest) leg and standing COM height
  // (m), the capture point judged against the soles shrunk by sole_margin (the preset's).
  // While it steps, the COM target is lowered by crouch x com_height (accelerating at most
  // kCrouchAccelShare of g, and back up once at rest), and the steps stay within kReachShare of
  // the leg's StepReach at that lower height. Throws std::invalid_argument unless the robot
  // has exactly two contacts (feet) and no one-foot schedule, or when that reach is not
  // finite and positive.
  void EnableStepping(const control::SteppingParams& params, const control::LegGeometry& leg,
                      double com_height, double sole_margin);
  bool stepping_enabled() const { return stepping_; }
  // The steps' reach (m, between the sole centres) and the COM's drop while stepping (m).
  double step_reach() const { return reach_; }
  double crouch_drop() const { return drop_; }
  // The steps taken since the last Reset().
  const std::vector<StepRecord>& steps() const { return steps_; }
  // The swing of a step in the air (valid while swinging()).
  bool swinging() const { return phase_ == StepPhase::kSwing; }
  const SwingPlan& swing() const { return swing_plan_; }
  int swing_contact() const { return swing_contact_; }

  // The schedule with its start resolved.
  const OneFootStance& schedule() const { return schedule_; }
  // The stance contact's index, or -1 without a schedule.
  int stance_contact() const { return stance_contact_; }
  // (m) whether each foot is kept on the ground by the schedule at the last tick.
  const std::vector<bool>& planted() const { return planted_; }
  // Whether the COM shift has been captured, and the shift (W, m: x, y).
  bool shift_captured() const { return shift_captured_; }
  const Eigen::Vector2d& stance_shift() const { return stance_shift_; }
  // The other feet's reference of the last tick (their captured pose plus the rise).
  const control::FootReference& swing_reference() const { return swing_reference_; }

 private:
  OneFootStance schedule_;
  int stance_contact_ = -1;
  double weight_ = 0;          // m g, N
  std::vector<bool> planted_;  // (m)
  bool shift_captured_ = false;
  Eigen::Vector2d stance_shift_ = Eigen::Vector2d::Zero();
  control::FootReference swing_reference_;

  // stepping
  enum class StepPhase { kStanding, kUnload, kSwing, kLoad };
  void ApplyStep(control::RobotState* state, control::BalanceController* controller,
                 const Eigen::Vector2d& push_estimate);
  // The swing foot touches down with the capture point at xi.
  void Land(control::RobotState* state, control::BalanceController* controller,
            const Eigen::Vector2d& xi);
  // The convex hull of both soles (SoleOf) into hull_.
  void HullOfSoles(const control::RobotState& state);
  // Sole i in the plane, shrunk by the sole margin.
  SoleRect SoleOf(const control::RobotState& state, int i) const;
  // The foot that must step now with the capture point at xi, or -1: the foot xi is out of
  // one leg's reach of (beyond the standing stance), or, with xi outside the polygon of both
  // soles, ChooseSwingFoot's.
  // (w: the pendulum's frequency, 1/s; push_offset: PredictCapturePoint's.) While xi is
  // still inside the polygon (within the trigger band), only a step that StepCanCatch.
  int FootToStep(const control::RobotState& state, const Eigen::Vector2d& xi, double w,
                 const Eigen::Vector2d& push_offset);
  // Where foot `swing` would land, stepping now and touching down in dt (s): the capture
  // point predicted then (into *predicted) with the centre of pressure on the other sole,
  // moved to StepTarget's allowed region; for the closing step (the last one max_steps
  // allows), farther on, to leave the capture point kAimMarginShare inside the new polygon.
  Eigen::Vector2d AimOf(const control::RobotState& state, int swing, const Eigen::Vector2d& xi,
                        double w, const Eigen::Vector2d& push_offset, double dt, bool closing,
                        Eigen::Vector2d* predicted) const;
  // How long (s) foot `swing`'s swing takes when it lifts off in `to_lift_off` (s) and lands
  // where AimOf puts it (into *target, with the capture point predicted halfway through the
  // load ramp into *predicted): SwingTime of its travel, a fixed point (kSwingTimePasses).
  double PlanSwingTime(const control::RobotState& state, int swing, const Eigen::Vector2d& xi,
                       double w, const Eigen::Vector2d& push_offset, double to_lift_off,
                       bool closing, Eigen::Vector2d* target, Eigen::Vector2d* predicted) const;
  // Whether a step of foot `swing` started now leaves the capture point predicted at its
  // touchdown inside the polygon of the landed sole and the stance sole.
  bool StepCanCatch(const control::RobotState& state, int swing, const Eigen::Vector2d& xi,
                    double w, const Eigen::Vector2d& push_offset) const;
  bool stepping_ = false;
  control::SteppingParams step_params_;
  double reach_ = 0;
  double drop_ = 0;                     // m, the COM target's drop while stepping
  double hip_height_ = 0;               // m, the leg's (LegGeometry)
  double leg_length_ = 0;               // m, PlannedLegLength: the stretch a step accepts
  Eigen::Vector2d hip_offset_[2];       // m, W: each foot from the COM when balancing began
  SmoothFollower relax_[2];             // m, W: com_shift_ moving on to the feet's midpoint
  double relax_speed_ = 0;              // m/s, its bound (kComRelaxSpeedShare)
  double relax_accel_ = 0;              // m/s^2 (kComRelaxAccelShare)
  SmoothFollower crouch_;               // m, the COM offset's height part now (<= 0)
  double last_time_ = 0;                // s, the last tick's time
  Eigen::Vector2d com_shift_ = Eigen::Vector2d::Zero();  // m, W: the feet's midpoint's move
  std::vector<std::string> contact_names_;
  std::vector<math::SoleLimits> soles_;
  double mass_ = 0, gravity_ = 9.81;
  double sole_margin_ = 1;
  StepPhase phase_ = StepPhase::kStanding;
  double phase_start_ = 0;
  int swing_contact_ = -1;
  int steps_since_rest_ = 0;
  double min_separation_ = 0;          // m, the feet's distance when balancing began
  Eigen::Vector2d feet_mid0_ = Eigen::Vector2d::Zero();  // their midpoint then, W
  bool feet_captured_ = false;
  SwingPlan swing_plan_;
  std::vector<StepRecord> steps_;
  mutable std::vector<Eigen::Vector2d> corners_, hull_;  // scratch, reserved
};

// Enables stepping on *scheduler when the preset steps (its SteppingParams, the robot's
// shortest leg and standing COM height, the preset's sole margin); nothing when it does not.
// Throws std::invalid_argument naming the preset when it steps and a one-foot schedule is
// set too (with_one_foot), or when the robot's legs have no hip pitch joint to step with.
void EnablePresetStepping(const control::Preset& preset, const mujoco::Robot& robot,
                          bool with_one_foot, ContactScheduler* scheduler);

}  // namespace poise::sim
