#include "poise/viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "poise/sim/balance_picture.h"
#include "poise/viewer/png_writer.h"
#include "poise/viewer/render_error.h"
#include "poise/viewer/scene_renderer.h"
#include "poise/viewer/window.h"

namespace poise::viewer {

namespace {

// a scripted frame advances the simulation by this much (s) at slow motion 1
constexpr double kScriptFrame = 1.0 / 60.0;
// a frame of real time never advances more than this (s): after a stall (window moved,
// machine busy) the simulation slows down instead of jumping
constexpr double kMaxFrameWall = 1.0 / 15.0;
// the arrow keys' push duration (s), the ankle-strategy bound's reference duration
constexpr double kKeyPushDuration = 0.1;

// The session: everything the callbacks change. One per window, reached through GLFW's
// user pointer.
class Session {
 public:
  Session(sim::Runner& runner, const ViewOptions& o, Window& window)
      : runner_(runner), options_(o), window_(window),
        renderer_(runner, o.width, o.height, FontScaleFor(o.height)) {
    mjv_defaultPerturb(&pert_);
    camera_choice_ = ParseCamera(o.camera, runner.model());
    InitCamera(camera_choice_, runner, renderer_.camera());
    slow_motion_ = o.slow_motion;
    paused_ = o.paused;
    summary_.presets_used.push_back(runner.controller().preset().name);
  }

  // keys: what each does is listed in hud.cc's KeyList (the help overlay)
  void OnKey(int key) {
    switch (key) {
      case GLFW_KEY_F1:
      case GLFW_KEY_H: flags_.help = !flags_.help; break;
      case GLFW_KEY_SPACE: paused_ = !paused_; break;
      case GLFW_KEY_N:
        if (paused_ && !runner_.Finished()) StepOnce();
        break;
      case GLFW_KEY_BACKSPACE: Reset(); break;
      case GLFW_KEY_MINUS: slow_motion_ = std::min(slow_motion_ * 2, kMaxSlowMotion); break;
      case GLFW_KEY_EQUAL: slow_motion_ = std::max(slow_motion_ / 2, kMinSlowMotion); break;
      case GLFW_KEY_RIGHT: KeyPush(Eigen::Vector3d::UnitX()); break;
      case GLFW_KEY_LEFT: KeyPush(-Eigen::Vector3d::UnitX()); break;
      case GLFW_KEY_UP: KeyPush(Eigen::Vector3d::UnitY()); break;
      case GLFW_KEY_DOWN: KeyPush(-Eigen::Vector3d::UnitY()); break;
      case GLFW_KEY_P: SwitchPreset(NextPreset()); break;
      case GLFW_KEY_C: flags_.com = !flags_.com; break;
      case GLFW_KEY_S: flags_.support_polygon = !flags_.support_polygon; break;
      case GLFW_KEY_F: flags_.forces = !flags_.forces; break;
      case GLFW_KEY_O: flags_.cop = !flags_.cop; break;
      case GLFW_KEY_X: flags_.capture_point = !flags_.capture_point; break;
      case GLFW_KEY_L: flags_.step = !flags_.step; break;
      case GLFW_KEY_G: flags_.figures = !flags_.figures; break;
      case GLFW_KEY_T: flags_.text = !flags_.text; break;
      case GLFW_KEY_V: ToggleCamera(); break;
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_.get(), GLFW_TRUE); break;
      default:
        if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
          const size_t i = static_cast<size_t>(key - GLFW_KEY_1);
          if (i < options_.presets.size()) SwitchPreset(i);
        }
    }
  }

  // mouse: Ctrl + button grabs the body under the cursor; otherwise the camera moves
  void OnButton(int button, int action, int mods) {
    double x, y;
    glfwGetCursorPos(window_.get(), &x, &y);
    last_x_ = x;
    last_y_ = y;
    if (action == GLFW_RELEASE) {
      EndPerturbation();
      return;
    }
    if (!(mods & GLFW_MOD_CONTROL)) return;
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
    int width, height;
    glfwGetWindowSize(window_.get(), &width, &height);
    GrabAt(x / std::max(width, 1), y / std::max(height, 1),
           button == GLFW_MOUSE_BUTTON_RIGHT ? mjPERT_TRANSLATE : mjPERT_ROTATE);
  }

