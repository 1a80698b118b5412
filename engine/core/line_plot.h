// Training curves as a PNG: stacked panels of y against x with axes, ticks and labels, drawn
// in software (no GL) so a headless training run can write them.
#pragma once
#include <string>
#include <vector>

namespace semdp {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  unsigned char rgb[3] = {40, 90, 200};
};

struct PlotPanel {
  std::string title, x_label;
  std::vector<PlotSeries> series;
};

// Writes the panels one above the other, width x (height per panel) pixels, atomically.
void WritePlotPng(const std::string& path, const std::vector<PlotPanel>& panels, int width = 900,
                  int panel_height = 300);

}  // namespace semdp
