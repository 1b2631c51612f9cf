#include "poise/viewer/camera.h"

#include <algorithm>
#include <stdexcept>

namespace poise::viewer {

CameraChoice ParseCamera(const std::string& text, const mjModel* m) {
  CameraChoice c;
  if (text == "track") return c;
  if (text == "fixed") {
    c.kind = CameraChoice::Kind::kFixed;
    return c;
  }
  const int id = mj_name2id(m, mjOBJ_CAMERA, text.c_str());
  if (id < 0) {
    std::string names;
    for (int i = 0; i < m->ncam; ++i) names += std::string(", ") + (m->names + m->name_camadr[i]);
    throw std::invalid_argument("--camera '" + text + "': not track, fixed or a camera of the model" +
                                (names.empty() ? " (it has none)" : " (it has" + names.substr(1) + ")"));
  }
  c.kind = CameraChoice::Kind::kModel;
  c.model_camera = id;
  return c;
}

void InitCamera(const CameraChoice& choice, const sim::Runner& runner, mjvCamera* cam) {
  mjv_defaultCamera(cam);
  const mjData* d = runner.data();
  const int base = runner.robot().base_body();
  const double com_height = std::max(d->subtree_com[3 * base + 2], 0.1);
  // 4 COM heights away (1.5 m for Dodo): the robot takes half the image height, its
  // force arrows and the polygon fit around it
  cam->distance = 4.0 * com_height;
  // MuJoCo's camera looks along (cos az, sin az) horizontally: 225 deg looks back at the
  // robot from its front left, so pushes along x (forward) and y (left) both read
  cam->azimuth = 225;
  cam->elevation = -18;  // a little from above, so the support polygon shows
  switch (choice.kind) {
    case CameraChoice::Kind::kTrack:
      // MuJoCo's tracking filters the look-at point towards the body: start it there
      cam->type = mjCAMERA_TRACKING;
      cam->trackbodyid = base;
      for (int k = 0; k < 3; ++k) cam->lookat[k] = d->subtree_com[3 * base + k];
      break;
    case CameraChoice::Kind::kFixed:
      cam->type = mjCAMERA_FREE;
      for (int k = 0; k < 3; ++k) cam->lookat[k] = d->subtree_com[3 * base + k];
      break;
    case CameraChoice::Kind::kModel:
      cam->type = mjCAMERA_FIXED;
      cam->fixedcamid = choice.model_camera;
      break;
  }
}

}  // namespace poise::viewer
