// Which overlays are drawn. Names are the ones `--overlays` takes.
#pragma once
#include <bitset>
#include <string>
#include <vector>

namespace semdp::ui {

enum class Overlay {
  kLidar,      // pseudo-LiDAR rays per bin and object type
  kObstacles,  // obstacle points the planner sees (alias points marked apart)
  kMargins,    // eps' ring around each obstacle point
  kSubgoal,    // the high-level policy's subgoal
  kWaypoints,  // the final plan; waypoints that violate eps' in the warning colour
  kRounds,     // every lambda round's plan as a fading ghost, coloured by lambda
  kTracking,   // tracking point and the follower's target line
  kPath,       // the robot's recent path
  kHeatmap,    // clearance field on the floor (GLSL)
  kHud,        // heads-up text block
  kCount
};

constexpr int kOverlayCount = static_cast<int>(Overlay::kCount);

const char* OverlayName(Overlay o);
std::vector<std::string> OverlayNames();

class OverlaySet {
 public:
  static OverlaySet All();
  static OverlaySet None() { return {}; }
  // "all", "none" or a comma-separated list of names; throws semdp::Error for unknown names.
  static OverlaySet Parse(const std::string& list);
  bool on(Overlay o) const { return bits_[static_cast<int>(o)]; }
  void set(Overlay o, bool v) { bits_[static_cast<int>(o)] = v; }
  std::string ToString() const;

 private:
  std::bitset<kOverlayCount> bits_;
};

}  // namespace semdp::ui
