// The `poise` binary refuses bad input with a message naming it and exit code 2, and a
// file it cannot read or write with a message naming it and the reason and exit code 5.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/paths.h"
#include "support/shell.h"
#include "urdf/biped_urdf.h"

namespace {

using poise::testing::Outcome;

Outcome RunPoise(const std::string& args) {
  return poise::testing::Shell(std::string(POISE_BINARY) + " " + args);
}

void ExpectBadInput(const std::string& args, const std::string& needle) {
  const Outcome o = RunPoise(args);
  EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
  EXPECT_NE(o.output.find(needle), std::string::npos) << args << "\n" << o.output;
}

void ExpectFileError(const std::string& args, const std::string& needle) {
  const Outcome o = RunPoise(args);
  EXPECT_EQ(o.code, 5) << args << "\n" << o.output;
  EXPECT_NE(o.output.find(needle), std::string::npos) << args << "\n" << o.output;
  EXPECT_NE(o.output.find("file error"), std::string::npos) << args << "\n" << o.output;
}

// Outputs that cannot be written (a full device, a directory, a missing folder) and inputs
// that cannot be read (a directory) are file errors, not bad input, and never "done".
TEST(Cli, FilesThatCannotBeWrittenOrReadAreFileErrors) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  ExpectFileError("run -q -t 0.2 --log /dev/full", "cannot write '/dev/full': No space left");
  ExpectFileError("run -q -t 0.2 --summary /dev/full", "cannot write '/dev/full'");
  ExpectFileError("run -q -t 0.2 --log " + dir, "is a directory");
  ExpectFileError("run -q -t 0.2 --log /proc/no-such-folder/x.csv", "/proc/no-such-folder/x.csv");
  ExpectFileError("push-limit -T 0.1 --max-factor 0.2 --step 0.1 --json /dev/full",
                  "cannot write '/dev/full'");
  ExpectFileError("run -q -t 0.2 -r " + dir, "is a directory");
  // a config that is not there is bad input: the path names nothing
  ExpectBadInput("run -q -t 0.2 -r /no/such/robot.yaml", "does not exist");
}

TEST(Cli, RunPrintsASummary) {
  const std::string robot = poise::testing::DodoConfig();
  const Outcome o = RunPoise("run -r " + robot + " -t 1");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("result: stood"), std::string::npos) << o.output;
}

TEST(Cli, HelpDocumentsEveryRunOption) {
  const Outcome o = RunPoise("run --help");
  EXPECT_EQ(o.code, 0);
  for (const char* opt : {"--robot", "--preset", "--duration", "--push", "--one-foot", "--log",
                          "--log-every", "--summary", "--quiet"}) {
    EXPECT_NE(o.output.find(opt), std::string::npos) << opt;
  }
}

TEST(Cli, RefusesBadInput) {
  const std::string robot = " -r " + poise::testing::DodoConfig();
  ExpectBadInput("run -r /no/such/robot.yaml -t 1", "/no/such/robot.yaml");
  ExpectBadInput("run" + robot + " -p wobble -t 1", "unknown preset 'wobble'");
  ExpectBadInput("run" + robot + " -t -1", "duration");
  ExpectBadInput("run" + robot + " -t nan", "duration");
  ExpectBadInput("run" + robot + " --push force,dir=x,mag=-3,start=1,dur=0.1", "magnitude");
  ExpectBadInput("run" + robot + " --push force,dir=x,mag=3,start=1,dur=0.1,body=wing",
                 "no body named 'wing'");
  ExpectFileError("run" + robot + " --log /no/such/dir/log.csv -t 1", "/no/such/dir/log.csv");
  ExpectBadInput("fly", "fly");
  ExpectBadInput("run" + robot + " --one-foot middle -t 1", "no contact named 'middle'");
  ExpectBadInput("run" + robot + " --one-foot left,hold=-2 -t 1", "hold");
  ExpectBadInput("run" + robot + " --one-foot left,start=0.1 -t 1", "settle phase");
  ExpectBadInput("push-limit" + robot + " --one-foot left,lift=3", "lift");
}

// The single-support demo: on one foot and back, summarised with the lifted foot's rise.
TEST(Cli, RunOnOneFoot) {
  const std::string robot = poise::testing::DodoConfig();
  const Outcome o = RunPoise("run -r " + robot + " --one-foot right,hold=1 -t 6");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("result: stood"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("the lifted foot rose 30."), std::string::npos) << o.output;
}

}  // namespace

