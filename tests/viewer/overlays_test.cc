// The step overlay and its text: named by --hide, drawn only while a foot is in the air (the
// footprints always), within the scene's geom buffer, and told in the status text. No window
// or GL context is needed: decor geoms are plain structs.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "poise/sim/balance_picture.h"
#include "poise/sim/push.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/viewer/hud.h"
#include "poise/viewer/overlays.h"
#include "support/dodo.h"

namespace poise::viewer {
namespace {

// A scene over a geom array of its own, holding up to `capacity` geoms.
struct TestScene {
  explicit TestScene(int capacity) : geoms(static_cast<size_t>(capacity)) {
    scn.geoms = geoms.data();
    scn.maxgeom = capacity;
    scn.ngeom = 0;
  }
  std::vector<mjvGeom> geoms;
  mjvScene scn{};
};

// A step in the air: two soles, a straight path of kSwingPathPoints points and a reach
sim::BalancePicture SwingPicture() {
  sim::BalancePicture pic;
  pic.feet.resize(2);
  sim::StepPicture& step = pic.step;
  step.stepping = true;
  step.in_air = true;
  step.swing_foot = 1;
  step.steps = 1;
  step.touchdown = 1.0;
  step.target.p_WC = Eigen::Vector3d(0.2, -0.05, 0);
  step.target.half_length = 0.07;
  step.target.half_width = 0.035;
  for (int k = 0; k < sim::kSwingPathPoints; ++k) {
    step.path.push_back(Eigen::Vector3d(0.2 * k / (sim::kSwingPathPoints - 1), -0.05, 0.01));
  }
  step.p_WReachCentre = Eigen::Vector3d(0, 0.05, 0);
  step.reach = 0.3;
  step.footprints = {step.target};
  return pic;
}

// the geoms of the step overlay alone: everything else hidden
int StepGeoms(const sim::BalancePicture& pic, bool shown, int capacity = 1000) {
  OverlayFlags flags;
  flags.com = flags.support_polygon = flags.forces = flags.cop = flags.capture_point = false;
  flags.step = shown;
  TestScene s(capacity);
  AddBalanceOverlays(pic, flags, &s.scn);
  return s.scn.ngeom;
}

TEST(StepOverlay, HideNamesIt) {
  OverlayFlags flags;
  EXPECT_TRUE(flags.step);
  HideOverlays("capture,step", &flags);
  EXPECT_FALSE(flags.step);
  EXPECT_FALSE(flags.capture_point);
  EXPECT_TRUE(flags.com);
  try {
    HideOverlays("steps", &flags);
    FAIL() << "'steps' accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--hide 'steps'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step,"), std::string::npos) << e.what();
  }
}

TEST(StepOverlay, DrawsThePlanWhileAFootSwings) {
  const sim::BalancePicture pic = SwingPicture();
  // the reach circle's 48 chords, the path's 15 links, the landing sole and a footprint's 4
  // edges
  EXPECT_EQ(StepGeoms(pic, true), 48 + (sim::kSwingPathPoints - 1) + 1 + 4);
  EXPECT_EQ(StepGeoms(pic, false), 0);
  // on the ground: the footprints only
  sim::BalancePicture landed = pic;
  landed.step.in_air = false;
  EXPECT_EQ(StepGeoms(landed, true), 4);
  // a preset that does not step: nothing, whatever the rest says
  sim::BalancePicture none = pic;
  none.step.stepping = false;
  EXPECT_EQ(StepGeoms(none, true), 0);
  // a full buffer stops it quietly, at the buffer's end
  EXPECT_EQ(StepGeoms(pic, true, 10), 10);
}

TEST(StepOverlay, StatusTextTellsTheStep) {
  // Dodo with qp-step pushed 30 N forward at 0.7 s (beyond qp's 23.3 N): it steps
  sim::RunOptions o;
  o.duration = 3;
  o.pushes = {sim::ParsePush("force,dir=x,mag=30,start=0.7,dur=0.1")};
  sim::Runner r(testing::Dodo(), sim::FindPreset(testing::Dodo(), "qp-step"), o);
  std::string in_air, after;
  while (!r.Finished() && after.empty()) {
    r.Step();
    const sim::BalancePicture pic = DescribeBalance(r);
    const TextBlock t = StatusText(r, pic, SessionStatus{});
    if (pic.step.in_air && in_air.empty()) in_air = t.titles + "\n" + t.values;
    if (!pic.step.in_air && pic.step.footprints.size() > 0) after = t.titles + "\n" + t.values;
  }
  ASSERT_FALSE(in_air.empty()) << "no step";
  EXPECT_NE(in_air.find("step 1"), std::string::npos) << in_air;
  EXPECT_NE(in_air.find("foot in the air, landing in"), std::string::npos) << in_air;
  ASSERT_FALSE(after.empty()) << "no landing";
  EXPECT_NE(after.find("steps"), std::string::npos) << after;
  EXPECT_NE(after.find("m long)"), std::string::npos) << after;
  // qp does not step: no step line
  sim::Runner q(testing::Dodo(), testing::Qp(), o);
  while (q.data()->time < 1.0) q.Step();
  const TextBlock t = StatusText(q, DescribeBalance(q), SessionStatus{});
  EXPECT_EQ(t.titles.find("step"), std::string::npos) << t.titles;
}

}  // namespace
}  // namespace poise::viewer
