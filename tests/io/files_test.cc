// Whole files and checked outputs (io/files.h): what is written is read back byte for byte,
// and every way a write or a read can fail is a FileError naming the file and the reason.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "poise/io/files.h"

namespace poise::io {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "poise-io-tests";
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

}  // namespace
}  // namespace poise::io
