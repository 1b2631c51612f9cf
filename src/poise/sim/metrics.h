#pragma once
// What a run is judged by: falls, COM error, recovery after pushes, feet that slip.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "poise/sim/push.h"
#include "poise/sim/stance_schedule.h"
#include "poise/sim/step_planner.h"

namespace poise::sim {

// A fall: the base below height_ratio of its standing height, or tilted past max_tilt.
struct FallCriteria {
  double height_ratio = 0.6;
  double max_tilt_deg = 45.0;
};

// Recovered: the COM back within com_error of its target and the base within tilt_deg of
// its target orientation, from some time after the last push's end to the end of the run.
struct RecoveryCriteria {
  double com_error = 0.02;   // m
  double tilt_deg = 5.0;     // degrees
};

struct RunSummary {
  std::string robot;
  std::string preset;
  double sim_time = 0;            // s simulated
  int ticks = 0;
  bool fell = false;
  double fall_time = -1;          // s, or -1
  double max_com_error = 0;       // m, while balancing
  double final_com_error = 0;     // m, at the end
  double final_com_speed = 0;     // m/s, horizontal, at the end
  // m, how far the capture point lies inside the polygon of the soles touching the ground at
  // the end (negative: outside; -inf when no sole touches)
  double final_capture_margin = 0;
  double max_tilt_deg = 0;        // base tilt from its target, while balancing
  bool recovered = false;         // see RecoveryCriteria (true with no pushes if it stands)
  double recovery_time = -1;      // s after the last push's end, or -1
  double max_foot_slip = 0;       // m, horizontal displacement of a planted contact frame since
                                  // balancing began or since it last touched down (a foot put
                                  // down counts from where the ground first bears it)
  double max_foot_lift = 0;       // m, rise of a contact frame since balancing began (feet
                                  // on the ground only: a foot a schedule lifts is not counted)
  double max_lifted_rise = 0;     // m, the highest rise of a foot a schedule lifted
  int solver_failures = 0;        // ticks whose distribution failed
  int invalid_states = 0;         // ticks with a non-finite state
  int saturated_ticks = 0;        // ticks with at least one actuator clamped
  double max_force_residual = 0;  // N, |f_d - G F_c| while balancing
  double max_cone_violation = 0;  // largest violation of a sole's physical wrench cone by a
                                  // planned contact wrench (row units: N, N m), while balancing
  double mean_compute_us = 0;     // controller time per tick
  double max_compute_us = 0;
  int mujoco_warnings = 0;        // MuJoCo's own warning counters summed
  // s: when MuJoCo reset its data (it does so after an instability, and simulated time goes
  // back to 0) or the state stopped being finite; the run stopped there. -1: never
  double simulation_reset_time = -1;
  int leg_contact_ticks = 0;      // ticks with a contact between two legs (Robot::LegContacts)
  // ticks with a swinging foot on the ground (kTouchShare) while its reference is more than
  // kScuffRiseShare of the step height up: the swing scuffs
  int swing_scuff_ticks = 0;
  std::vector<Push> pushes;
  std::string faults;         // the simulated world's faults (sim::ToString), "" for none
  OneFootStance one_foot;     // the one-foot stance, its start resolved; foot "": none
  std::vector<StepRecord> steps;  // the steps a stepping preset took
  FallCriteria fall_criteria;
  RecoveryCriteria recovery_criteria;
};

// A foot touches the ground once the simulator's contact force on it bears this share of the
// robot's weight: a foot a step puts down while it still hovers (its swing's end reached, its
// tracking behind) moves on through the air, and that is no slip. 1%: a few contact points'
// first touch, above the force noise of a foot in the air (0).
inline constexpr double kTouchShare = 0.01;

// A swinging foot on the ground while its reference rises more than this share of the step
// height above the line from lift-off to landing scuffs (RunSummary::swing_scuff_ticks): the
// swing's middle, away from the lift-off and the landing, where a sole a little turned may
// meet the ground a few millimetres early.
inline constexpr double kScuffRiseShare = 0.5;

// Accumulates a RunSummary tick by tick.
class MetricsTracker {
 public:
  void Reset(const std::string& robot, const std::string& preset, const FallCriteria& fall,
             const RecoveryCriteria& recovery, const std::vector<Push>& pushes,
             double standing_base_height);

  struct Tick {
    double time;
    bool balancing;
    Eigen::Vector3d com_error;             // target - current, m
    double tilt_from_target_deg;           // base orientation error
    double tilt_from_vertical_deg;         // for the fall test
    double base_height;                    // m
    const std::vector<Eigen::Vector3d>* contact_positions;  // (m) contact frame origins
    // (m) feet meant to be on the ground (a lifted foot's rise and travel is no slip); null:
    // every foot
    const std::vector<bool>* planted = nullptr;
    // (m) feet the ground bears at this tick (kTouchShare); null: every planted foot
    const std::vector<bool>* touching = nullptr;
    bool solver_failed;
    bool invalid_state;
    int saturated;
    double force_residual;
    double cone_violation;
    double compute_us;
  };
  void Add(const Tick& tick);
  void SetMujocoWarnings(int n) { summary_.mujoco_warnings = n; }

  bool fell() const { return summary_.fell; }
  RunSummary Summary() const;

 private:
  RunSummary summary_;
  double standing_height_ = 0;
  double last_push_end_ = 0;
  double last_unrecovered_time_ = -1;  // latest tick after the pushes that was not recovered
  bool started_ = false;
  std::vector<Eigen::Vector3d> contact_start_;  // where each planted foot touched down
  std::vector<bool> was_planted_;
  std::vector<bool> awaiting_touch_;  // put down, not yet borne by the ground
  double compute_sum_ = 0;
  int balance_ticks_ = 0;
};

// The summary as a JSON text (2-space indented) and as a few human-readable lines.
std::string ToJson(const RunSummary& s);
std::string ToText(const RunSummary& s);

}  // namespace poise::sim
