#include "ui/render/overlay_set.h"

#include "engine/core/error.h"

namespace semdp::ui {

const char* OverlayName(Overlay o) {
  static const char* kNames[kOverlayCount] = {"lidar",     "obstacles", "margins",  "subgoal",
                                              "waypoints", "rounds",    "tracking", "path",
                                              "heatmap",   "hud"};
  return kNames[static_cast<int>(o)];
}

std::vector<std::string> OverlayNames() {
  std::vector<std::string> names;
  for (int i = 0; i < kOverlayCount; ++i) names.push_back(OverlayName(static_cast<Overlay>(i)));
  return names;
}

OverlaySet OverlaySet::All() {
  OverlaySet s;
  s.bits_.set();
  return s;
}

OverlaySet OverlaySet::Parse(const std::string& list) {
  if (list == "all") return All();
  if (list == "none") return None();
  OverlaySet s;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    bool found = false;
    for (int i = 0; i < kOverlayCount; ++i)
      if (name == OverlayName(static_cast<Overlay>(i))) {
        s.bits_.set(i);
        found = true;
      }
    if (!found) {
      std::string valid = "all, none";
      for (const std::string& n : OverlayNames()) valid += ", " + n;
      ThrowBadInput("unknown overlay '" + name + "' (valid: " + valid + ")");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return s;
}

std::string OverlaySet::ToString() const {
  if (bits_.all()) return "all";
  if (bits_.none()) return "none";
  std::string s;
  for (int i = 0; i < kOverlayCount; ++i) {
    if (!bits_[i]) continue;
    if (!s.empty()) s += ',';
    s += OverlayName(static_cast<Overlay>(i));
  }
  return s;
}

}  // namespace semdp::ui