namespace {

// A PNG file of real content: the signature, and more bytes than an empty canvas of that
// size compresses to (gnuplot's blank 1000x500 frame is ~5 kB).
bool IsPlotPng(const std::string& path, size_t min_bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.size() > min_bytes && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(Cli, PlotDrawsTheReportFigures) {
  const std::string log = poise::testing::WriteTempFile("plot_run.csv", "");
  const std::string prefix = log.substr(0, log.size() - 4);
  for (const char* suffix : {"_com_error.png", "_com_wrench.png", "_contact_forces.png"}) {
    std::remove((prefix + suffix).c_str());
  }
  const std::string robot = poise::testing::DodoConfig();
  ASSERT_EQ(RunPoise("run -q -r " + robot + " -t 1 --push force,dir=y,mag=5,start=0.5,dur=0.1 "
                     "--log " + log).code, 0);
  const Outcome o = RunPoise("plot " + log);
  ASSERT_EQ(o.code, 0) << o.output;
  constexpr size_t kMinPlotBytes = 15000;
  for (const char* suffix : {"_com_error.png", "_com_wrench.png", "_contact_forces.png"}) {
    EXPECT_TRUE(IsPlotPng(prefix + suffix, kMinPlotBytes)) << prefix + suffix;
  }
  ExpectBadInput("plot /no/such/log.csv", "/no/such/log.csv");
}

TEST(Cli, PushLimitRefusesBadInput) {
  const std::string robot = " -r " + poise::testing::DodoConfig();
  ExpectBadInput("push-limit" + robot + " -T 0", "duration '0'");
  ExpectBadInput("push-limit" + robot + " -T -1", "duration '-1'");
  ExpectBadInput("push-limit" + robot + " -d 0:0:0", "non-zero");
  ExpectBadInput("push-limit" + robot + " -d sideways", "direction 'sideways'");
  ExpectBadInput("push-limit" + robot + " -p wobble", "unknown preset 'wobble'");
  ExpectBadInput("push-limit" + robot + " -k shove", "push kind 'shove'");
  ExpectBadInput("push-limit" + robot + " --step 0", "--step");
  ExpectBadInput("push-sweep" + robot + " --directions 0", "--directions");
}

}  // namespace

TEST(Cli, RobotCheckPassesDodoAndNamesWhatItDerived) {
  const Outcome o = RunPoise("robot check " + poise::testing::DodoConfig());
  EXPECT_EQ(o.code, 0) << o.output;
  for (const char* item : {"mass:", "COM height:", "support polygon", "static stance", "ok:"}) {
    EXPECT_NE(o.output.find(item), std::string::npos) << item << "\n" << o.output;
  }
}

TEST(Cli, RobotCheckRefusesBadInput) {
  ExpectBadInput("robot check /no/such/robot.yaml", "/no/such/robot.yaml");
  ExpectBadInput("robot check", "config");
  ExpectBadInput("robot init /no/such/model.xml", "/no/such/model.xml");
}

TEST(Cli, RobotCheckRefusesARobotItCannotBalance) {
  const std::string config = poise::testing::SourcePath("models/toddlerbot/toddlerbot.yaml");
  if (!std::filesystem::exists(poise::testing::SharedDir() + "/robots/toddlerbot")) {
    GTEST_SKIP() << "shared robots absent: " << poise::testing::SharedDir();
  }
  const Outcome o = RunPoise("robot check " + config);
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("problem: "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("refused"), std::string::npos) << o.output;
}

TEST(Cli, RobotInitWritesAConfigThatChecks) {
  const std::string out = poise::testing::WriteTempFile("cli_init.yaml", "");
  std::filesystem::remove(out);
  const Outcome init =
      RunPoise("robot init " + poise::testing::SourcePath("models/dodo/dodo.xml") + " -o " + out);
  EXPECT_EQ(init.code, 0) << init.output;
  // a second init does not overwrite it
  ExpectBadInput("robot init " + poise::testing::SourcePath("models/dodo/dodo.xml") + " -o " + out,
                 "exists");
  const Outcome check = RunPoise("robot check " + out);
  EXPECT_EQ(check.code, 0) << check.output;
}

// Given a URDF, `robot init` writes the scene and the config into a folder; `robot check`
// passes on it; a second init into the same folder, or the URDF options on an MJCF, are
// refused; a missing mesh names the file.
TEST(Cli, RobotInitOnAUrdfWritesASceneAndAConfigThatCheck) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("poise-cli-urdf-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path urdf = dir / "biped.urdf";
  poise::testing::WriteFile(urdf, poise::testing::MakeBipedUrdf({}));
  const fs::path out = dir / "synth";
  const Outcome init = RunPoise("robot init " + urdf.string() + " -o " + out.string());
  EXPECT_EQ(init.code, 0) << init.output;
  EXPECT_NE(init.output.find("floating base"), std::string::npos) << init.output;
  EXPECT_NE(init.output.find("feet: 'left_foot' (left) and 'right_foot' (right)"), std::string::npos)
      << init.output;
  EXPECT_TRUE(fs::exists(out / "synth.xml"));
  const std::string config = (out / "synth.yaml").string();
  EXPECT_NE(poise::testing::ReadTextFile(config).find("import_notes:\n  - \"the root link 'pelvis' gets a floating base"),
            std::string::npos);
  const Outcome check = RunPoise("robot check " + config);
  EXPECT_EQ(check.code, 0) << check.output;
  // robot check repeats what the import did
  EXPECT_NE(check.output.find("note: import from the URDF: the root link 'pelvis' gets a floating base"),
            std::string::npos) << check.output;
  ExpectBadInput("robot init " + urdf.string() + " -o " + out.string(), "exists (use --force");
  EXPECT_EQ(RunPoise("robot init " + urdf.string() + " -o " + out.string() + " --force").code, 0);
  ExpectBadInput("robot init " + poise::testing::SourcePath("models/dodo/dodo.xml") +
                     " --package-path /tmp",
                 "are for a URDF");
  ExpectBadInput("robot init " + urdf.string() + " -o " + out.string() + " -f --armature -1",
                 "--armature");
  poise::testing::BipedUrdf mesh_feet;
  mesh_feet.foot_mesh = "package://nowhere/foot.stl";
  poise::testing::WriteFile(urdf, poise::testing::MakeBipedUrdf(mesh_feet));
  ExpectBadInput("robot init " + urdf.string() + " -o " + out.string() + " -f",
                 "package://nowhere/foot.stl");
  fs::remove_all(dir);
}
