#pragma once
// A per-tick CSV log of a run: COM, its error, desired wrench, the capture-point law's
// centre of pressure, planned wrenches, the contact wrenches MuJoCo measured, joint torques,
// solver status and time, the applied push, where each foot is, the base's orientation
// error, and where each foot is sent and how far it is turned from its held orientation.

#include <string>

#include "poise/io/files.h"

#include "poise/sim/runner.h"

namespace poise::sim {

class CsvLog {
 public:
  // Opens the file and writes the header for this runner's robot. every_n: log one tick
  // in every_n (>= 1). timing: include the control_us column (wall time, the one column that
  // differs between identical runs). Throws io::FileError naming the file if it cannot
  // be written.
  CsvLog(const std::string& path, const Runner& runner, int every_n = 1, bool timing = true);
  // Appends the runner's last tick (a no-op on ticks skipped by every_n); throws
  // io::FileError when the write fails.
  void Write(const Runner& runner);
  // Flushes and closes the file; throws io::FileError when that fails (a full disk).
  void Close() { out_.Close(); }

 private:
  io::OutputFile out_;
  int every_n_;
  bool timing_;
  long tick_ = 0;
};

}  // namespace poise::sim
