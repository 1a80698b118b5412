// The viewer's keys as a type: the window maps its key codes to these, a --script names them,
// and the session and the view act on them. No strings past the parser.
#pragma once
#include <optional>
#include <string>

namespace semdp::ui {

enum class ViewerKey {
  kPause,         // space: run / pause
  kStepEnv,       // right: one env step
  kStepHigh,      // n: one high-level step (k env steps)
  kReset,         // r: a new episode, same seed
  kCommit,        // enter: commit a what-if subgoal
  kCancel,        // escape: cancel it
  kHelp,          // f1
  kTopCamera,     // t
  kFollowCamera,  // f
  kToggleLeft,    // tab: the left column (controls)
  kToggleRight,   // shift+tab: the right column and the bottom strip (the planner's readouts)
};

// Script names: space right n r enter escape f1 t f tab shift+tab.
std::optional<ViewerKey> ParseViewerKey(const std::string& name);
const char* ViewerKeyName(ViewerKey key);
std::string ViewerKeyNames();  // "space, right, ..." for error messages

}  // namespace semdp::ui
