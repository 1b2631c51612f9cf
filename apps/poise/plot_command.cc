// `poise plot`: the report's figures (its Fig. 16 and 18) from a `poise run` log: COM
// position error, desired COM force and moment, planned and measured contact forces.

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "gnuplot.h"
#include "poise/io/files.h"
#include "poise/sim/limits.h"

namespace poise::app {

namespace {

struct PlotArgs {
  std::string log;
  std::string out;
  std::string title;
};

const char* kAxes[3] = {"x", "y", "z"};

// One figure and the log columns it draws.
struct Figure {
  std::string name;                  // "contact forces"
  std::vector<std::string> columns;  // every column its series read
};

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t begin = 0;
  for (;;) {
    const size_t comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) return cells;
    begin = comma + 1;
  }
}

// the line without its end ('\n' taken by getline, a '\r' of a CRLF file)
bool ReadLine(std::ifstream& in, std::string* line) {
  if (!std::getline(in, *line)) return false;
  if (!line->empty() && line->back() == '\r') line->pop_back();
  return true;
}

// Opens the log: a path that names nothing is bad input; a directory or a file that may
// not be read is a file error naming the reason.
std::ifstream OpenLog(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::invalid_argument("log '" + path + "' does not exist");
  }
  io::RequireRegularFile(path, "log");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::ErrorOf("cannot read log", path);
  return in;
}

// The header's column names, checked to be a poise run log's.
std::vector<std::string> ReadHeader(std::ifstream& in, const std::string& path) {
  std::string line;
  if (!ReadLine(in, &line)) {
    if (in.bad()) throw io::ErrorOf("cannot read log", path);
    throw std::runtime_error("log '" + path + "' is empty, not a poise run log");
  }
  const std::vector<std::string> cols = SplitCells(line);
  if (cols.size() < 2 || cols[0] != "t" || cols[1] != "phase") {
    throw std::runtime_error("'" + path +
                             "' is not a poise run log: its first line is not a header "
                             "beginning t,phase,com_x,...");
  }
  return cols;
}