  // Grabs the body under a point of the window (fractions of its width and height from the
  // top left), as a Ctrl + click does; false when there is none (floor, sky, decor).
  bool GrabAt(double relx, double rely, int active) {
    int width, height;
    glfwGetWindowSize(window_.get(), &width, &height);
    mjtNum point[3];
    int geom = -1, skin = -1;
    const mjtNum aspect = static_cast<mjtNum>(width) / std::max(height, 1);
    // mjv_select measures from the bottom left
    const int body = mjv_select(runner_.model(), runner_.data(), &renderer_.option(), aspect,
                                relx, 1.0 - rely, &renderer_.scene(), point, &geom, &skin);
    if (body <= 0) return false;
    // the grabbed point in the body's frame
    const mjData* d = runner_.data();
    mjtNum offset[3];
    mju_sub3(offset, point, d->xpos + 3 * body);
    mjtNum local[3];
    mju_mulMatTVec(local, d->xmat + 9 * body, offset, 3, 3);
    BeginPerturbation(body, local, active);
    return true;
  }

  void OnMove(double x, double y) {
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    GLFWwindow* w = window_.get();
    const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const bool middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    if (!left && !right && !middle) return;
    const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    int width, height;
    glfwGetWindowSize(w, &width, &height);
    // MuJoCo's mouse actions take motion in window heights
    const double rx = dx / std::max(height, 1), ry = dy / std::max(height, 1);
    int action = mjMOUSE_ZOOM;
    if (right) action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
    if (left) action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
    if (pert_.active) {
      MovePerturbation(action, rx, ry);
    } else {
      mjv_moveCamera(runner_.model(), action, rx, ry, &renderer_.scene(), renderer_.camera());
    }
  }

  void OnScroll(double yoffset) {
    mjv_moveCamera(runner_.model(), mjMOUSE_ZOOM, 0, -0.05 * yoffset, &renderer_.scene(),
                   renderer_.camera());
  }

  void BeginPerturbation(int body, const mjtNum local[3], int active) {
    summary_.pulled_body = mj_id2name(runner_.model(), mjOBJ_BODY, body);
    pert_.select = body;
    pert_.skinselect = -1;
    mju_copy3(pert_.localpos, local);
    pert_.active = active;
    mjv_initPerturb(runner_.model(), runner_.mutable_data(), &renderer_.scene(), &pert_);
  }
  void MovePerturbation(int action, double rx, double ry) {
    mjv_movePerturb(runner_.model(), runner_.data(), action, rx, ry, &renderer_.scene(), &pert_);
  }
  void EndPerturbation() {
    pert_.active = 0;
    perturbation_force_ = 0;
  }

  // one frame of simulation: `sim_seconds` of it, in whole ticks
  void Advance(double sim_seconds) {
    if (paused_) return;
    target_time_ += sim_seconds;
    const double dt = runner_.model()->opt.timestep;
    // at the scenario's end the simulation stays where it is
    while (runner_.data()->time < target_time_ - 0.5 * dt && !runner_.Finished()) StepOnce();
  }

  void Draw() {
    int width, height;
    glfwGetFramebufferSize(window_.get(), &width, &height);
    const mjrRect viewport = {0, 0, width, height};
    const sim::BalancePicture pic = sim::DescribeBalance(runner_);
    if (runner_.controller().balancing()) {
      summary_.max_com_error = std::max(summary_.max_com_error, pic.com_error.norm());
    }
    SessionStatus status;
    status.interactive = true;
    status.real_time_factor = real_time_factor_;
    status.slow_motion = slow_motion_;
    status.paused = paused_;
    status.perturbation_force = perturbation_force_;
    renderer_.Draw(runner_, pic, flags_, status, pert_.select > 0 ? &pert_ : nullptr, viewport);
  }

  void Screenshot(const std::string& path) {
    int width, height;
    glfwGetFramebufferSize(window_.get(), &width, &height);
    std::vector<unsigned char> rgb(static_cast<size_t>(width) * height * 3);
    renderer_.ReadPixels({0, 0, width, height}, rgb.data());
    WritePng(path, rgb.data(), width, height);
  }

  void MeasureSpeed(double wall_now) {
    // real-time factor over windows of half a second
    if (speed_wall_ < 0) {
      speed_wall_ = wall_now;
      speed_sim_ = runner_.data()->time;
      return;
    }
    if (wall_now - speed_wall_ >= 0.5) {
      real_time_factor_ = (runner_.data()->time - speed_sim_) / (wall_now - speed_wall_);
      speed_wall_ = wall_now;
      speed_sim_ = runner_.data()->time;
    }
  }

  void SetScriptedSpeed() { real_time_factor_ = 1.0 / slow_motion_; }
  double slow_motion() const { return slow_motion_; }
  ViewSummary& summary() { return summary_; }
  const sim::Runner& runner() const { return runner_; }
  int Body(const std::string& name) const {
    const int id = mj_name2id(runner_.model(), mjOBJ_BODY, name.c_str());
    if (id <= 0) throw std::invalid_argument("script: no body named '" + name + "'");
    return id;
  }

