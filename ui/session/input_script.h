// Timed input for the viewer (`--script FILE`), so it can be driven under xvfb-run in CI and
// for the README's screenshots. One event per line, `#` starts a comment:
//
//   <frame> down <x> <y>         left button pressed at window pixel (x from the left, y from top)
//   <frame> move <x> <y>         pointer moved (a drag while the button is down)
//   <frame> up <x> <y>           left button released
//   <frame> key <name>           space | right | n | r | enter | escape | f1 | t | f | tab |
//                                shift+tab
//   <frame> set <name> <value>   a control: eps, lambda0, lambda_max, escalation, margin,
//                                iterations, waypoints, speed, solver (lm|ipopt),
//                                policy (mouse|scripted|random), env (a name), round and
//                                iterate (select in the lambda timeline), compare (any value),
//                                scrub (an env step of this episode's timeline), time_limit
//                                (seconds, 0: none), cancel (any value)
//
// Frames count from 0; events of one frame run in file order before that frame is drawn.
#pragma once
#include <string>
#include <vector>

#include "ui/session/viewer_keys.h"

namespace semdp::ui {

// Hard limits of a script: frames (about 4.6 hours at 60 frames/s) and pointer coordinates.
constexpr long long kMaxScriptFrame = 1000000;
constexpr double kMaxWindowSide = 8192;

struct InputEvent {
  int frame = 0;
  std::string kind;  // down | move | up | key | set
  double x = 0, y = 0;
  std::string name, value;
  ViewerKey key = ViewerKey::kPause;  // kind "key"
  int line = 0;
};

// Throws semdp::Error (bad input) naming the file and line of the first malformed event.
std::vector<InputEvent> ParseInputScript(const std::string& text, const std::string& path);

}  // namespace semdp::ui
