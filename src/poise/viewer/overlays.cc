#include "poise/viewer/overlays.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "poise/sim/push.h"

namespace poise::viewer {

namespace {

// a fresh decor geom at the end of the scene, or null when the buffer is full
mjvGeom* NewGeom(mjvScene* scn, const float rgba[4]) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, mjGEOM_SPHERE, nullptr, nullptr, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.3f;  // readable in the shade
  return g;
}

void Sphere(mjvScene* scn, const Eigen::Vector3d& p, double radius, const float rgba[4]) {
  mjvGeom* g = NewGeom(scn, rgba);
  if (!g) return;
  const mjtNum size[3] = {radius, radius, radius};
  const mjtNum pos[3] = {p.x(), p.y(), p.z()};
  mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.3f;
}

// a flat disc lying on the ground plane
void Disc(mjvScene* scn, const Eigen::Vector3d& p, double radius, const float rgba[4]) {
  mjvGeom* g = NewGeom(scn, rgba);
  if (!g) return;
  const mjtNum size[3] = {radius, radius, 0.001};
  const mjtNum pos[3] = {p.x(), p.y(), p.z()};
  mjv_initGeom(g, mjGEOM_CYLINDER, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.3f;
}

void Connector(mjvScene* scn, int type, double width, const Eigen::Vector3d& a,
               const Eigen::Vector3d& b, const float rgba[4]) {
  if ((b - a).norm() < 1e-6) return;  // a connector of no length has no direction
  mjvGeom* g = NewGeom(scn, rgba);
  if (!g) return;
  mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
}

// a sole's rectangle at its pose: a flat translucent box (filled) or four thin edges
void Sole(mjvScene* scn, const sim::SolePicture& sole, double z_lift, bool filled,
          const float rgba[4]) {
  const double c = std::cos(sole.yaw), s = std::sin(sole.yaw);
  const Eigen::Vector3d p = sole.p_WC + Eigen::Vector3d(0, 0, z_lift);
  if (filled) {
    mjvGeom* g = NewGeom(scn, rgba);
    if (!g) return;
    const mjtNum size[3] = {sole.half_length, sole.half_width, 0.001};
    const mjtNum pos[3] = {p.x(), p.y(), p.z()};
    const mjtNum mat[9] = {c, -s, 0, s, c, 0, 0, 0, 1};  // yaw about z, row-major
    mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba);
    g->category = mjCAT_DECOR;
    g->emission = 0.3f;
    return;
  }
  const Eigen::Vector3d x(c * sole.half_length, s * sole.half_length, 0);
  const Eigen::Vector3d y(-s * sole.half_width, c * sole.half_width, 0);
  const Eigen::Vector3d corners[4] = {p + x + y, p - x + y, p - x - y, p + x - y};
  for (int i = 0; i < 4; ++i) {
    Connector(scn, mjGEOM_CAPSULE, 0.002, corners[i], corners[(i + 1) % 4], rgba);
  }
}

// a thin circle outline on the ground: kCircleSegments chords
constexpr int kCircleSegments = 48;  // chords 6.5% of the radius long: round to the eye
void Circle(mjvScene* scn, const Eigen::Vector3d& centre, double radius, const float rgba[4]) {
  for (int k = 0; k < kCircleSegments; ++k) {
    const double a0 = 2 * M_PI * k / kCircleSegments, a1 = 2 * M_PI * (k + 1) / kCircleSegments;
    Connector(scn, mjGEOM_CAPSULE, 0.002,
              centre + radius * Eigen::Vector3d(std::cos(a0), std::sin(a0), 0),
              centre + radius * Eigen::Vector3d(std::cos(a1), std::sin(a1), 0), rgba);
  }
}

// the step plan: the step reach around the stance foot, the swing path, the landing sole
// (translucent), and the soles where the steps landed (outlines, fainter)
void StepOverlay(const sim::StepPicture& step, double lift, mjvScene* scn) {
  const float faint[4] = {kStepRgba[0], kStepRgba[1], kStepRgba[2], 0.5f};
  for (const sim::SolePicture& print : step.footprints) Sole(scn, print, lift, false, faint);
  if (!step.in_air) return;
  if (step.reach > 0) {
    Circle(scn, step.p_WReachCentre + Eigen::Vector3d(0, 0, lift), step.reach, kStepRgba);
  }
  for (size_t k = 1; k < step.path.size(); ++k) {
    Connector(scn, mjGEOM_CAPSULE, 0.003, step.path[k - 1], step.path[k], kStepRgba);
  }
  const float translucent[4] = {kStepRgba[0], kStepRgba[1], kStepRgba[2], 0.35f};
  Sole(scn, step.target, 2 * lift, true, translucent);
}

}  // namespace

