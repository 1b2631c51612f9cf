// The plots of `poise plot` and `poise push-sweep` from hostile input: no text from the user
// (a title, a file name, a robot's or a contact's name) runs a command in gnuplot, whatever
// characters it holds; a log that is not a complete poise log is refused before any figure
// is drawn, naming what is wrong; a PNG is reported written only when it was.
// Exit codes (apps/poise/exit_codes.h): 2 bad input, 5 a file that cannot be read or written.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/paths.h"
#include "support/shell.h"

namespace {

namespace fs = std::filesystem;
using poise::testing::Outcome;

const char* kFigures[3] = {"_com_error.png", "_com_wrench.png", "_contact_forces.png"};

// the text as one word for sh: in single quotes, a ' written '\''
std::string ShellWord(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("fixture: no '" + from + "'");
  return text.replace(at, from.size(), to);
}

// The text's lines with one cell replaced (line 0 is the header).
std::string EditCell(const std::string& text, int line, int column, const std::string& value) {
  std::string out;
  std::string row;
  std::istringstream in(text);
  for (int k = 0; std::getline(in, row); ++k) {
    if (k == line) {
      size_t begin = 0;
      for (int c = 0; c < column; ++c) begin = row.find(',', begin) + 1;
      row.replace(begin, row.find(',', begin) - begin, value);
    }
    out += row + "\n";
  }
  return out;
}

// The text's lines cut to their first n cells (as `cut -d, -f1-n`).
std::string FirstColumns(const std::string& text, int n) {
  std::string out;
  std::string row;
  std::istringstream in(text);
  while (std::getline(in, row)) {
    size_t end = 0;
    for (int commas = 0; end < row.size(); ++end) {
      if (row[end] == ',' && ++commas == n) break;
    }
    out += row.substr(0, end) + "\n";
  }
  return out;
}

// A folder of this test process with a good log of `poise run` in it.
class PlotInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / ("poise_plot_" + std::to_string(getpid()))).string();
    fs::create_directories(dir_);
    const Outcome o = Poise("run -q -t 1 -r " + ShellWord(poise::testing::DodoConfig()) +
                            " --log " + ShellWord(Path("good.csv")));
    if (o.code != 0) throw std::runtime_error("fixture: poise run failed: " + o.output);
    good_ = poise::testing::ReadTextFile(Path("good.csv"));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static std::string Path(const std::string& name) { return dir_ + "/" + name; }
  static void Write(const std::string& name, const std::string& text) {
    std::ofstream(Path(name), std::ios::binary) << text;
  }
  // poise with these arguments (already shell words), run in the folder
  static Outcome Poise(const std::string& args) {
    return poise::testing::Shell("cd " + ShellWord(dir_) + " && " + POISE_BINARY + " " + args);
  }
  // the files of the folder whose names begin with prefix
  static std::vector<std::string> FilesBeginning(const std::string& prefix) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) == 0) names.push_back(name);
    }
    return names;
  }
  static bool IsPng(const std::string& path) {
    return poise::testing::ReadTextFile(path).compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
  }
  static inline std::string dir_;   // the folder
  static inline std::string good_;  // the text of good.csv, a log of `poise run -t 1`
};

