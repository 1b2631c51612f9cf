#pragma once
// Scripted input for the viewer, so a test can drive it without a person: one event per
// line, run one after another, each taking some frames.
//
//   key NAME                 press a key (space, n, backspace, minus, equal, left, right,
//                            up, down, 0-9, a-z, f1, escape)
//   drag body=B dx=X dy=Y frames=N [horizontal] [twist]
//                            grab body B at its COM, as Ctrl + right drag does, and move
//                            the mouse by (X, Y) window heights over N frames, then let go
//   drag at=RX:RY dx=X dy=Y frames=N [horizontal] [twist]
//                            the same for the body under the window point (RX, RY),
//                            fractions of its width and height from the top left, picked
//                            as a mouse click picks it
//   wait N                   N frames
//   screenshot FILE          a PNG of the window
//   quit                     close the viewer (the script's end does too)
// Blank lines and lines starting with '#' are skipped.

#include <string>
#include <vector>

namespace poise::viewer {

struct ScriptEvent {
  enum class Kind { kKey, kDrag, kWait, kScreenshot, kQuit } kind = Kind::kWait;
  int key = 0;              // GLFW key code (kKey)
  std::string body;         // kDrag: by name, or empty for at_x, at_y
  double at_x = 0, at_y = 0;  // kDrag without body: window point, fractions from top left
  double dx = 0, dy = 0;    // kDrag: mouse motion, in window heights
  bool horizontal = false;  // kDrag: in the horizontal plane (Shift)
  bool twist = false;       // kDrag: rotate rather than pull (Ctrl + left drag)
  int frames = 1;           // kDrag, kWait
  std::string path;         // kScreenshot
  int line = 0;             // line number in the script, for messages
};

// Parses a script's text; throws std::invalid_argument "<name>:<line>: ..." naming the bad
// line. `name` is the file name used in messages.
std::vector<ScriptEvent> ParseScript(const std::string& text, const std::string& name);
// Reads and parses a script file; throws std::invalid_argument when it cannot be read.
std::vector<ScriptEvent> LoadScript(const std::string& path);

// A key name (as in scripts) to its GLFW key code, or -1.
int KeyCode(const std::string& name);

}  // namespace poise::viewer
