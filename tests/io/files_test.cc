// Whole files and checked outputs (io/files.h): what is written is read back byte for byte,
// and every way a write or a read can fail is a FileError naming the file and the reason.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "poise/io/files.h"

namespace poise::io {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("poise-io-tests-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// The message of the FileError f() throws; fails the test when it throws none.
template <typename F>
std::string FileErrorOf(F f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no FileError";
  return "";
}

TEST(Files, WhatIsWrittenIsReadBack) {
  const std::string path = TempPath("round_trip.txt");
  std::string text = "a,b\n1,2\n";
  text.push_back('\0');  // bytes, not C strings
  text += std::string(100000, 'x');
  WriteTextFile(path, text);
  EXPECT_EQ(ReadTextFile(path), text);
  OutputFile out(path);
  out.Write("one ");
  out.Write("two\n");
  out.Close();
  EXPECT_EQ(ReadTextFile(path), "one two\n");
}

TEST(Files, AFullDeviceIsAnErrorNotAWrite) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  EXPECT_NE(FileErrorOf([] { WriteTextFile("/dev/full", "x"); }).find("No space left"),
            std::string::npos);
  // a log that fills its buffer fails on a write; a short one on Close()
  const std::string big(1 << 20, 'y');
  EXPECT_NE(FileErrorOf([&] {
              OutputFile out("/dev/full");
              out.Write(big);
              out.Close();
            }).find("/dev/full"),
            std::string::npos);
}

TEST(Files, DirectoriesAndMissingFoldersAreNamed) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_NE(FileErrorOf([&] { WriteTextFile(dir, "x"); }).find("is a directory"),
            std::string::npos);
  EXPECT_NE(FileErrorOf([&] { ReadTextFile(dir, "robot config"); }).find("robot config '" + dir),
            std::string::npos);
  const std::string missing = dir + "/poise-no-such-folder/x.csv";
  EXPECT_NE(FileErrorOf([&] { OutputFile out(missing); }).find(missing), std::string::npos);
  EXPECT_NE(FileErrorOf([&] { ReadTextFile(missing); }).find("does not exist"), std::string::npos);
}

TEST(Files, AClosedFileTakesNoMoreWrites) {
  OutputFile out(TempPath("closed.txt"));
  out.Close();
  out.Close();  // a second Close is harmless
  EXPECT_NE(FileErrorOf([&] { out.Write("late"); }).find("closed"), std::string::npos);
}

// A file appears under its name only whole: it is written beside it as '.incomplete' and
// renamed by Close(); one abandoned before Close() leaves the earlier file as it was.
TEST(Files, AFileIsRenamedIntoPlaceOnlyWhenComplete) {
  namespace fs = std::filesystem;
  const std::string path = TempPath("atomic.txt");
  WriteTextFile(path, "old\n");
  EXPECT_FALSE(fs::exists(path + ".incomplete"));
  {
    OutputFile out(path);
    out.Write("new, half");
    EXPECT_EQ(ReadTextFile(path), "old\n");
    EXPECT_TRUE(fs::exists(path + ".incomplete"));
  }
  EXPECT_EQ(ReadTextFile(path), "old\n");
  EXPECT_FALSE(fs::exists(path + ".incomplete"));
  OutputFile out(path);
  out.Write("new\n");
  out.Close();
  EXPECT_EQ(ReadTextFile(path), "new\n");
  EXPECT_FALSE(fs::exists(path + ".incomplete"));
}