void HideOverlays(const std::string& list, OverlayFlags* flags) {
  // every item, the empty ones too ("com," is a typo, not "com")
  for (const std::string& name : sim::SplitFields(list, ',')) {
    if (name.empty()) {
      throw std::invalid_argument("--hide '" + list + "': an empty item in the list");
    }
    if (name == "com") flags->com = false;
    else if (name == "polygon") flags->support_polygon = false;
    else if (name == "forces") flags->forces = false;
    else if (name == "cop") flags->cop = false;
    else if (name == "capture") flags->capture_point = false;
    else if (name == "step") flags->step = false;
    else if (name == "text") flags->text = false;
    else if (name == "figures") flags->figures = false;
    else {
      throw std::invalid_argument("--hide '" + name +
                                  "': not one of com, polygon, forces, cop, capture, step, text, "
                                  "figures");
    }
  }
}

void AddBalanceOverlays(const sim::BalancePicture& pic, const OverlayFlags& flags,
                        mjvScene* scn) {
  // lifted off the floor so the floor does not hide them
  const Eigen::Vector3d lift(0, 0, 0.002);
  if (flags.com) {
    Sphere(scn, pic.p_WCom, 0.018, kComRgba);
    Disc(scn, pic.p_WComGround + lift, 0.014, kComRgba);
    Connector(scn, mjGEOM_CAPSULE, 0.002, pic.p_WComGround + lift, pic.p_WCom, kComRgba);
  }
  if (flags.support_polygon) {
    const size_t n = pic.support_polygon.size();
    for (size_t i = 0; i < n && n >= 2; ++i) {
      const Eigen::Vector2d& a = pic.support_polygon[i];
      const Eigen::Vector2d& b = pic.support_polygon[(i + 1) % n];
      Connector(scn, mjGEOM_CAPSULE, 0.0025, Eigen::Vector3d(a.x(), a.y(), pic.ground_z) + lift,
                Eigen::Vector3d(b.x(), b.y(), pic.ground_z) + lift, kPolygonRgba);
    }
  }
  for (const sim::FootPicture& foot : pic.feet) {
    // measured force from the centre of pressure, planned from the sole centre: where the
    // plan and MuJoCo agree the thin orange arrow runs inside the wide blue one
    const Eigen::Vector3d origin = foot.has_cop ? foot.p_WCop : foot.p_WC;
    if (flags.forces) {
      Connector(scn, mjGEOM_ARROW, 0.012, foot.p_WC + lift,
                foot.p_WC + lift + kForceScale * foot.f_planned_W, kPlannedRgba);
      if (foot.in_contact) {
        Connector(scn, mjGEOM_ARROW, 0.006, origin + lift,
                  origin + lift + kForceScale * foot.f_measured_W, kMeasuredRgba);
      }
    }
    if (flags.cop && foot.has_cop) Disc(scn, foot.p_WCop + 2 * lift, 0.008, kCopRgba);
  }
  if (flags.capture_point && pic.has_capture_point) {
    Sphere(scn, pic.p_WCapture + Eigen::Vector3d(0, 0, 0.01), 0.01, kCaptureRgba);
    const float command_rgba[4] = {kCaptureRgba[0], kCaptureRgba[1], kCaptureRgba[2], 0.5f};
    Disc(scn, pic.p_WCopCommand + lift, 0.011, command_rgba);
  }
  if (flags.step && pic.step.stepping) StepOverlay(pic.step, lift.z(), scn);
}

}  // namespace poise::viewer
