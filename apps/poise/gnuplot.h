#pragma once
// Drawing PNG plots with Debian's gnuplot: poise writes the data and a script, gnuplot
// renders. gnuplot is a well-kept plotting program; poise draws no pixels itself.

#include <string>

namespace poise::app {

// Runs gnuplot on the script text (its working directory is the caller's). Throws
// std::runtime_error with gnuplot's exit status if it is missing or fails.
void RunGnuplot(const std::string& script, const std::string& what);

// Quotes a string for a gnuplot script.
std::string GnuplotQuote(const std::string& s);

}  // namespace poise::app
