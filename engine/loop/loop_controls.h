// The loop settings a person or a script changes by name while the loop runs, with their
// limits: one table that the viewer's script controls (`set NAME VALUE`) and its sliders both
// read, so a name, a field and its range are written once.
#pragma once
#include <string>
#include <vector>

#include "engine/env/env_spec.h"
#include "engine/loop/semdp_runner.h"

namespace semdp {

enum class ControlGroup { kPlanner, kFollower };

struct LoopControl {
  ControlGroup group;
  const char* name;             // the script's name: eps, lambda0, ...
  const char* label;            // the slider's label, unit included
  const char* format;           // the slider's printf format
  bool integer;                 // a count: whole numbers only
  double lo, hi;                // values a script may set (the loop's own checks come after)
  double slider_lo, slider_hi;  // the slider's span: the useful part of lo..hi
  bool (*applies)(Robot);       // null: every robot (the gains of one follower kind otherwise)
  double (*get)(const LoopSettings&);
  void (*set)(LoopSettings*, double);
  const char* zero_means = nullptr;  // the slider's text for 0 when 0 is not a value ("none")
};

// In the panels' order.
const std::vector<LoopControl>& LoopControls();
// Null for an unknown name.
const LoopControl* FindLoopControl(const std::string& name);
// Throws bad-input, changing nothing, for a non-finite value, a fraction for a count or a value
// outside lo..hi.
void SetLoopControl(const LoopControl& control, double value, LoopSettings* settings);

}  // namespace semdp