// contact names from the plan_<name>_f? and meas_<name>_f? columns, in the header's order
std::vector<std::string> ContactNames(const std::vector<std::string>& cols) {
  std::vector<std::string> names;
  for (const std::string& c : cols) {
    const bool force = c.size() > 8 && c.compare(c.size() - 3, 2, "_f") == 0 &&
                       std::string("xyz").find(c.back()) != std::string::npos;
    if (!force || (c.rfind("plan_", 0) != 0 && c.rfind("meas_", 0) != 0)) continue;
    const std::string name = c.substr(5, c.size() - 8);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

// The three figures and their columns; throws naming the columns the header lacks.
std::vector<Figure> Figures(const std::vector<std::string>& cols,
                            const std::vector<std::string>& contacts, const std::string& path) {
  std::vector<Figure> figures(3);
  figures[0].name = "COM error";
  figures[1].name = "COM wrench";
  figures[2].name = "contact forces";
  for (const char* a : kAxes) {
    figures[0].columns.push_back(std::string("com_err_") + a);
    figures[1].columns.push_back(std::string("Fd_f") + a);
  }
  for (const char* a : kAxes) figures[1].columns.push_back(std::string("Fd_m") + a);
  for (const std::string& c : contacts) {
    for (const char* a : kAxes) figures[2].columns.push_back("plan_" + c + "_f" + a);
    for (const char* a : kAxes) figures[2].columns.push_back("meas_" + c + "_f" + a);
  }
  // every figure's missing columns, in one message
  std::string missing;
  for (const Figure& f : figures) {
    std::string names;
    for (const std::string& c : f.columns) {
      if (std::find(cols.begin(), cols.end(), c) != cols.end()) continue;
      names += (names.empty() ? "" : ", ") + c;
    }
    if (f.columns.empty()) names = "plan_<contact>_fx, ... (no contact has any)";
    if (names.empty()) continue;
    missing += fmt::format("{}the {} figure needs {}", missing.empty() ? "" : "; ", f.name, names);
  }
  if (!missing.empty()) throw std::runtime_error("log '" + path + "' lacks columns: " + missing);
  return figures;
}

// Checks every row: as many cells as the header, each cell that a figure draws a finite
// number, the time in [0, kMaxRunDuration] s and never going back. Throws naming the line and
// column; also when there is no row at all, or the time never advances.
void CheckRows(std::ifstream& in, const std::string& path, const std::vector<std::string>& cols,
               const std::vector<Figure>& figures) {
  std::vector<size_t> drawn = {0};  // t
  for (const Figure& f : figures) {
    for (const std::string& c : f.columns) {
      drawn.push_back(static_cast<size_t>(std::find(cols.begin(), cols.end(), c) - cols.begin()));
    }
  }
  std::string line;
  int rows = 0;
  double first_t = 0, last_t = 0;
  int last_t_line = 0;
  for (int number = 2; ReadLine(in, &line); ++number) {
    if (line.empty()) continue;  // gnuplot's break between blocks
    // gnuplot joins "a,b" into one cell; a poise log has no quotes
    if (line.find('"') != std::string::npos) {
      throw std::runtime_error(
          fmt::format("log '{}' line {}: a '\"' (a poise run log has none)", path, number));
    }
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != cols.size()) {
      throw std::runtime_error(fmt::format("log '{}' line {}: {} cells, the header has {} columns",
                                           path, number, cells.size(), cols.size()));
    }
    for (const size_t k : drawn) {
      const std::string& cell = cells[k];
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      const char* problem = cell.empty()                        ? "is empty"
                            : end != cell.c_str() + cell.size() ? "is not a number"
                            : !std::isfinite(v)                 ? "is not finite"
                                                                : nullptr;
      if (problem != nullptr) {
        throw std::runtime_error(fmt::format("log '{}' line {}, column '{}': '{}' {}", path, number,
                                             cols[k], cell, problem));
      }
    }
    // the time axis: a run's time, from 0 on; a repeat is let through, since a log's 0.1 ms
    // resolution repeats the times of a timestep below that
    const double t = std::strtod(cells[0].c_str(), nullptr);
    if (!(t >= 0 && t <= sim::kMaxRunDuration)) {
      throw std::runtime_error(fmt::format(
          "log '{}' line {}, column 't': '{}' is not a run's time (0 to {:g} s)", path, number,
          cells[0], sim::kMaxRunDuration));
    }
    if (rows > 0 && t < last_t) {
      throw std::runtime_error(fmt::format(
          "log '{}' line {}, column 't': '{}' is before line {}'s {:g} s: the time goes back",
          path, number, cells[0], last_t_line, last_t));
    }
    if (rows == 0) first_t = t;
    last_t = t;
    last_t_line = number;
    ++rows;
  }
  if (in.bad()) throw io::ErrorOf("cannot read log", path);
  if (rows == 0) throw std::runtime_error("log '" + path + "' has a header but no rows");
  if (rows > 1 && last_t == first_t) {
    throw std::runtime_error(fmt::format(
        "log '{}': column 't' stays at {:g} s over its {} rows: the time never advances", path,
        first_t, rows));
  }
}

// the settings every figure shares, after `set terminal` and `set output`
const char kSettings[] =
    "set datafile separator ','\nset grid lc rgb '#dddddd'\nset key outside right top\n"
    "set xlabel 'time (s)'\n";

std::string Terminal(int width, int height) {
  return fmt::format("pngcairo size {},{} font 'DejaVu Sans,11'", width, height);
}

// one column over time, by its number in the log (the header's names may hold anything)
class Series {
 public:
  Series(const std::string& log, const std::vector<std::string>& cols)
      : log_(GnuplotPath(log)), cols_(cols) {}
  std::string operator()(const std::string& col, const std::string& title, const std::string& style,
                         const std::string& scale = "") const {
    return fmt::format("{} skip 1 using {}:({}${}) with lines {} title {}", log_, Number("t"),
                       scale, Number(col), style, GnuplotQuote(title));
  }

 private:
  size_t Number(const std::string& col) const {
    return static_cast<size_t>(std::find(cols_.begin(), cols_.end(), col) - cols_.begin()) + 1;
  }
  std::string log_;
  const std::vector<std::string>& cols_;
};

int RunPlot(const PlotArgs& a) {
  // the figures may not overwrite the log they are drawn from
  const std::string prefix =
      a.out.empty() ? (std::filesystem::path(a.log).replace_extension("").string()) : a.out;
  RefuseClashingFiles({{"the COM error figure", prefix + "_com_error.png"},
                       {"the COM wrench figure", prefix + "_com_wrench.png"},
                       {"the contact forces figure", prefix + "_contact_forces.png"}},
                      {{"the log", a.log}});
  // the log checked whole before any figure is drawn
  std::ifstream in = OpenLog(a.log);
  const std::vector<std::string> cols = ReadHeader(in, a.log);
  const std::vector<std::string> contacts = ContactNames(cols);
  CheckRows(in, a.log, cols, Figures(cols, contacts, a.log));
  in.close();

  const std::string title =
      a.title.empty() ? std::filesystem::path(a.log).filename().string() : a.title;
  const Series series(a.log, cols);
  const char* colors[3] = {"lc rgb '#d62728'", "lc rgb '#2ca02c'", "lc rgb '#1f77b4'"};
  const auto draw = [](const std::string& terminal, const std::string& script,
                       const std::string& png) {
    DrawPng(terminal, script, png);
    std::printf("wrote %s\n", png.c_str());
  };

  // COM position error (report Fig. 16a / 18a), in mm
  {
    std::string s = kSettings;
    s += fmt::format("set title {} noenhanced\nset ylabel 'COM error, target - actual (mm)'\nplot ",
                     GnuplotQuote(title + ": COM position error"));
    for (int k = 0; k < 3; ++k) {
      s += (k ? ", " : "") + series(std::string("com_err_") + kAxes[k], kAxes[k],
                                    std::string("lw 2 ") + colors[k], "1000*");
    }
    draw(Terminal(1000, 500), s, prefix + "_com_error.png");
  }
  // desired COM wrench (report Fig. 16b / 18b): force and moment, two panels
  {
    std::string s = kSettings;
    s += fmt::format("set multiplot layout 2,1 title {} noenhanced\n",
                     GnuplotQuote(title + ": desired COM wrench (ground on robot)"));
    s += "set ylabel 'force (N)'\nplot ";
    for (int k = 0; k < 3; ++k) {
      s += (k ? ", " : "") + series(std::string("Fd_f") + kAxes[k], std::string("f_") + kAxes[k],
                                    std::string("lw 2 ") + colors[k]);
    }
    s += "\nset ylabel 'moment (N m)'\nplot ";
    for (int k = 0; k < 3; ++k) {
      s += (k ? ", " : "") + series(std::string("Fd_m") + kAxes[k], std::string("m_") + kAxes[k],
                                    std::string("lw 2 ") + colors[k]);
    }
    draw(Terminal(1000, 800), s + "\nunset multiplot", prefix + "_com_wrench.png");
  }
  // contact forces, planned (solid) vs measured (dashed), per foot (report Fig. 16c / 18c)
  {
    std::string s = kSettings;
    s += fmt::format("set multiplot layout {},1 title {} noenhanced\n", contacts.size(),
                     GnuplotQuote(title + ": contact forces, planned (solid) and measured "
                                          "by MuJoCo (dashed)"));
    for (const std::string& c : contacts) {
      s += fmt::format("set ylabel {} noenhanced\nplot ", GnuplotQuote(c + " foot force (N)"));
      for (int k = 0; k < 3; ++k) {
        s += (k ? ", " : "") + series("plan_" + c + "_f" + kAxes[k],
                                      std::string("planned f_") + kAxes[k],
                                      std::string("lw 2 ") + colors[k]);
        s += ", " + series("meas_" + c + "_f" + kAxes[k], std::string("measured f_") + kAxes[k],
                           std::string("lw 1 dt 2 ") + colors[k]);
      }
      s += "\n";
    }
    draw(Terminal(1000, 380 * static_cast<int>(contacts.size()) + 60), s + "unset multiplot",
         prefix + "_contact_forces.png");
  }
  return kExitOk;
}

}  // namespace

void AddPlotCommand(CLI::App& app, std::function<int()>* action) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Draw the report's figures from a `poise run --log` CSV as PNG (with gnuplot): COM "
      "position error, desired COM force and moment, and planned vs measured contact forces "
      "per foot, over time. Writes <out>_com_error.png, <out>_com_wrench.png and "
      "<out>_contact_forces.png.");
  cmd->add_option("log", a->log, "the CSV log of `poise run --log`")->required();
  cmd->add_option("--out,-o", a->out, "output path prefix (default: the log without .csv)");
  cmd->add_option("--title", a->title, "title prefix (default: the log's file name)");
  cmd->callback([a, action]() { *action = [a]() { return RunPlot(*a); }; });
}

}  // namespace poise::app
