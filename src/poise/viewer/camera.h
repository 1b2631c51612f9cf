#pragma once
// Camera choices for the viewer and the recorder: track the robot, a fixed free view, or a
// camera named in the model.

#include <string>

#include <mujoco/mujoco.h>

#include "poise/sim/runner.h"

namespace poise::viewer {

struct CameraChoice {
  enum class Kind { kTrack, kFixed, kModel } kind = Kind::kTrack;
  int model_camera = -1;  // for kModel
};

// "track", "fixed" or the name of a camera in the model; throws std::invalid_argument
// "--camera '<text>': ..." otherwise.
CameraChoice ParseCamera(const std::string& text, const mjModel* m);

// Sets cam for the choice, framing the robot from its front left: the distance scales with
// the COM height, so a small robot fills the view as a large one does.
void InitCamera(const CameraChoice& choice, const sim::Runner& runner, mjvCamera* cam);

}  // namespace poise::viewer
