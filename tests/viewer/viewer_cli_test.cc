// `poise view` under a virtual X server (xvfb-run) and `poise record` headless: they open,
// render, take scripted input, write what was asked (checked by its pixels and by ffprobe)
// and fail clearly when the machine cannot render.

#include <gtest/gtest.h>

#include <png.h>
#include <sys/wait.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "support/paths.h"
#include "support/shell.h"

namespace {

using poise::testing::Outcome;
using poise::testing::Shell;

std::string Poise() { return std::string(POISE_BINARY) + " "; }
std::string Robot() { return " -r " + poise::testing::DodoConfig(); }

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("poise-tests-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// An RGB image read with libpng, rows top-down.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

Image ReadPng(const std::string& path) {
  Image img;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return img;
  png.format = PNG_FORMAT_RGB;
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr)) return Image{};
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  return img;
}

// Pixels of the robot's light-grey links (0.78 0.80 0.83 in dodo.xml, lit): bright and
// neutral. The floor's checker is dark blue-grey (below 0.35), the sky blue (b - r of 0.3);
// the white status text would count, so the tests hide it before counting.
int LinkPixels(const Image& img) {
  int n = 0;
  for (int y = img.height / 6; y < img.height * 5 / 6; ++y) {
    for (int x = img.width * 3 / 10; x < img.width * 13 / 20; ++x) {
      const unsigned char* p = img.at(x, y);
      const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
      if (lo > 140 && hi - lo < 25) ++n;
    }
  }
  return n;
}

double Number(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return NAN;
  return std::stod(m[1]);
}

// xvfb-run's default screen is 8-bit; MuJoCo needs a 24-bit visual. The X authority file
// goes into the test's own folder (-f): without it xvfb-run makes a temporary folder of its
// own and, when removing it fails while other servers come and go in parallel tests, turns
// the viewer's exit code into its own 5.
std::string UnderXvfb(const std::filesystem::path& dir) {
  return "xvfb-run -a -f " + (dir / "Xauthority").string() + " -s '-screen 0 1024x768x24' ";
}

TEST(ViewerCli, ScriptedSessionUnderXvfb) {
  const auto dir = TempDir("view");
  const std::string shot = (dir / "shot.png").string();
  const std::string script = (dir / "script.txt").string();
  // 0.25 s to settle (Dodo's settle phase is 0.2 s), an arrow-key push, a drag of what
  // is under the window point (0.5, 0.4), picked as a mouse click picks it (the tracking
  // camera centres the COM; the torso spans 0.33-0.47 of the height above it), a preset
  // switch (key 1: the config's first preset, report-pinv), the help
  // shown and hidden again, the text and figures hidden (so that only the scene is in the
  // screenshot's pixels), then a screenshot. The window is small and the script short:
  // software rendering costs 0.1-0.4 s a frame here, depending on the machine's load
  std::ofstream(script) << "wait 15\n"
                           "key right\n"
                           "wait 5\n"
                           "drag at=0.5:0.4 dx=-0.03 dy=0 frames=10 horizontal\n"
                           "wait 5\n"
                           "key 1\n"
                           "key f1\n"
                           "wait 1\n"
                           "key f1\n"
                           "wait 1\n"
                           "key t\n"
                           "key g\n"
                           "screenshot " << shot << "\n"
                           "quit\n";
  const Outcome o = Shell(UnderXvfb(dir) + Poise() + "view" + Robot() + " --width 480 --height 360 --script " + script);
  ASSERT_EQ(o.code, 0) << o.output;
  // 15 + 5 + 10 + 5 + 1 + 1 frames, each 1/60 s of simulation: 37 frames, 0.617 s
  EXPECT_NE(o.output.find("view: 37 frames, sim time 0.617 s, presets qp, report-pinv"),
            std::string::npos) << o.output;
  EXPECT_NE(o.output.find("1 key pushes"), std::string::npos) << o.output;
  // the drag pulled: MuJoCo's perturbation spring is stiffness (100 1/s^2) x subtree mass
  // (4 kg) x the pull, a few centimetres for 0.03 window heights of a view 1.2 m tall,
  // less as the body follows (8-9 N measured). More than 2 N says it acted, less than
  // 50 N that it is the spring of a small pull.
  EXPECT_NE(o.output.find("N (on torso)"), std::string::npos) << o.output;
  const double force = Number(o.output, "largest mouse force ([0-9.]+) N");
  EXPECT_GT(force, 2.0) << o.output;
  EXPECT_LT(force, 50.0) << o.output;
  // the push and the pull moved the COM: more than the 0.5 mm of quiet stance
  const double com_mm = Number(o.output, "largest COM error ([0-9.]+) mm");
  EXPECT_GT(com_mm, 1.0) << o.output;
  EXPECT_NE(o.output.find("did not fall"), std::string::npos) << o.output;

  const Image img = ReadPng(shot);
  ASSERT_EQ(img.width, 480) << shot;
  ASSERT_EQ(img.height, 360);
  // the robot stands in the middle (the camera tracks it): 1209-1212 link-grey pixels on the
  // reference screenshot at this size, about 0.7% of the frame; a floor and sky without
  // the robot give none by the colour rule. More than a quarter of that says the robot is
  // in view; fewer than 8000 (a fifth of the counted box) that the rule does not count
  // the floor or the sky
  const int links = LinkPixels(img);
  EXPECT_GT(links, 300) << shot;
  EXPECT_LT(links, 8000) << shot;
}

