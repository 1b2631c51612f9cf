#pragma once
// Live figures drawn with MuJoCo's mjr_figure: the COM error (x, y, z, mm) and each foot's
// planned and measured vertical contact force (N) over the last seconds.

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "poise/sim/balance_picture.h"

namespace poise::viewer {

class LiveFigures {
 public:
  // feet: the contact names, in the robot's contact order; each gets a planned and a
  // measured line.
  explicit LiveFigures(const std::vector<std::string>& feet);

  // Appends one sample at sim time t; keeps the last kPoints.
  void Add(double t, const sim::BalancePicture& pic);
  // Forgets every sample (after a reset).
  void Clear();
  // Draws both figures stacked in the viewport (needs the GL context current).
  void Draw(const mjrRect& viewport, const mjrContext& con);

  static constexpr int kPoints = 300;  // samples kept per line (10 s at 30 frames/s)

 private:
  void Append(mjvFigure* fig, int line, float x, float y);
  std::unique_ptr<mjvFigure> com_;     // mjvFigure is ~800 kB: on the heap
  std::unique_ptr<mjvFigure> forces_;
  int feet_ = 0;
};

}  // namespace poise::viewer
