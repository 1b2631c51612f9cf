#include "poise/viewer/hud.h"

#include <algorithm>

#include <fmt/format.h>

#include "poise/qp/dense_qp.h"

namespace poise::viewer {

TextBlock StatusText(const sim::Runner& runner, const sim::BalancePicture& pic,
                     const SessionStatus& session) {
  const control::Command& cmd = runner.command();
  const control::Preset& preset = runner.controller().preset();
  TextBlock t;
  auto row = [&t](const std::string& title, const std::string& value) {
    t.titles += title + "\n";
    t.values += value + "\n";
  };
  row("preset", preset.name);
  std::string time = fmt::format("{:.2f} s", runner.data()->time);
  if (session.paused) time += "  (paused)";
  row("time", time);
  if (session.interactive) {
    row("speed", fmt::format("{:.2f}x real time (slow motion {:g}x)", session.real_time_factor,
                             session.slow_motion));
  }
  row("phase", control::ToString(cmd.phase));
  row("COM error", fmt::format("{:.1f} mm", 1e3 * pic.com_error.norm()));
  const std::string solver =
      preset.distribution.method == control::Distribution::kPseudoInverse
          ? std::string("pinv")
          : fmt::format("{}, {} it", qp::ToString(cmd.distribution.qp_status),
                        cmd.distribution.qp_iterations);
  row("solver", fmt::format("{} ({}), {:.1f} us", control::ToString(cmd.status), solver,
                            cmd.compute_us));
  row("saturated", fmt::format("{} of {} actuators", cmd.saturated, runner.robot().info().nu));
  // the stepper: the foot in the air and where it lands, or the steps taken
  const sim::StepPicture& step = pic.step;
  if (step.in_air) {
    row(fmt::format("step {}", step.steps),
        fmt::format("{} foot in the air, landing in {:.2f} s at ({:.2f}, {:.2f}) m",
                    runner.robot().info().contacts[static_cast<size_t>(step.swing_foot)].name,
                    std::max(step.touchdown - runner.data()->time, 0.0), step.target.p_WC.x(),
                    step.target.p_WC.y()));
  } else if (step.steps > 0) {
    row("steps", fmt::format("{} (the last {:.2f} m long)", step.steps, step.last_length));
  }
  if (session.perturbation_force > 0) {
    row("mouse force", fmt::format("{:.1f} N", session.perturbation_force));
  }
  if (t.titles.size()) t.titles.pop_back();
  if (t.values.size()) t.values.pop_back();
  return t;
}

const std::vector<KeyHelp>& KeyList() {
  // few enough rows to fit a 720-pixel frame at the 150% font (33 pixels a row)
  static const std::vector<KeyHelp> keys = {
      {"F1 or H", "show / hide this help"},
      {"Space", "pause / run"},
      {"N", "one step (paused)"},
      {"Backspace", "reset to the start"},
      {"- / =", "slower / faster (slow motion)"},
      {"Arrows", "push at the COM along -x/+x (left/right), +y/-y (up/down)"},
      {"1 .. 9 / P", "the robot's n-th preset / the next preset"},
      {"C / S", "COM and its ground projection / support polygon"},
      {"F / O", "contact forces (blue planned, orange measured) / CoPs"},
      {"X", "capture point and commanded CoP"},
      {"L", "steps (cyan): landing sole, swing path, step reach; footprints"},
      {"G / T", "live figures / status text"},
      {"V", "camera: track the robot / free"},
      {"Left / right drag", "orbit / pan (Shift: horizontal)"},
      {"Scroll / middle drag", "zoom"},
      {"Ctrl + right drag", "pull the body under the mouse (Shift: horizontal)"},
      {"Ctrl + left drag", "twist the body under the mouse"},
      {"Q or Esc", "quit"},
  };
  return keys;
}

std::vector<TextBlock> HelpText() {
  // half the keys in each block keeps both columns of both under mjMAXOVERLAY
  const std::vector<KeyHelp>& keys = KeyList();
  const size_t half = (keys.size() + 1) / 2;
  std::vector<TextBlock> blocks(2);
  for (size_t i = 0; i < keys.size(); ++i) {
    TextBlock& t = blocks[i < half ? 0 : 1];
    t.titles += std::string(keys[i].key) + "\n";
    t.values += std::string(keys[i].action) + "\n";
  }
  for (TextBlock& t : blocks) {
    if (!t.titles.empty()) t.titles.pop_back();
    if (!t.values.empty()) t.values.pop_back();
  }
  return blocks;
}

}  // namespace poise::viewer