// A drag of a named body on the script's first line, before any frame is drawn: the
// perturbation is set up in the scene's camera, which only drawing places (MuJoCo refused it
// with "frustum_near too small" and the session ended with code 3).
TEST(ViewerCli, ADragBeforeTheFirstFramePulls) {
  const auto dir = TempDir("view-first-drag");
  const std::string script = (dir / "drag.txt").string();
  std::ofstream(script) << "drag body=torso dx=0.1 dy=0 frames=5\n";
  const Outcome o =
      Shell(UnderXvfb(dir) + Poise() + "view" + Robot() + " --width 160 --height 120 --script " + script);
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("view: 5 frames"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("N (on torso)"), std::string::npos) << o.output;
  // the spring of a pull, as in ScriptedSessionUnderXvfb: more than 2 N says it acted
  EXPECT_GT(Number(o.output, "largest mouse force ([0-9.]+) N"), 2.0) << o.output;
}

TEST(ViewerCli, NoDisplayIsAClearError) {
  const Outcome o = Shell("env -u DISPLAY -u WAYLAND_DISPLAY " + Poise() + "view" + Robot() + " --frames 3");
  EXPECT_EQ(o.code, 4) << o.output;
  EXPECT_NE(o.output.find("cannot open a window"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("xvfb-run"), std::string::npos) << o.output;
}

TEST(ViewerCli, ViewRefusesBadInput) {
  const auto dir = TempDir("view-bad");
  const std::string script = (dir / "bad.txt").string();
  std::ofstream(script) << "wait 5\nfly away\n";
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {" --slow-motion 0", "--slow-motion"},
           {" --slow-motion 0.1", "--slow-motion 0.1: must be in [1/8, 64]"},
           {" --slow-motion 65", "--slow-motion 65: must be in [1/8, 64]"},
           {" --script /no/such/script.txt", "/no/such/script.txt"},
           {" --script " + script, script + ":2: unknown event 'fly'"},
           {" --camera drone", "--camera 'drone'"},
           {" -p wobble", "unknown preset 'wobble'"}}) {
    const Outcome o = Shell(Poise() + "view" + Robot() + args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
    EXPECT_NE(o.output.find(needle), std::string::npos) << args << "\n" << o.output;
  }
}

std::string Probe(const std::string& video, const std::string& entry) {
  const Outcome o = Shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=" +
                          entry + " -of default=noprint_wrappers=1:nokey=1 " + video);
  std::string s = o.output;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

