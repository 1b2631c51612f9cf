#pragma once
// Draws a balance picture into a MuJoCo scene as decor geoms: the COM and its ground
// projection, the support polygon, planned and measured contact forces, each foot's centre
// of pressure, the capture point and the stepper's plan. Only drawing: the numbers come from
// sim::DescribeBalance.

#include <string>

#include <mujoco/mujoco.h>

#include "poise/sim/balance_picture.h"

namespace poise::viewer {

// Which overlays are shown (each toggled by a key in the viewer).
struct OverlayFlags {
  bool com = true;             // COM sphere, its ground projection and the line between
  bool support_polygon = true;
  bool forces = true;          // planned and measured contact forces
  bool cop = true;             // each foot's centre of pressure
  bool capture_point = true;   // capture point and the commanded CoP, where there is one
  bool step = true;            // the step plan (landing sole, swing path, step reach) and
                               // the footprints, where the preset steps
  bool text = true;            // status text
  bool figures = true;         // live figures
  bool help = false;           // the key list
  bool help_hint = true;       // "F1 help" in a corner (off in recorded videos)
};

// Turns off the overlays named in a comma-separated list: com, polygon, forces, cop,
// capture, step, text, figures. Throws std::invalid_argument "--hide '<name>': ..." for others,
// and for an empty item ("com,").
void HideOverlays(const std::string& list, OverlayFlags* flags);

// Arrow length per newton of contact force, m/N: Dodo's 39 N weight split over two feet
// gives arrows of about 0.16 m, a third of its height.
inline constexpr double kForceScale = 0.008;

// Colours (RGBA) shared with the legend in the status text.
inline constexpr float kPlannedRgba[4] = {0.2f, 0.6f, 1.0f, 0.55f};   // blue, translucent
inline constexpr float kMeasuredRgba[4] = {1.0f, 0.55f, 0.1f, 1.0f};  // orange
inline constexpr float kComRgba[4] = {0.9f, 0.1f, 0.1f, 1.0f};        // red
inline constexpr float kPolygonRgba[4] = {0.2f, 0.9f, 0.3f, 1.0f};    // green
inline constexpr float kCopRgba[4] = {1.0f, 0.9f, 0.1f, 1.0f};        // yellow
inline constexpr float kCaptureRgba[4] = {0.9f, 0.2f, 0.9f, 1.0f};    // magenta
inline constexpr float kStepRgba[4] = {0.1f, 0.85f, 0.85f, 1.0f};     // cyan

// Appends the overlays to scn (after mjv_updateScene); stops quietly when the scene's geom
// buffer is full.
void AddBalanceOverlays(const sim::BalancePicture& pic, const OverlayFlags& flags, mjvScene* scn);

}  // namespace poise::viewer
