// The viewer's scripted input, camera choices and recording options: parsed exactly and
// refused with the bad input named. No window or GL context is needed here.

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "poise/sim/runner.h"
#include "poise/viewer/camera.h"
#include "poise/viewer/hud.h"
#include "poise/viewer/recorder.h"
#include "poise/viewer/script.h"
#include "poise/viewer/video_writer.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise::viewer {
namespace {

constexpr double kParse = 1e-12;  // decimal text to double: a few ulps

TEST(Script, ParsesEveryEvent) {
  const std::vector<ScriptEvent> e = ParseScript(
      "# a comment\n"
      "wait 30\n"
      "\n"
      "key right\n"
      "key 2\n"
      "drag body=torso dx=0.05 dy=-0.01 frames=20 horizontal\n"
      "drag body=torso dx=0.1 frames=5 twist\n"
      "drag at=0.5:0.25 dy=0.02 frames=3\n"
      "screenshot /tmp/x.png\n"
      "quit\n",
      "s.txt");
  ASSERT_EQ(e.size(), 8u);
  EXPECT_EQ(e[0].kind, ScriptEvent::Kind::kWait);
  EXPECT_EQ(e[0].frames, 30);
  EXPECT_EQ(e[0].line, 2);
  EXPECT_EQ(e[1].kind, ScriptEvent::Kind::kKey);
  EXPECT_EQ(e[1].key, GLFW_KEY_RIGHT);
  EXPECT_EQ(e[2].key, GLFW_KEY_2);
  EXPECT_EQ(e[3].kind, ScriptEvent::Kind::kDrag);
  EXPECT_EQ(e[3].body, "torso");
  EXPECT_NEAR(e[3].dx, 0.05, kParse);
  EXPECT_NEAR(e[3].dy, -0.01, kParse);
  EXPECT_EQ(e[3].frames, 20);
  EXPECT_TRUE(e[3].horizontal);
  EXPECT_FALSE(e[3].twist);
  EXPECT_TRUE(e[4].twist);
  EXPECT_NEAR(e[4].dy, 0.0, kParse);
  EXPECT_TRUE(e[5].body.empty());
  EXPECT_NEAR(e[5].at_x, 0.5, kParse);
  EXPECT_NEAR(e[5].at_y, 0.25, kParse);
  EXPECT_NEAR(e[5].dy, 0.02, kParse);
  EXPECT_EQ(e[6].kind, ScriptEvent::Kind::kScreenshot);
  EXPECT_EQ(e[6].path, "/tmp/x.png");
  EXPECT_EQ(e[7].kind, ScriptEvent::Kind::kQuit);
  EXPECT_EQ(e[7].line, 10);
}

void ExpectRefused(const std::string& text, const std::string& needle) {
  try {
    ParseScript(text, "s.txt");
    ADD_FAILURE() << "accepted " << text;
  } catch (const std::invalid_argument& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("s.txt:"), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg << " lacks " << needle;
  }
}

TEST(Script, RefusesNonsenseNamingTheLine) {
  ExpectRefused("wait 1\njump 3\n", "s.txt:2: unknown event 'jump'");
  ExpectRefused("key hyperspace\n", "unknown key 'hyperspace'");
  ExpectRefused("key\n", "'key' takes 1 argument");
  ExpectRefused("wait 0\n", "wait: '0'");
  ExpectRefused("wait 2.5\n", "wait: '2.5'");
  ExpectRefused("wait x\n", "not a number");
  ExpectRefused("drag dx=0.1\n", "body=NAME or at=RX:RY");
  ExpectRefused("drag body=torso at=0.5:0.5 dx=0.1\n", "one of them");
  ExpectRefused("drag at=0.5 dx=0.1\n", "at=RX:RY");
  ExpectRefused("drag at=1.5:0.5 dx=0.1\n", "0..1");
  ExpectRefused("drag body=torso\n", "dx=");
  ExpectRefused("drag body=torso dx=nan\n", "finite");
  ExpectRefused("drag body=torso dx=0.1 speed=3\n", "unknown field 'speed'");
  ExpectRefused("quit now\n", "'quit' takes 0 arguments");
  // a line means one drag: a repeated key (the last would win) or flag is refused
  ExpectRefused("wait 1\ndrag body=torso dx=0.1 dx=5 dy=0 frames=5\n",
                "s.txt:2: drag: 'dx' given twice");
  ExpectRefused("drag body=torso body=l_foot dx=0.1\n", "'body' given twice");
  ExpectRefused("drag at=0.5:0.5 at=0.1:0.1 dx=0.1\n", "'at' given twice");
  ExpectRefused("drag body=torso dx=0.1 frames=2 frames=3\n", "'frames' given twice");
  ExpectRefused("drag body=torso dx=0.1 twist twist\n", "'twist' given twice");
  EXPECT_THROW(LoadScript("/no/such/script.txt"), std::invalid_argument);
}

TEST(Script, KeyNames) {
  EXPECT_EQ(KeyCode("space"), GLFW_KEY_SPACE);
  EXPECT_EQ(KeyCode("f1"), GLFW_KEY_F1);
  EXPECT_EQ(KeyCode("P"), GLFW_KEY_P);
  EXPECT_EQ(KeyCode("9"), GLFW_KEY_9);
  EXPECT_EQ(KeyCode("nope"), -1);
}

TEST(Camera, Choices) {
  const mjModel* m = testing::Dodo().model();
  EXPECT_EQ(ParseCamera("track", m).kind, CameraChoice::Kind::kTrack);
  EXPECT_EQ(ParseCamera("fixed", m).kind, CameraChoice::Kind::kFixed);
  try {
    ParseCamera("drone", m);
    ADD_FAILURE() << "accepted a camera the model does not have";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--camera 'drone'"), std::string::npos) << e.what();
  }
}

TEST(Camera, TrackingFramesTheRobot) {
  sim::RunOptions o;
  sim::Runner r(testing::Dodo(), testing::Qp(), o);
  mjvCamera cam;
  InitCamera(ParseCamera("track", r.model()), r, &cam);
  EXPECT_EQ(cam.type, mjCAMERA_TRACKING);
  EXPECT_EQ(cam.trackbodyid, r.robot().base_body());
  // 4 COM heights (camera.cc); Dodo's keyframe COM is 0.378 m high (README): 1.5 m
  EXPECT_NEAR(cam.distance, 4.0 * r.data()->subtree_com[3 * r.robot().base_body() + 2], kParse);
  EXPECT_GT(cam.distance, 1.3);
  EXPECT_LT(cam.distance, 1.7);
}

TEST(RecordOptions, RefusesBadOnes) {
  RecordOptions o;
  o.video = "x.mp4";
  EXPECT_NO_THROW(ValidateRecordOptions(o));
  RecordOptions none = o;
  none.video.clear();
  EXPECT_THROW(ValidateRecordOptions(none), std::invalid_argument);
  RecordOptions odd = o;
  odd.width = 321;
  EXPECT_THROW(ValidateRecordOptions(odd), std::invalid_argument);
  odd.video.clear();
  odd.frames_dir = "/tmp/frames";
  EXPECT_NO_THROW(ValidateRecordOptions(odd));  // PNG frames may be odd-sized
  RecordOptions fps = o;
  fps.fps = 0;
  EXPECT_THROW(ValidateRecordOptions(fps), std::invalid_argument);
  RecordOptions tiny = o;
  tiny.height = 8;
  EXPECT_THROW(ValidateRecordOptions(tiny), std::invalid_argument);
}

TEST(VideoWriter, FindsExecutablesOnPath) {
  EXPECT_FALSE(FindOnPath("sh").empty());  // POSIX: there is always a shell on PATH
  EXPECT_TRUE(FindOnPath("no-such-program-poise").empty());
}

// docs/viewer.md lists every key the help overlay does, so neither goes out of date alone
TEST(Help, DocsListEveryKey) {
  std::ifstream in(testing::SourcePath("docs/viewer.md"));
  ASSERT_TRUE(in) << "docs/viewer.md";
  std::stringstream text;
  text << in.rdbuf();
  for (const KeyHelp& k : KeyList()) {
    EXPECT_NE(text.str().find(std::string("| ") + k.key + " |"), std::string::npos)
        << "docs/viewer.md lacks the key row '| " << k.key << " |'";
  }
  // the help blocks hold every key, each column within what mjr_overlay draws
  long rows = 0;
  for (const TextBlock& b : HelpText()) {
    rows += std::count(b.titles.begin(), b.titles.end(), '\n') + 1;
    EXPECT_EQ(std::count(b.titles.begin(), b.titles.end(), '\n'),
              std::count(b.values.begin(), b.values.end(), '\n'));
    EXPECT_LT(b.titles.size(), static_cast<size_t>(mjMAXOVERLAY));
    EXPECT_LT(b.values.size(), static_cast<size_t>(mjMAXOVERLAY));
  }
  EXPECT_EQ(rows, static_cast<long>(KeyList().size()));
}

}  // namespace
}  // namespace poise::viewer