TEST(RecordCli, WritesTheVideoAsked) {
  const auto dir = TempDir("record");
  const std::string video = (dir / "clip.mp4").string();
  const std::string frames = (dir / "frames").string();
  // 1 s at 10 fps, 320x240, a sideways push at 0.5 s; without the text, so that the
  // pixels compared below are the scene's
  const Outcome o = Shell(Poise() + "record" + Robot() +
                          " -t 1 --fps 10 --width 320 --height 240 --push force,dir=y,mag=20,start=0.5,dur=0.1"
                          " --hide text -o " + video + " --frames-dir " + frames);
  ASSERT_EQ(o.code, 0) << o.output;
  // exactly round(1 s x 10) frames, each 1/10 s: ffprobe counts the decoded frames
  EXPECT_EQ(Probe(video, "nb_read_frames"), "10");
  EXPECT_EQ(Probe(video, "width"), "320");
  EXPECT_EQ(Probe(video, "height"), "240");
  EXPECT_EQ(Probe(video, "duration"), "1.000000");
  // and the PNG frames of the same run
  EXPECT_TRUE(std::filesystem::exists(frames + "/frame_00009.png"));
  EXPECT_FALSE(std::filesystem::exists(frames + "/frame_00010.png"));
  const Image first = ReadPng(frames + "/frame_00000.png");
  const Image last = ReadPng(frames + "/frame_00009.png");
  ASSERT_EQ(first.width, 320);
  ASSERT_EQ(last.width, 320);
  // the frames differ over time: at t = 0 the robot stands in its keyframe, at 0.9 s it has
  // settled and been pushed 20 N sideways (no figures: the frame is too narrow for them). The same state renders
  // the same pixels (PNG is lossless, the software renderer deterministic), so a still
  // picture gives 0; the reference run gives 4.7 grey levels of mean absolute difference
  // per channel. 1 is a fifth of that
  double diff = 0;
  for (size_t i = 0; i < first.rgb.size(); ++i) diff += std::abs(first.rgb[i] - last.rgb[i]);
  diff /= static_cast<double>(first.rgb.size());
  EXPECT_GT(diff, 1.0);
  // and the robot is in both (480-560 link-grey pixels at this size on the reference run)
  EXPECT_GT(LinkPixels(first), 100) << "robot not in view at t = 0";
  EXPECT_GT(LinkPixels(last), 100) << "robot not in view at the end";
}

// Pixels of the step overlay's cyan (0.1 0.85 0.85 in overlays.h, lit and emissive): green
// and blue both bright and alike, red low. The sky's blue has its red above 100 and blue
// well above green; the floor is dark; the other overlays are red, green, yellow, orange,
// magenta and a blue with green well below blue.
int CyanPixels(const Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      if (p[0] < 100 && p[1] > 150 && p[2] > 150 && std::abs(p[1] - p[2]) < 40) ++n;
    }
  }
  return n;
}

TEST(RecordCli, DrawsTheStepPlanUnlessHidden) {
  // qp-step pushed 30 N forward at 0.7 s (beyond qp's 23.3 N) lifts its left foot at 0.80 s
  // and lands it at 1.04 s: the frame at 0.9 s is mid-swing
  const auto dir = TempDir("record-step");
  std::vector<int> cyan;
  for (const std::string hide : {"text", "text,step"}) {
    const std::string frames = (dir / ("frames-" + hide)).string();
    const Outcome o = Shell(Poise() + "record" + Robot() +
                            " -p qp-step -t 1 --fps 10 --width 320 --height 240"
                            " --push force,dir=x,mag=30,start=0.7,dur=0.1 --hide " + hide +
                            " --frames-dir " + frames);
    ASSERT_EQ(o.code, 0) << hide << "\n" << o.output;
    const Image img = ReadPng(frames + "/frame_00009.png");
    ASSERT_EQ(img.width, 320) << hide;
    cyan.push_back(CyanPixels(img));
  }
  // the reference run: 509 cyan pixels shown, 5 hidden (edges of the other overlays); a
  // fifth of the one and ten times the other
  EXPECT_GT(cyan[0], 100) << "no step plan drawn";
  EXPECT_LT(cyan[1], 50) << "--hide step left it drawn";
}