// Each vector would have run `touch MARK` in gnuplot: back-quotes (substituted even inside
// double-quoted strings), '<' and '|' (pipes) at the start of a file name, a newline ending
// the command. Every plot is still drawn, under the exact name asked for.
TEST_F(PlotInput, NoUserTextRunsACommand) {
  const std::string mark = Path("MARK");
  const std::string touch = "`touch " + mark + "`";
  // the marker works: gnuplot runs a back-quoted command inside double quotes
  Write("control.gp", "set title \"" + touch + "\"\n");
  ASSERT_EQ(poise::testing::Shell("gnuplot " + ShellWord(Path("control.gp"))).code, 0);
  ASSERT_TRUE(fs::exists(mark)) << "gnuplot no longer substitutes back-quotes; the test is moot";
  fs::remove(mark);

  struct Vector {
    std::string what;
    std::string args;    // poise's arguments, as shell words
    std::string prefix;  // the figures' path prefix, relative to the folder
  };
  const std::string hostile = "a'b\"c\\d\n" + touch + " $(touch " + mark + ") @x\\";
  // a file name holds no '/': its command names the marker relative to the folder
  const std::string named = "we`touch MARK`ird 'q' \"d\" $x";
  Write(named + ".csv", good_);
  Write("<touch MARK;x.csv", good_);
  // contact names in the header holding quotes, back-quotes, a backslash
  std::string header = good_.substr(0, good_.find('\n'));
  for (const char* kind : {"plan_left_", "meas_left_"}) {
    for (const char* axis : {"fx", "fy", "fz", "mx", "my", "mz"}) {
      const std::string col = std::string(kind) + axis;
      header = Replace(header, col, col.substr(0, 5) + "l'" + touch + "\"\\x_" + axis);
    }
  }
  Write("contacts.csv", header + good_.substr(good_.find('\n')));
  const std::vector<Vector> vectors = {
      {"--title", "plot good.csv -o t1 --title " + ShellWord(hostile), "t1"},
      {"the log's name (the default title and prefix)", "plot " + ShellWord(named + ".csv"), named},
      {"a log named '<command'", "plot '<touch MARK;x.csv' -o t2", "t2"},
      {"an output named '|command'", "plot good.csv -o '|touch MARK;y'", "|touch MARK;y"},
      {"an output with a newline", "plot good.csv -o " + ShellWord("n\nset output '|touch MARK'"),
       "n\nset output '|touch MARK'"},
      {"contact names", "plot contacts.csv -o t3", "t3"},
  };
  for (const Vector& v : vectors) {
    const Outcome o = Poise(v.args);
    EXPECT_EQ(o.code, 0) << v.what << "\n" << o.output;
    EXPECT_FALSE(fs::exists(mark)) << v.what << " ran a command";
    for (const char* figure : kFigures) {
      EXPECT_TRUE(IsPng(Path(v.prefix + figure))) << v.what << ": " << v.prefix + figure;
    }
    fs::remove(mark);
  }

  // push-sweep's polar plot: the robot's name in its title, the -o path
  Write("evil.yaml",
        Replace(Replace(poise::testing::ReadTextFile(poise::testing::DodoConfig()), "name: dodo",
                        "name: \"dodo" + touch + "'q\""),
                "model: dodo.xml", "model: " + poise::testing::SourcePath("models/dodo/dodo.xml")));
  const std::string out = "|touch MARK;" + touch + "s";
  const Outcome o = Poise(
      "push-sweep -r evil.yaml --presets qp --durations 0.1 --directions 3 "
      "--max-factor 0.2 --step 0.1 --resolution 0.1 -j 1 -o " +
      ShellWord(out));
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_FALSE(fs::exists(mark)) << "push-sweep ran a command";
  EXPECT_TRUE(IsPng(Path(out + "_0.1.png"))) << o.output;
  EXPECT_FALSE(fs::exists(Path(out + "_0.1.png.dat")));
}

// A log of only its header draws nothing: an error, and no PNG under any name.
TEST_F(PlotInput, AHeaderOnlyLogLeavesNoPng) {
  Write("header_only.csv", good_.substr(0, good_.find('\n') + 1));
  const Outcome o = Poise("plot header_only.csv");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("no rows"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("wrote"), std::string::npos) << o.output;
  EXPECT_EQ(FilesBeginning("header_only_"), std::vector<std::string>());
}