 private:
  void StepOnce() {
    // the perturbation's force by MuJoCo's spring law, passed to the runner, which applies
    // it together with the pushes (it zeroes xfrc_applied every tick)
    if (pert_.select > 0 && pert_.active) {
      mjData* d = runner_.mutable_data();
      mjtNum* frc = d->xfrc_applied + 6 * pert_.select;
      mju_zero(frc, 6);
      mjv_applyPerturbForce(runner_.model(), d, &pert_);
      const Eigen::Vector3d force(frc[0], frc[1], frc[2]), torque(frc[3], frc[4], frc[5]);
      mju_zero(frc, 6);
      runner_.SetPerturbation(pert_.select, force, torque);
      perturbation_force_ = force.norm();
      summary_.max_perturbation = std::max(summary_.max_perturbation, perturbation_force_);
    } else {
      runner_.SetPerturbation(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    }
    runner_.Step();
    summary_.fell = summary_.fell || runner_.metrics().fell();
  }

  void Reset() {
    runner_.Reset();
    pert_.active = 0;
    pert_.select = 0;
    perturbation_force_ = 0;
    target_time_ = 0;
    speed_wall_ = -1;
  }

  void KeyPush(const Eigen::Vector3d& dir) {
    sim::Push p;
    p.kind = sim::PushKind::kForce;
    p.direction = dir;
    p.magnitude = options_.push_magnitude;
    p.start = runner_.data()->time;
    p.duration = kKeyPushDuration;
    runner_.AddPush(p);
    ++summary_.pushes;
  }

  size_t NextPreset() const {
    const std::string& now = runner_.controller().preset().name;
    for (size_t i = 0; i < options_.presets.size(); ++i) {
      if (options_.presets[i].name == now) return (i + 1) % options_.presets.size();
    }
    return 0;
  }

  void SwitchPreset(size_t i) {
    if (i >= options_.presets.size()) return;
    runner_.controller().SetPreset(options_.presets[i]);
    const std::string& name = options_.presets[i].name;
    if (summary_.presets_used.back() != name) summary_.presets_used.push_back(name);
  }

  void ToggleCamera() {
    camera_choice_.kind = camera_choice_.kind == CameraChoice::Kind::kTrack
                              ? CameraChoice::Kind::kFixed
                              : CameraChoice::Kind::kTrack;
    InitCamera(camera_choice_, runner_, renderer_.camera());
  }

  sim::Runner& runner_;
  const ViewOptions& options_;
  Window& window_;
  SceneRenderer renderer_;
  CameraChoice camera_choice_;
  mjvPerturb pert_;
  OverlayFlags flags_;
  double slow_motion_ = 1;
  bool paused_ = false;
  double target_time_ = 0;
  double last_x_ = 0, last_y_ = 0;
  double perturbation_force_ = 0;
  double real_time_factor_ = 0;
  double speed_wall_ = -1, speed_sim_ = 0;
  ViewSummary summary_;
};

Session* Of(GLFWwindow* w) { return static_cast<Session*>(glfwGetWindowUserPointer(w)); }

void KeyCallback(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) Of(w)->OnKey(key);
}
void ButtonCallback(GLFWwindow* w, int button, int action, int mods) {
  Of(w)->OnButton(button, action, mods);
}
void MoveCallback(GLFWwindow* w, double x, double y) { Of(w)->OnMove(x, y); }
void ScrollCallback(GLFWwindow* w, double /*x*/, double y) { Of(w)->OnScroll(y); }

// A scripted drag in progress: frames left and the motion per frame.
struct Drag {
  int frames_left = 0;
  int action = 0;
  double rx = 0, ry = 0;
};

}  // namespace