// An output that is a symlink keeps it: the link's target gets the content (written beside
// the target and renamed onto it), a dangling link's target is created, and a loop is an
// error naming the path; renamed over the link, the file would replace the link itself.
TEST(Files, ASymlinkedOutputWritesItsTarget) {
  namespace fs = std::filesystem;
  const std::string dir = TempPath("links");
  fs::remove_all(dir);
  fs::create_directories(dir + "/elsewhere");
  const std::string target = dir + "/elsewhere/target.csv", link = dir + "/link.csv";
  WriteTextFile(target, "old\n");
  fs::create_symlink("elsewhere/target.csv", link);  // relative, as `ln -s` makes them
  {
    OutputFile out(link);
    out.Write("new\n");
    EXPECT_TRUE(fs::exists(target + ".incomplete"));
    EXPECT_FALSE(fs::exists(link + ".incomplete"));
    out.Close();
  }
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(ReadTextFile(target), "new\n");
  EXPECT_FALSE(fs::exists(target + ".incomplete"));
  // a dangling link: its target is created, the link stays
  const std::string dangling = dir + "/dangling.csv";
  fs::create_symlink(dir + "/elsewhere/created.csv", dangling);
  WriteTextFile(dangling, "made\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dangling)));
  EXPECT_EQ(ReadTextFile(dir + "/elsewhere/created.csv"), "made\n");
  // a loop
  fs::create_symlink(dir + "/loop_b", dir + "/loop_a");
  fs::create_symlink(dir + "/loop_a", dir + "/loop_b");
  EXPECT_NE(FileErrorOf([&] { WriteTextFile(dir + "/loop_a", "x"); })
                .find("'" + dir + "/loop_a': Too many levels of symbolic links"),
            std::string::npos);
  EXPECT_NE(FileErrorOf([&] { RequireWritable(dir + "/loop_a"); }).find("loop_a"),
            std::string::npos);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/loop_a")));
  fs::remove_all(dir);
}

// A pipe with no reader is an error at once (opening it for writing would wait for one);
// with a reader, and as a symlink's target, it is written directly.
TEST(Files, APipeWithoutAReaderIsAnErrorNotAWait) {
  namespace fs = std::filesystem;
  const std::string fifo = TempPath("no_reader.fifo"), link = TempPath("no_reader_link.csv");
  fs::remove(fifo);
  fs::remove(link);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(fifo, link);
  EXPECT_NE(FileErrorOf([&] { WriteTextFile(fifo, "x"); }).find("'" + fifo + "': no reader on the pipe"),
            std::string::npos);
  EXPECT_NE(FileErrorOf([&] { OutputFile out(link); }).find("no reader on the pipe"),
            std::string::npos);
  EXPECT_NE(FileErrorOf([&] { std::fclose(OpenForWriting(fifo)); }).find("no reader"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fs::status(fifo)));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  // a reader (this process's own read end): the text goes through
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  WriteTextFile(link, "through\n");
  char buf[16] = {};
  EXPECT_EQ(read(reader, buf, sizeof buf), 8);
  EXPECT_EQ(std::string(buf), "through\n");
  close(reader);
  RequireWritable(fifo);  // a pipe passes the check (it is written directly)
  fs::remove(link);
  fs::remove(fifo);
}

// RequireWritable finds before any work what would fail after it, and leaves no file.
TEST(Files, AnOutputIsCheckedBeforeTheWork) {
  namespace fs = std::filesystem;
  const std::string dir = TempPath("checked");
  fs::remove_all(dir);
  EXPECT_NE(FileErrorOf([&] { RequireWritable(dir + "/x.csv"); }).find("No such file or directory"),
            std::string::npos);
  RequireWritable(dir + "/a/b/x.csv", true);  // the folder is created
  EXPECT_TRUE(fs::is_directory(dir + "/a/b"));
  EXPECT_TRUE(fs::is_empty(dir + "/a/b"));
  EXPECT_NE(FileErrorOf([&] { RequireWritable(dir + "/a"); }).find("it is a directory"),
            std::string::npos);
  EXPECT_NE(FileErrorOf([&] { RequireWritable("/proc/poise-no-such/x.csv", true); })
                .find("cannot create the folder of '/proc/poise-no-such/x.csv'"),
            std::string::npos);
  WriteTextFile(dir + "/a/b/x.csv", "kept\n");
  RequireWritable(dir + "/a/b/x.csv");
  EXPECT_EQ(ReadTextFile(dir + "/a/b/x.csv"), "kept\n");
  EXPECT_FALSE(fs::exists(dir + "/a/b/x.csv.incomplete"));
  if (fs::exists("/dev/null")) RequireWritable("/dev/null");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace poise::io