// An output gnuplot cannot write is a file error naming it; nothing is reported written.
TEST_F(PlotInput, AnOutputInAMissingFolderIsAFileError) {
  const std::string prefix = Path("no_such_folder/x");
  const Outcome o = Poise("plot good.csv -o " + ShellWord(prefix));
  EXPECT_EQ(o.code, 5) << o.output;
  EXPECT_NE(o.output.find("file error: cannot write '" + prefix + "_com_error.png'"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("No such file or directory"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("wrote"), std::string::npos) << o.output;
}

// A figure's name that is a pipe without a reader is a file error at once, not a wait for
// a reader without end; the pipe stays a pipe.
TEST_F(PlotInput, AnOutputPipeWithoutAReaderIsAFileError) {
  const std::string fifo = Path("piped_com_error.png");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const Outcome o = poise::testing::Shell("cd " + ShellWord(dir_) + " && timeout 60 " +
                                          POISE_BINARY + " plot good.csv -o piped");
  EXPECT_EQ(o.code, 5) << o.output;
  EXPECT_NE(o.output.find("cannot write 'piped_com_error.png': no reader on the pipe"),
            std::string::npos)
      << o.output;
  EXPECT_TRUE(fs::is_fifo(fs::status(fifo)));
}

// A log cut short of the columns a figure draws is refused naming them, before any figure.
TEST_F(PlotInput, MissingColumnsAreNamed) {
  Write("cut.csv", FirstColumns(good_, 20));
  const Outcome o = Poise("plot cut.csv");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("meas_left_fx, meas_left_fy, meas_left_fz"), std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("wrote"), std::string::npos) << o.output;
  EXPECT_EQ(FilesBeginning("cut_"), std::vector<std::string>());

  Write("no_wrench.csv", Replace(good_, "Fd_my", "Fd_why"));
  const Outcome w = Poise("plot no_wrench.csv");
  EXPECT_EQ(w.code, 2) << w.output;
  EXPECT_NE(w.output.find("the COM wrench figure needs Fd_my"), std::string::npos) << w.output;
}

// A log that cannot be read is a file error with the reason (a path naming nothing is bad
// input, as for every input); a file that is not a poise log says what is wrong and where.
TEST_F(PlotInput, LogsThatCannotBeReadOrAreNotLogsSayWhy) {
  fs::create_directories(Path("a_folder"));
  Write("empty.csv", "");
  Write("hello.csv", "hello\n");
  Write("word.csv", EditCell(good_, 3, 5, "abc"));  // com_err_x
  Write("nan.csv", EditCell(good_, 4, 9, "nan"));   // Fd_fy
  Write("blank.csv", EditCell(good_, 5, 0, ""));    // t
  Write("short.csv", good_ + "1,2\n");
  // the time axis: going back, out of a run's range, never advancing
  Write("back.csv", EditCell(good_, 10, 0, "0.0001"));
  Write("minus.csv", EditCell(good_, 3, 0, "-1e308"));
  std::string constant;
  std::istringstream rows(good_);
  for (std::string row; std::getline(rows, row);) {
    constant += (constant.empty() ? row : "0.5000" + row.substr(row.find(','))) + "\n";
  }
  Write("constant.csv", constant);
  struct Case {
    std::string args;
    int code;
    std::string needle;
  };
  const std::vector<Case> cases = {
      {"plot no_such.csv", 2, "log 'no_such.csv' does not exist"},
      {"plot ''", 2, "log '' does not exist"},
      {"plot a_folder", 5, "file error: log 'a_folder' is a directory"},
      {"plot empty.csv", 2, "log 'empty.csv' is empty"},
      {"plot hello.csv", 2, "'hello.csv' is not a poise run log"},
      {"plot word.csv", 2, "line 4, column 'com_err_x': 'abc' is not a number"},
      {"plot nan.csv", 2, "line 5, column 'Fd_fy': 'nan' is not finite"},
      {"plot blank.csv", 2, "line 6, column 't': '' is empty"},
      {"plot short.csv", 2, "line 1002: 2 cells, the header has"},
      {"plot back.csv", 2, "line 11, column 't': '0.0001' is before line 10's"},
      {"plot minus.csv", 2, "line 4, column 't': '-1e308' is not a run's time"},
      {"plot constant.csv", 2, "column 't' stays at 0.5 s over its 1000 rows"},
  };
  for (const Case& c : cases) {
    const Outcome o = Poise(c.args);
    EXPECT_EQ(o.code, c.code) << c.args << "\n" << o.output;
    EXPECT_NE(o.output.find(c.needle), std::string::npos) << c.args << "\n" << o.output;
    EXPECT_EQ(o.output.find("wrote"), std::string::npos) << c.args << "\n" << o.output;
  }
}

// With fewer than 3 directions there is no polar plot, and push-sweep says so.
TEST_F(PlotInput, PushSweepOfTwoDirectionsSaysThereIsNoPolarPlot) {
  const Outcome o = Poise("push-sweep -r " + ShellWord(poise::testing::DodoConfig()) +
                          " --presets qp --durations 0.1 --directions 2 "
                          "--max-factor 0.2 --step 0.1 --resolution 0.1 -j 1 -o two");
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("no polar plot drawn: a polar plot needs --directions 3 or more"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(Path("two_0.1.png")));
}

}  // namespace