ViewSummary RunViewer(sim::Runner& runner, const ViewOptions& o) {
  // the keys' range: far below 1/8 a frame simulates seconds (1e-300: the whole run at once)
  if (!(o.slow_motion >= kMinSlowMotion && o.slow_motion <= kMaxSlowMotion)) {
    throw std::invalid_argument(fmt::format("--slow-motion {:g}: must be in [1/8, {:g}]",
                                            o.slow_motion, kMaxSlowMotion));
  }
  if (!(o.push_magnitude >= 0) || !std::isfinite(o.push_magnitude)) {
    throw std::invalid_argument("--push-mag must be finite and >= 0");
  }
  if (o.width < 64 || o.height < 64 || o.width > 8192 || o.height > 8192) {
    throw std::invalid_argument("--width/--height: each must be in 64..8192");
  }
  if (o.frames < 0) throw std::invalid_argument("--frames must be >= 0");
  ParseCamera(o.camera, runner.model());  // bad names before a window opens
  for (const ScriptEvent& e : o.script) {
    if (e.kind == ScriptEvent::Kind::kDrag && !e.body.empty() &&
        mj_name2id(runner.model(), mjOBJ_BODY, e.body.c_str()) <= 0) {
      throw std::invalid_argument("script line " + std::to_string(e.line) + ": no body named '" +
                                  e.body + "'");
    }
  }

  Window window(o.width, o.height, "poise view: " + runner.robot().config().name);
  // scripted sessions do not wait for the display's refresh
  glfwSwapInterval(o.scripted || o.frames > 0 ? 0 : 1);
  Session session(runner, o, window);
  glfwSetWindowUserPointer(window.get(), &session);
  glfwSetKeyCallback(window.get(), KeyCallback);
  glfwSetMouseButtonCallback(window.get(), ButtonCallback);
  glfwSetCursorPosCallback(window.get(), MoveCallback);
  glfwSetScrollCallback(window.get(), ScrollCallback);

  const bool fixed_step = o.scripted || o.frames > 0;
  size_t next_event = 0;
  int wait_left = 0;
  Drag drag;
  auto last = std::chrono::steady_clock::now();
  const auto start = last;
  int frame = 0;
  while (!glfwWindowShouldClose(window.get())) {
    // the script's events due at this frame
    while (o.scripted && wait_left == 0 && drag.frames_left == 0 && next_event < o.script.size()) {
      const ScriptEvent& e = o.script[next_event++];
      switch (e.kind) {
        case ScriptEvent::Kind::kKey: session.OnKey(e.key); break;
        case ScriptEvent::Kind::kWait: wait_left = e.frames; break;
        case ScriptEvent::Kind::kScreenshot:
          session.Draw();
          session.Screenshot(e.path);
          break;
        case ScriptEvent::Kind::kQuit: glfwSetWindowShouldClose(window.get(), GLFW_TRUE); break;
        case ScriptEvent::Kind::kDrag: {
          const int active = e.twist ? mjPERT_ROTATE : mjPERT_TRANSLATE;
          if (e.body.empty()) {
            // where a mouse would click: the scene must be drawn to select in it
            session.Draw();
            if (!session.GrabAt(e.at_x, e.at_y, active)) {
              throw std::invalid_argument("script line " + std::to_string(e.line) +
                                          ": no body under at=" + std::to_string(e.at_x) + ":" +
                                          std::to_string(e.at_y));
            }
          } else {
            // the perturbation is set up in the scene's camera, which drawing places: before
            // the first frame its frustum is zero and MuJoCo refuses it
            session.Draw();
            const mjtNum local[3] = {0, 0, 0};
            session.BeginPerturbation(session.Body(e.body), local, active);
          }
          drag.frames_left = e.frames;
          drag.action = e.twist ? (e.horizontal ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V)
                                : (e.horizontal ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V);
          drag.rx = e.dx / e.frames;
          drag.ry = e.dy / e.frames;
          break;
        }
      }
    }
    if (glfwWindowShouldClose(window.get())) break;
    if (o.scripted && wait_left == 0 && drag.frames_left == 0 && next_event >= o.script.size() &&
        o.frames == 0) {
      break;  // the script is done
    }
    if (drag.frames_left > 0) {
      session.MovePerturbation(drag.action, drag.rx, drag.ry);
      if (--drag.frames_left == 0) session.EndPerturbation();
    }
    if (wait_left > 0) --wait_left;

    // the simulation for this frame: fixed in scripted sessions, wall time otherwise
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - last).count();
    last = now;
    if (fixed_step) {
      session.Advance(kScriptFrame / session.slow_motion());
      session.SetScriptedSpeed();
    } else {
      session.Advance(std::min(wall, kMaxFrameWall) / session.slow_motion());
      session.MeasureSpeed(std::chrono::duration<double>(now - start).count());
    }
    session.Draw();
    glfwSwapBuffers(window.get());
    glfwPollEvents();
    ++frame;
    if (o.frames > 0 && frame >= o.frames) break;
  }
  if (!o.screenshot.empty()) {
    session.Draw();
    session.Screenshot(o.screenshot);
  }
  ViewSummary summary = session.summary();
  summary.frames = frame;
  summary.sim_time = session.runner().data()->time;
  glfwSetWindowUserPointer(window.get(), nullptr);
  return summary;
}

}  // namespace poise::viewer
