// What the viewer remembers between runs, in a file of its own
// ($XDG_CONFIG_HOME/semdp/viewer.json, else ~/.config/semdp/viewer.json): the overlays, camera,
// policy, eps', solver, what a run does at an episode's end, window size and the docked columns. A
// missing key keeps its default; a corrupt file is a warning and the defaults.
#pragma once
#include <string>

namespace semdp::ui {

struct PersistedSettings {
  std::string overlays = "all";
  std::string camera = "follow";
  std::string policy = "scripted";  // mouse | scripted | random | a checkpoint
  double eps_m = 0.5;
  std::string solver = "lm";
  std::string at_end = "pause-early";  // AtEpisodeEndName
  int window_w = 1280, window_h = 720;
  // The docked layout: which columns show, and their sizes (0: the layout's default).
  bool left_column = true, right_column = true;
  float left_width_px = 0, right_width_px = 0, bottom_height_px = 0;

  static std::string Path();
  static PersistedSettings Load();
  void Save() const;  // atomically
};

}  // namespace semdp::ui
