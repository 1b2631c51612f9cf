#include "poise/api/studies.h"

#include "poise/api/robot_model.h"
#include "poise/sim/faults.h"
#include "poise/sim/push.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/runner.h"
#include "poise/sim/stance_schedule.h"

namespace poise {

namespace {

sim::Faults ParseFaults(const std::vector<std::string>& specs) {
  sim::Faults faults;
  for (const std::string& s : specs) sim::ParseFault(s, &faults);
  return faults;
}

}  // namespace

std::string RunSummaryJson(const Robot& robot, const RunRequest& request) {
  const std::shared_ptr<const detail::RobotModel> model = detail::ModelOf(robot);
  sim::RunOptions options;
  options.duration = request.duration;
  for (const std::string& p : request.pushes) options.pushes.push_back(sim::ParsePush(p));
  if (!request.one_foot.empty()) options.one_foot = sim::ParseOneFootStance(request.one_foot);
  options.faults = ParseFaults(request.faults);
  sim::Runner runner(model->robot, model->presets.Find(request.preset), options);
  return sim::ToJson(runner.Run());
}

std::string PushLimitJson(const Robot& robot, const PushLimitRequest& request) {
  const std::shared_ptr<const detail::RobotModel> model = detail::ModelOf(robot);
  sim::PushTrial trial;
  trial.kind = sim::ParsePushKind(request.kind);
  trial.direction = sim::ParseDirection(request.direction);
  trial.duration = sim::ParseDuration(request.duration);
  trial.faults = ParseFaults(request.faults);
  return sim::ToJson(sim::MeasurePushLimit(model->robot, model->presets.Find(request.preset),
                                           trial, sim::PushLimitOptions{}));
}

}  // namespace poise
