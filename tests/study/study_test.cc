// Studies (poise/study/study.h): the plan, shards that merge into what one run writes, a
// killed shard that resumes to the same journal, and journals that do not belong refused.

#include "poise/study/study.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "support/paths.h"
#include "support/shell.h"

namespace poise::study {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("poise-study-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A study of Dodo small enough for a test: coarse searches (a trial at 0.4, 0.8, 1.2 of
// the bound, then one bisection), two fault sets, two durations, `directions` directions.
std::string TinyStudy(int directions, const std::string& name = "tiny") {
  return "name: " + name + "\nrobots: [" + testing::DodoConfig() +
         "]\npresets: [qp]\nfaults: [none, [mass-scale=1.2]]\ndurations: [0.1, 0.5]\n"
         "directions: " + std::to_string(directions) +
         "\nsearch: {step: 0.4, resolution: 0.2, max_factor: 1.3}\n";
}

Study Write(const fs::path& dir, const std::string& text) {
  testing::WriteFile((dir / "study.yaml").string(), text);
  return LoadStudy((dir / "study.yaml").string());
}

std::string Read(const fs::path& p) { return testing::ReadTextFile(p.string()); }

// A journal without its wall times (the one thing that differs from run to run).
std::string WithoutWallTimes(const std::string& journal) {
  return std::regex_replace(journal, std::regex(",\"wall_s\":[0-9.eE+-]+"), "");
}

TEST(Study, ThePlanIsEveryCombinationInAFixedOrderAndShardsSplitIt) {
  const Study s = Write(Scratch("plan"), TinyStudy(4));
  const std::vector<Search> plan = Plan(s);
  ASSERT_EQ(plan.size(), 1u * 1 * 2 * 1 * 2 * 4);
  for (size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].id, static_cast<int>(i));
  // the direction varies fastest, then the duration, then the fault
  EXPECT_EQ(plan[1].direction, 1);
  EXPECT_NEAR(plan[1].unit.y(), 1.0, 1e-12);
  EXPECT_EQ(plan[4].duration, 0.5);
  EXPECT_EQ(plan[8].fault, 1);
  const Shard shard = ParseShard("1/3");
  const std::vector<Search> mine = ShardSearches(plan, shard);
  ASSERT_EQ(mine.size(), 5u);  // ids 1, 4, 7, 10, 13
  EXPECT_EQ(mine[4].id, 13);
  for (const char* bad : {"3/3", "-1/2", "1", "1/0", "1/2x", "a/b"}) {
    EXPECT_THROW(ParseShard(bad), std::invalid_argument) << bad;
  }
  // the hash is of the content: the same study spelled otherwise has the same one
  const Study again = Write(Scratch("plan2"), "# the same\n" + TinyStudy(4));
  EXPECT_EQ(again.hash, s.hash);
  EXPECT_NE(Write(Scratch("plan3"), TinyStudy(5)).hash, s.hash);
}

TEST(Study, ABadStudyFileIsRefusedNamingTheKey) {
  const fs::path dir = Scratch("bad");
  const auto error = [&](const std::string& text) {
    try {
      Write(dir, text);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string ok = TinyStudy(2);
  EXPECT_NE(error(ok + "seeds: 3\n").find("seeds: unknown key"), std::string::npos);
  EXPECT_NE(error(std::regex_replace(ok, std::regex("mass-scale=1.2"), "mass-scale=-1")).find("faults[1]"),
            std::string::npos);
  EXPECT_NE(error(std::regex_replace(ok, std::regex("\\[qp\\]"), "[qq]")).find("robots"), std::string::npos);
  EXPECT_NE(error(std::regex_replace(ok, std::regex("directions: 2"), "directions: 2.5")).find("directions"),
            std::string::npos);
  EXPECT_NE(error(std::regex_replace(ok, std::regex("step: 0.4"), "step: 0.1")).find("search"),
            std::string::npos);
  EXPECT_NE(error(std::regex_replace(ok, std::regex("durations: \\[0.1, 0.5\\]"), "durations: [0]")).find("durations"),
            std::string::npos);
  EXPECT_NE(error(std::regex_replace(ok, std::regex("robots: \\[[^\\]]*\\]"), "robots: [/no/robot.yaml]")).find("/no/robot.yaml"),
            std::string::npos);
}

TEST(Study, ThreeShardsMergedAreOneUnshardedRunByteForByte) {
  const fs::path dir = Scratch("merge");
  const Study s = Write(dir, TinyStudy(2));
  RunShard(s, {0, 1}, (dir / "one").string(), 2);
  const Merged one = Merge(s, (dir / "one").string(), 1);
  for (int i = 0; i < 3; ++i) RunShard(s, {i, 3}, (dir / "three").string(), 1);
  const Merged three = Merge(s, (dir / "three").string(), 3);
  EXPECT_EQ(one.searches, 8);
  EXPECT_EQ(one.csv, three.csv);
  EXPECT_EQ(one.json, three.json);
  // a row per search, in plan order
  EXPECT_EQ(std::count(one.csv.begin(), one.csv.end(), '\n'), 9);
  EXPECT_NE(one.csv.find("\n7,\"mass-scale=1.2\",dodo,qp,force"), std::string::npos) << one.csv;
  // a shard that is there twice, missing, or not finished is refused
  EXPECT_THROW(Merge(s, (dir / "three").string(), 2), std::runtime_error);
  fs::remove((dir / "three") / "shard-1-of-3.jsonl");
  EXPECT_THROW(Merge(s, (dir / "three").string(), 3), std::runtime_error);
  const fs::path j = dir / "three" / "shard-2-of-3.jsonl";
  std::string text = Read(j);
  text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // its last search gone
  testing::WriteFile(j.string(), text);
  try {
    Merge(s, (dir / "three").string(), 3);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  RunShard(s, {1, 3}, (dir / "three").string(), 1);
  try {
    Merge(s, (dir / "three").string(), 3);
    ADD_FAILURE() << "an incomplete journal merged";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("incomplete: 1 of its shard's 2"), std::string::npos) << e.what();
  }
  // a duplicated line
  RunShard(s, {2, 3}, (dir / "three").string(), 1);
  const std::string whole = Read(j);
  const std::string last = whole.substr(whole.rfind('\n', whole.size() - 2) + 1);
  testing::WriteFile(j.string(), whole + last);
  try {
    Merge(s, (dir / "three").string(), 3);
    ADD_FAILURE() << "a duplicated search merged";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
}

TEST(Study, AJournalOfAnotherStudyOrShardIsRefused) {
  const fs::path dir = Scratch("other");
  const Study s = Write(dir / "a", TinyStudy(1));
  RunShard(s, {0, 2}, (dir / "j").string(), 1);
  const Study other = Write(dir / "b", TinyStudy(1, "other"));
  try {
    RunShard(other, {0, 2}, (dir / "j").string(), 1);
    ADD_FAILURE() << "another study's journal was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("of another study"), std::string::npos) << e.what();
  }
  // a journal renamed to another shard's name
  fs::copy_file(dir / "j" / "shard-0-of-2.jsonl", dir / "j" / "shard-1-of-2.jsonl");
  try {
    RunShard(s, {1, 2}, (dir / "j").string(), 1);
    ADD_FAILURE() << "another shard's journal was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is of shard 0/2, not 1/2"), std::string::npos) << e.what();
  }
  // another poise
  std::string text = Read(dir / "j" / "shard-0-of-2.jsonl");
  text = std::regex_replace(text, std::regex("\"poise\":\"[^\"]*\""), "\"poise\":\"0.0.1\"");
  testing::WriteFile((dir / "j" / "shard-0-of-2.jsonl").string(), text);
  try {
    RunShard(s, {0, 2}, (dir / "j").string(), 1);
    ADD_FAILURE() << "another version's journal was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("written by poise 0.0.1"), std::string::npos) << e.what();
  }
}

// `poise study run` killed (SIGKILL) once its journal holds a search, then run again: it
// resumes without repeating a journaled search and ends with the journal an uninterrupted
// run writes (wall times aside).
TEST(Study, AShardKilledMidRunResumesToTheSameJournal) {
  const fs::path dir = Scratch("kill");
  const Study s = Write(dir, TinyStudy(3));
  RunShard(s, {0, 1}, (dir / "whole").string(), 1);
  const std::string whole = Read(dir / "whole" / "shard-0-of-1.jsonl");

  const std::string journal = (dir / "killed" / "shard-0-of-1.jsonl").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string study = (dir / "study.yaml").string(), out = (dir / "killed").string();
    execl(POISE_BINARY, POISE_BINARY, "study", "run", study.c_str(), "-d", out.c_str(), "-j", "1",
          "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait for the header and at least one search, then kill it mid-run
  int lines = 0;
  for (int k = 0; k < 600 && lines < 3; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::string now = Read(journal);
    lines = static_cast<int>(std::count(now.begin(), now.end(), '\n'));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  const std::string before = Read(journal);
  const int kept = static_cast<int>(std::count(before.begin(), before.end(), '\n')) - 1;
  ASSERT_GE(kept, 2);
  ASSERT_LT(kept, 12);
  const RunProgress p = RunShard(s, {0, 1}, (dir / "killed").string(), 2);
  EXPECT_EQ(p.resumed, kept);
  EXPECT_EQ(p.done, 12);
  EXPECT_EQ(WithoutWallTimes(Read(journal)), WithoutWallTimes(whole));
}

TEST(Study, TheCommandLinePlansRunsMergesAndTellsTheStatus) {
  const fs::path dir = Scratch("cli");
  testing::WriteFile((dir / "study.yaml").string(), TinyStudy(1));
  const std::string poise = std::string(POISE_BINARY) + " study ";
  const std::string study = (dir / "study.yaml").string(), out = (dir / "j").string();
  const testing::Outcome plan = testing::Shell(poise + "plan " + study);
  EXPECT_EQ(plan.code, 0) << plan.output;
  EXPECT_NE(plan.output.find("4 searches = 1 robots x 1 presets x 2 fault sets x 1 kinds x 2 durations x 1 directions"),
            std::string::npos)
      << plan.output;
  EXPECT_EQ(testing::Shell(poise + "run -q " + study + " -d " + out + " --shard 0/2").code, 0);
  const testing::Outcome half = testing::Shell(poise + "status " + study + " -d " + out + " --shards 2");
  EXPECT_NE(half.output.find("shard 1/2: not started (0 of 2)"), std::string::npos) << half.output;
  EXPECT_NE(half.output.find("2 of 4 searches (50%)"), std::string::npos) << half.output;
  const testing::Outcome early = testing::Shell(poise + "merge " + study + " -d " + out + " --shards 2");
  EXPECT_EQ(early.code, 2) << early.output;
  EXPECT_NE(early.output.find("shard-1-of-2.jsonl"), std::string::npos) << early.output;
  EXPECT_EQ(testing::Shell(poise + "run -q " + study + " -d " + out + " --shard 1/2").code, 0);
  const testing::Outcome merge = testing::Shell(poise + "merge " + study + " -d " + out + " --shards 2");
  EXPECT_EQ(merge.code, 0) << merge.output;
  EXPECT_TRUE(fs::exists(dir / "j" / "tiny.csv"));
  EXPECT_TRUE(fs::exists(dir / "j" / "tiny.json"));
  const testing::Outcome report = testing::Shell(poise + "report " + study + " -d " + out + " --shards 2");
  EXPECT_EQ(report.code, 0) << report.output;
  const std::string md = Read(dir / "j" / "tiny_report.md");
  EXPECT_NE(md.find("| dodo | qp | mass-scale=1.2 | force | 0.5 s |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "j" / "tiny_dodo_0.1_s.png"));
  EXPECT_TRUE(fs::exists(dir / "j" / "tiny_dodo_0.5_s.png"));
  const testing::Outcome bad = testing::Shell(poise + "run " + study + " --shard 2/2");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--shard '2/2'"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace poise::study
