#include "poise/sim/contact_creep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "poise/math/push_bounds.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_geometry.h"

namespace poise::sim {

CreepMeasurement MeasureCreep(const mujoco::Robot& robot, const control::Preset& preset,
                              double share) {
  if (!(share > 0 && share <= 0.5)) {
    throw std::invalid_argument("creep load share must be in (0, 0.5] of the weight");
  }
  const mjModel* m = robot.model();
  const double weight = mj_getTotalmass(m) * std::abs(m->opt.gravity[2]);
  Push push;
  push.kind = PushKind::kForce;
  push.direction = Eigen::Vector3d::UnitX();
  push.magnitude = share * weight;
  push.start = robot.config().settle.duration + 0.5;
  push.duration = kCreepHold;
  RunOptions options;
  options.pushes = {push};
  options.duration = push.end();
  Runner runner(robot, preset, options);

  // each foot's contact frame origin when the window opens, then its horizontal travel
  const double window_start = push.end() - kCreepWindow;
  const size_t feet = robot.info().contacts.size();
  std::vector<Eigen::Vector3d> start(feet, Eigen::Vector3d::Zero());
  bool opened = false;
  const RunSummary s = runner.Run([&](const Runner& r) {
    if (opened || r.data()->time < window_start) return;
    for (size_t i = 0; i < feet; ++i) start[i] = r.state().contacts[i].p_WC;
    opened = true;
  });
  if (s.fell || !opened || s.simulation_reset_time >= 0) {
    const std::string what =
        s.simulation_reset_time >= 0
            ? fmt::format("its simulation went unstable at {:.3f} s", s.simulation_reset_time)
            : fmt::format("it fell at {:.3f} s", s.sim_time);
    throw std::runtime_error(fmt::format(
        "robot '{}' does not stand a steady push of {:.3g} N ({:.0f}% of its weight) with preset "
        "'{}': {}",
        robot.config().name, push.magnitude, 100 * share, preset.name, what));
  }
  double travel = 0;
  for (size_t i = 0; i < feet; ++i) {
    travel = std::max(travel, (runner.state().contacts[i].p_WC - start[i]).head<2>().norm());
  }
  CreepMeasurement out;
  out.load = push.magnitude;
  out.speed = travel / (runner.data()->time - window_start);
  out.per_newton = out.speed / out.load;
  return out;
}

void ReportCreep(const mujoco::Robot& robot, mujoco::RobotReport* report) {
  const control::Preset preset = FindPreset(robot, "");
  constexpr double kShare = 0.05;
  CreepMeasurement c;
  try {
    c = MeasureCreep(robot, preset, kShare);
  } catch (const std::runtime_error& e) {
    // a check's finding, not bad input: the report stands, with this as its problem
    report->problems.push_back(
        {mujoco::CheckItem::kDoesNotStand, preset.name,
         std::string(e.what()) + ": the preset's gains, the model's joint damping or its "
                                 "actuators keep it from balancing (try `poise run` and its log)"});
    return;
  }
  const SettledStance stance = MeasureSettledStance(robot, preset);
  const double bound = stance.ForceBound(Eigen::Vector3d::UnitX(), math::kSustained);
  const double slide = c.per_newton * bound * 1.0;
  report->derived.push_back(
      {"contact creep", fmt::format("{:.2f} mm/s under a steady {:.3g} N push along x ({:.0f}% of "
                                    "the weight); a push at the sustained ankle bound ({:.3g} N) "
                                    "held 1 s slides the feet {:.1f} mm",
                                    1e3 * c.speed, c.load, 100 * kShare, bound, 1e3 * slide)});
  if (slide <= kCreepNoteSlide) return;
  const mjOption& o = robot.model()->opt;
  const std::string cone = o.cone == mjCONE_PYRAMIDAL ? "pyramidal" : "elliptic";
  std::string advice;
  if (o.cone == mjCONE_PYRAMIDAL) {
    advice = "; <option cone=\"elliptic\" impratio=\"10\"/> in the model makes friction stiffer "
             "than the normal contact";
  } else if (o.impratio < 10) {
    advice = "; a larger impratio in the model's <option> makes friction stiffer";
  }
  report->notes.push_back(
      {mujoco::CheckItem::kContactCreep, "",
       fmt::format("the model's soft contacts ({} friction cone, impratio {:g}) let the feet creep "
                   "{:.2f} mm/s per 10 N of steady horizontal load: a push held 1 s at the ankle "
                   "bound slides them {:.1f} mm, part of the {:.0f} mm a push trial allows, and "
                   "more when one foot carries the load{}",
                   cone, o.impratio, 1e4 * c.per_newton, 1e3 * slide,
                   1e3 * TrialCriteria{}.max_slip, advice)});
}

}  // namespace poise::sim
