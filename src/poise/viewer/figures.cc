#include "poise/viewer/figures.h"

#include <algorithm>
#include <cstdio>

#include "poise/viewer/overlays.h"

namespace poise::viewer {

namespace {

void Style(mjvFigure* fig, const char* title) {
  mjv_defaultFigure(fig);
  std::snprintf(fig->title, sizeof(fig->title), "%s", title);
  std::snprintf(fig->xformat, sizeof(fig->xformat), "%%.1f");
  std::snprintf(fig->yformat, sizeof(fig->yformat), "%%.1f");
  std::snprintf(fig->minwidth, sizeof(fig->minwidth), "-00.0");
  fig->flg_legend = 1;
  fig->flg_extend = 1;
  fig->gridsize[0] = 3;  // few time ticks: their labels must not run into each other
  fig->gridsize[1] = 5;
  fig->linewidth = 2;
  const float pane[4] = {0.05f, 0.05f, 0.08f, 0.7f};
  std::copy(pane, pane + 4, fig->figurergba);
  fig->legendrgba[3] = 0.4f;
}

void Line(mjvFigure* fig, int line, const float* rgb, const std::string& name) {
  std::copy(rgb, rgb + 3, fig->linergb[line]);
  std::snprintf(fig->linename[line], sizeof(fig->linename[line]), "%s", name.c_str());
}

}  // namespace

LiveFigures::LiveFigures(const std::vector<std::string>& feet)
    : com_(std::make_unique<mjvFigure>()), forces_(std::make_unique<mjvFigure>()) {
  Style(com_.get(), "COM error (mm)");
  const float x[3] = {1.0f, 0.35f, 0.3f}, y[3] = {0.35f, 0.9f, 0.35f}, z[3] = {0.4f, 0.6f, 1.0f};
  Line(com_.get(), 0, x, "x");
  Line(com_.get(), 1, y, "y");
  Line(com_.get(), 2, z, "z");
  Style(forces_.get(), "vertical contact force (N)");
  feet_ = std::min(static_cast<int>(feet.size()), mjMAXLINE / 2);
  for (int i = 0; i < feet_; ++i) {
    // planned in blue, measured in orange, lighter for the second foot and on
    const float shade = 1.0f - 0.35f * static_cast<float>(i % 2);
    const float planned[3] = {kPlannedRgba[0] * shade, kPlannedRgba[1] * shade, kPlannedRgba[2] * shade};
    const float measured[3] = {kMeasuredRgba[0] * shade, kMeasuredRgba[1] * shade,
                               kMeasuredRgba[2] * shade};
    Line(forces_.get(), 2 * i, planned, feet[i] + " planned");
    Line(forces_.get(), 2 * i + 1, measured, feet[i] + " measured");
  }
}

void LiveFigures::Append(mjvFigure* fig, int line, float x, float y) {
  // the oldest point drops out when the line is full
  int& n = fig->linepnt[line];
  float* data = fig->linedata[line];
  if (n == kPoints) {
    std::copy(data + 2, data + 2 * kPoints, data);
    --n;
  }
  data[2 * n] = x;
  data[2 * n + 1] = y;
  ++n;
}

void LiveFigures::Add(double t, const sim::BalancePicture& pic) {
  const float time = static_cast<float>(t);
  for (int k = 0; k < 3; ++k) Append(com_.get(), k, time, static_cast<float>(1e3 * pic.com_error(k)));
  for (int i = 0; i < feet_; ++i) {
    const sim::FootPicture& foot = pic.feet[i];
    Append(forces_.get(), 2 * i, time, static_cast<float>(foot.f_planned_W.z()));
    Append(forces_.get(), 2 * i + 1, time, static_cast<float>(foot.f_measured_W.z()));
  }
}

void LiveFigures::Clear() {
  for (mjvFigure* fig : {com_.get(), forces_.get()}) {
    std::fill(fig->linepnt, fig->linepnt + mjMAXLINE, 0);
  }
}

void LiveFigures::Draw(const mjrRect& viewport, const mjrContext& con) {
  // two figures stacked: COM error above, contact forces below
  const int h = viewport.height / 2;
  const mjrRect bottom = {viewport.left, viewport.bottom, viewport.width, h};
  const mjrRect top = {viewport.left, viewport.bottom + h, viewport.width, viewport.height - h};
  mjr_figure(top, com_.get(), &con);
  mjr_figure(bottom, forces_.get(), &con);
}

}  // namespace poise::viewer
