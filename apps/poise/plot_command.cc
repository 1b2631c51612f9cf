// `poise plot`: the report's figures (its Fig. 16 and 18) from a `poise run` log: COM
// position error, desired COM force and moment, planned and measured contact forces.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "exit_codes.h"
#include "gnuplot.h"

namespace poise::app {

namespace {

struct PlotArgs {
  std::string log;
  std::string out;
  std::string title;
};

std::vector<std::string> ReadHeader(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read log '" + path + "'");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) cols.push_back(c);
  if (cols.empty() || cols.front() != "t" || cols.size() < 8) {
    throw std::runtime_error("'" + path + "' is not a poise run log (no t,phase,com_... header)");
  }
  return cols;
}

bool Has(const std::vector<std::string>& cols, const std::string& c) {
  return std::find(cols.begin(), cols.end(), c) != cols.end();
}

// contact names from the plan_<name>_fx columns
std::vector<std::string> ContactNames(const std::vector<std::string>& cols) {
  std::vector<std::string> names;
  for (const std::string& c : cols) {
    if (c.rfind("plan_", 0) == 0 && c.size() > 8 && c.substr(c.size() - 3) == "_fx") {
      names.push_back(c.substr(5, c.size() - 8));
    }
  }
  return names;
}

std::string Header(const std::string& png, int width, int height) {
  return fmt::format(
      "set terminal pngcairo size {},{} font 'DejaVu Sans,11'\nset output {}\n"
      "set datafile separator ','\nset grid lc rgb '#dddddd'\nset key outside right top\n"
      "set xlabel 'time (s)'\n",
      width, height, GnuplotQuote(png));
}

std::string Series(const std::string& log, const std::string& col, const std::string& title,
                   const std::string& style) {
  return fmt::format("{} using (column('t')):(column('{}')) every ::1 with lines {} title {}",
                     GnuplotQuote(log), col, style, GnuplotQuote(title));
}

int RunPlot(const PlotArgs& a) {
  const std::vector<std::string> cols = ReadHeader(a.log);
  const std::string prefix =
      a.out.empty() ? (std::filesystem::path(a.log).replace_extension("").string()) : a.out;
  const std::string title = a.title.empty() ? std::filesystem::path(a.log).filename().string()
                                            : a.title;
  const char* colors[3] = {"lc rgb '#d62728'", "lc rgb '#2ca02c'", "lc rgb '#1f77b4'"};
  const char* axes[3] = {"x", "y", "z"};
  std::vector<std::string> written;

  // COM position error (report Fig. 16a / 18a), in mm
  {
    const std::string png = prefix + "_com_error.png";
    std::string s = Header(png, 1000, 500);
    s += fmt::format("set title {} noenhanced\nset ylabel 'COM error, target - actual (mm)'\nplot ",
                     GnuplotQuote(title + ": COM position error"));
    for (int k = 0; k < 3; ++k) {
      s += fmt::format(
          "{}{} using (column('t')):(1000*column('com_err_{}')) every ::1 with lines lw 2 {} "
          "title '{}'",
          k ? ", " : "", GnuplotQuote(a.log), axes[k], colors[k], axes[k]);
    }
    RunGnuplot(s + "\n", png);
    written.push_back(png);
  }
  // desired COM wrench (report Fig. 16b / 18b): force and moment, two panels
  {
    const std::string png = prefix + "_com_wrench.png";
    std::string s = Header(png, 1000, 800);
    s += fmt::format("set multiplot layout 2,1 title {} noenhanced\n",
                     GnuplotQuote(title + ": desired COM wrench (ground on robot)"));
    s += "set ylabel 'force (N)'\nplot ";
    for (int k = 0; k < 3; ++k) {
      s += (k ? ", " : "") + Series(a.log, std::string("Fd_f") + axes[k], std::string("f_") + axes[k],
                                    std::string("lw 2 ") + colors[k]);
    }
    s += "\nset ylabel 'moment (N m)'\nplot ";
    for (int k = 0; k < 3; ++k) {
      s += (k ? ", " : "") + Series(a.log, std::string("Fd_m") + axes[k], std::string("m_") + axes[k],
                                    std::string("lw 2 ") + colors[k]);
    }
    RunGnuplot(s + "\nunset multiplot\n", png);
    written.push_back(png);
  }
  // contact forces, planned (solid) vs measured (dashed), per foot (report Fig. 16c / 18c)
  const std::vector<std::string> contacts = ContactNames(cols);
  if (!contacts.empty()) {
    const std::string png = prefix + "_contact_forces.png";
    std::string s = Header(png, 1000, 380 * static_cast<int>(contacts.size()) + 60);
    s += fmt::format("set multiplot layout {},1 title {} noenhanced\n", contacts.size(),
                     GnuplotQuote(title + ": contact forces, planned (solid) and measured "
                                          "by MuJoCo (dashed)"));
    for (const std::string& c : contacts) {
      s += fmt::format("set ylabel '{} foot force (N)'\nplot ", c);
      for (int k = 0; k < 3; ++k) {
        s += (k ? ", " : "") + Series(a.log, "plan_" + c + "_f" + axes[k],
                                      std::string("planned f_") + axes[k],
                                      std::string("lw 2 ") + colors[k]);
        if (Has(cols, "meas_" + c + "_f" + axes[k])) {
          s += ", " + Series(a.log, "meas_" + c + "_f" + axes[k],
                             std::string("measured f_") + axes[k],
                             std::string("lw 1 dt 2 ") + colors[k]);
        }
      }
      s += "\n";
    }
    RunGnuplot(s + "unset multiplot\n", png);
    written.push_back(png);
  }
  for (const std::string& w : written) std::printf("wrote %s\n", w.c_str());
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