TEST(RecordCli, NoFfmpegIsAClearError) {
  const auto dir = TempDir("record-noffmpeg");
  const std::string video = (dir / "clip.mp4").string();
  const Outcome o = Shell("PATH=/nonexistent " + Poise() + "record" + Robot() + " -t 0.1 -o " + video);
  EXPECT_EQ(o.code, 4) << o.output;
  EXPECT_NE(o.output.find("ffmpeg is not on PATH"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(video));
}

// No OpenGL: GLVND finds no EGL vendor, or Mesa finds no driver
TEST(RecordCli, NoGlIsAClearError) {
  const auto dir = TempDir("record-nogl");
  for (const std::string env : {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json",
                                "LIBGL_DRIVERS_PATH=/nonexistent"}) {
    const Outcome o =
        Shell(env + " " + Poise() + "record" + Robot() + " -t 0.1 --frames-dir " + dir.string());
    EXPECT_EQ(o.code, 4) << env << "\n" << o.output;
    EXPECT_NE(o.output.find("cannot render offscreen"), std::string::npos) << env << "\n" << o.output;
    EXPECT_NE(o.output.find("Mesa's EGL"), std::string::npos) << env << "\n" << o.output;
  }
}

TEST(RecordCli, RefusesBadInput) {
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {" -t 1", "nothing to write"},
           {" -o /tmp/x.mp4 --width 321", "even"},
           {" -o /tmp/x.mp4 --fps 0", "--fps 0"},
           {" -o /tmp/x.mp4 --camera drone", "--camera 'drone'"},
           {" -o /tmp/x.mp4 --hide text,fog", "--hide 'fog'"},
           {" -o /tmp/x.mp4 --hide step,steps", "--hide 'steps'"},
           {" -o /tmp/x.mp4 -t -1", "duration"},
           {" -o /tmp/x.mp4 --push force,dir=x,mag=-3,start=1,dur=0.1", "magnitude"}}) {
    const Outcome o = Shell(Poise() + "record" + Robot() + args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
    EXPECT_NE(o.output.find(needle), std::string::npos) << args << "\n" << o.output;
  }
  // an output that cannot be written is a file error
  const Outcome o = Shell(Poise() + "record" + Robot() + " -o /no/such/dir/x.mp4");
  EXPECT_EQ(o.code, 5) << o.output;
  EXPECT_NE(o.output.find("/no/such/dir/x.mp4"), std::string::npos) << o.output;
}

// ffmpeg can fail to write its trailer (the 'moov' index) on a full disk and still exit 0:
// stand-ins for it that take every frame, leave a cut file and exit 0, with an error
// message or silently. Either way no video is put in place and the exit is a file error.
TEST(RecordCli, AVideoFfmpegCouldNotFinishIsNoVideo) {
  const auto dir = TempDir("record-badffmpeg");
  const std::string video = (dir / "clip.mp4").string();
  std::ofstream(video) << "an earlier video\n";
  struct Fake {
    std::string name;
    std::string says;  // on stderr
  };
  for (const Fake& fake : {Fake{"says", "Error writing trailer of x: No space left on device"},
                           Fake{"silent", ""}}) {
    const auto bin = dir / fake.name;
    std::filesystem::create_directories(bin);
    // the frames read, then a box header cut short (an 'ftyp' of 32 bytes, 12 written)
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\n"
                                     "cat > /dev/null\n"
                                     "for last; do :; done\n"
                                     "printf '\\000\\000\\000\\040ftypisom' > \"$last\"\n"
                                  << (fake.says.empty() ? "" : "echo '" + fake.says + "' >&2\n")
                                  << "exit 0\n";
    std::filesystem::permissions(bin / "ffmpeg", std::filesystem::perms::owner_all);
    const Outcome o = Shell("PATH=" + bin.string() + ":$PATH " + Poise() + "record" + Robot() +
                            " -q -t 0.2 --fps 5 --width 64 --height 48 -o " + video);
    EXPECT_EQ(o.code, 5) << fake.name << "\n" << o.output;
    EXPECT_NE(o.output.find("cannot write '" + video + "'"), std::string::npos) << o.output;
    if (!fake.says.empty()) {
      EXPECT_NE(o.output.find(fake.says), std::string::npos) << o.output;
    }
    EXPECT_NE(o.output.find(fake.says.empty() ? "cut short" : "ffmpeg"), std::string::npos)
        << o.output;
    EXPECT_EQ(poise::testing::ReadTextFile(video), "an earlier video\n") << fake.name;
    EXPECT_FALSE(std::filesystem::exists(video + ".incomplete")) << fake.name;
  }
}

