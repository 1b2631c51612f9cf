#pragma once
// Drawing PNG plots with Debian's gnuplot: poise writes the data and a script, gnuplot
// renders. gnuplot is a well-kept plotting program; poise draws no pixels itself.
//
// Text from the user (titles, names, file paths) enters a script only through
// GnuplotQuote and GnuplotPath, so that gnuplot takes it as that text whatever it holds:
// gnuplot runs the command in `back-quotes` anywhere on a line but inside single-quoted
// strings, and opens '<cmd' and '|cmd' as pipes.

#include <string>
#include <utility>
#include <vector>

namespace poise::app {

// Runs gnuplot on the script text (its working directory is the caller's), without a shell;
// returns what it printed (warnings). Throws io::FileError when the script cannot be written
// to its temporary file, and std::runtime_error if gnuplot is missing or fails (with its
// status and output).
std::string RunGnuplot(const std::string& script, const std::string& what);

// Draws one PNG: gnuplot runs `set terminal <terminal>`, then the script, writing to the
// png's temporary name (io::TemporaryPathFor), which is put in place only once it holds a
// complete PNG. Throws io::FileError naming png when it cannot be written or gnuplot wrote
// no complete PNG, and what RunGnuplot throws; either way nothing is left under either name.
void DrawPng(const std::string& terminal, const std::string& script, const std::string& png);

// The text as a gnuplot string expression of exactly that text: single-quoted pieces (no
// substitution; a ' written ''), control characters (a newline would end the command) as
// double-quoted octal escapes joined to them with the '.' operator.
std::string GnuplotQuote(const std::string& s);

// A file path as a gnuplot string expression that opens that very file: GnuplotQuote of it,
// a relative path prefixed with "./" so that a leading '<' or '|' (a pipe), '$' (a data
// block), '~', '-', '+' or nothing at all (the previous file) is part of the name.
std::string GnuplotPath(const std::string& path);

// One curve of a polar plot: its points (angle in degrees, radius), closed by the caller if
// it should be, drawn as a dashed black line (a bound) or with points.
struct PolarCurve {
  std::string title;
  std::vector<std::pair<double, double>> points;
  bool dashed = false;
};

// A polar plot of the curves (radius unit in rtics_format, e.g. '%g N') to png, with the
// radial axis to 1.1x the largest radius; its data goes through a file beside png, removed
// afterwards. Throws what DrawPng throws.
void DrawPolarPlot(const std::string& title, const std::vector<PolarCurve>& curves,
                   const std::string& rtics_format, const std::string& png);

}  // namespace poise::app
