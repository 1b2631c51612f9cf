// The `poise` binary refuses bad input with a message naming it and exit code 2.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "support/paths.h"

namespace {

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr
};

Outcome RunPoise(const std::string& args) {
  const std::string cmd = std::string(POISE_BINARY) + " " + args + " 2>&1 </dev/null";
  Outcome o;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return o;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) o.output.append(buf, n);
  const int status = pclose(pipe);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

void ExpectBadInput(const std::string& args, const std::string& needle) {
  const Outcome o = RunPoise(args);
  EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
  EXPECT_NE(o.output.find(needle), std::string::npos) << args << "\n" << o.output;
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
  for (const char* opt : {"--robot", "--preset", "--duration", "--push", "--log", "--log-every",
                          "--summary", "--quiet"}) {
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
  ExpectBadInput("run" + robot + " --log /no/such/dir/log.csv -t 1", "/no/such/dir/log.csv");
  ExpectBadInput("fly", "fly");
}

}  // namespace