// --frames-dir holds a whole recording at all times: the frames are rendered into
// DIR.incomplete and replace the earlier ones only once the recording is complete; a
// failed or interrupted recording leaves DIR as it was.
TEST(RecordCli, FramesReplaceTheEarlierOnesOnlyWhenComplete) {
  namespace fs = std::filesystem;
  const auto dir = TempDir("record-frames");
  const std::string frames = (dir / "fr").string();
  const std::string small = " --fps 10 --width 64 --height 48";
  const auto count = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(frames)) n += e.path().extension() == ".png";
    return n;
  };
  ASSERT_EQ(Shell(Poise() + "record -q" + Robot() + " -t 0.5" + small + " --frames-dir " + frames).code, 0);
  ASSERT_EQ(count(), 5);
  EXPECT_FALSE(fs::exists(frames + ".incomplete"));
  const std::string first = poise::testing::ReadTextFile(frames + "/frame_00000.png");
  // a recording that fails (its video cannot be written) changes nothing
  Outcome o = Shell(Poise() + "record -q" + Robot() + " -t 0.3" + small + " -o /dev/full --frames-dir " + frames);
  EXPECT_EQ(o.code, 5) << o.output;
  EXPECT_EQ(count(), 5);
  EXPECT_FALSE(fs::exists(frames + ".incomplete"));
  // nor does one stopped by SIGINT or SIGTERM (its own frames stay in DIR.incomplete)
  for (const char* signal : {"INT", "TERM"}) {
    o = Shell("timeout -s " + std::string(signal) + " 3 " + Poise() + "record -q" + Robot() +
              " -t 600" + small + " --frames-dir " + frames);
    EXPECT_EQ(o.code, 124) << signal << ": " << o.output;
    EXPECT_EQ(count(), 5) << signal;
    EXPECT_EQ(poise::testing::ReadTextFile(frames + "/frame_00000.png"), first) << signal;
  }
  EXPECT_TRUE(fs::exists(frames + ".incomplete"));
  // a complete one, shorter, replaces them all (and clears what the interrupted one left)
  o = Shell(Poise() + "record -q" + Robot() + " -t 0.2" + small + " --frames-dir " + frames);
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(count(), 2);
  EXPECT_FALSE(fs::exists(frames + ".incomplete"));
}

// Dodo with a keyframe velocity of 1e6 m/s: MuJoCo resets the simulation at once.
std::string UnstableRobot(const std::filesystem::path& dir) {
  const auto replace = [](std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string xml = (dir / "unstable.xml").string(), yaml = (dir / "unstable.yaml").string();
  std::ofstream(xml) << replace(
      poise::testing::ReadTextFile(poise::testing::SourcePath("models/dodo/dodo.xml")),
      "qvel=\"0 0 0", "qvel=\"1e6 0 0");
  std::ofstream(yaml) << replace(poise::testing::ReadTextFile(poise::testing::DodoConfig()),
                                 "model: dodo.xml", "model: " + xml);
  return yaml;
}

// An unstable simulation ends record and view as it ends run: exit 3, and record writes
// neither the video nor the frames.
TEST(RecordCli, AnUnstableSimulationEndsTheRecordingWithNothingWritten) {
  const auto dir = TempDir("record-unstable");
  const std::string robot = UnstableRobot(dir);
  const std::string video = (dir / "clip.mp4").string(), frames = (dir / "fr").string();
  const Outcome o = Shell(Poise() + "record -r " + robot +
                          " -t 0.5 --fps 10 --width 64 --height 48 -o " + video + " --frames-dir " + frames);
  EXPECT_EQ(o.code, 3) << o.output;
  EXPECT_NE(o.output.find("went unstable"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(video));
  EXPECT_FALSE(std::filesystem::exists(video + ".incomplete"));
  EXPECT_FALSE(std::filesystem::exists(frames));
  EXPECT_FALSE(std::filesystem::exists(frames + ".incomplete"));
  const Outcome v = Shell(UnderXvfb(dir) + Poise() + "view -r " + robot + " --width 160 --height 120 --frames 5");
  EXPECT_EQ(v.code, 3) << v.output;
  EXPECT_NE(v.output.find("went unstable"), std::string::npos) << v.output;
}

}  // namespace
