#pragma once
// The text drawn over the scene: a status block (preset, time, speed, COM error, solver,
// saturation) and the help block listing every key. Two columns each, as mjr_overlay takes
// them: titles and values, one line per '\n'.

#include <string>
#include <vector>

#include "poise/sim/balance_picture.h"
#include "poise/sim/runner.h"

namespace poise::viewer {

struct TextBlock {
  std::string titles;
  std::string values;
};

// What the viewer (not the runner) knows about the session.
struct SessionStatus {
  bool interactive = false;     // a window (speed and pause lines) rather than a recording
  double real_time_factor = 1;  // sim time / wall time over the last second
  double slow_motion = 1;       // wall seconds per sim second requested
  bool paused = false;
  double perturbation_force = 0;  // N, the mouse drag's force now (0: none)
};

TextBlock StatusText(const sim::Runner& runner, const sim::BalancePicture& pic,
                     const SessionStatus& session);

// One key and what it does, for the help overlay and docs/viewer.md.
struct KeyHelp {
  const char* key;
  const char* action;
};
const std::vector<KeyHelp>& KeyList();
// The key list as text blocks in order, each column of each under mjMAXOVERLAY (500)
// characters, the most mjr_overlay draws of one column: the first goes top left, the
// second bottom left.
std::vector<TextBlock> HelpText();

}  // namespace poise::viewer
