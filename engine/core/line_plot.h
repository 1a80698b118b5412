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

// The series' trailing mean over the last `window` points (fewer at the start), at the same x:
// point i is the mean of y[max(0, i - window + 1) .. i]. Precondition: window >= 1.
PlotSeries TrailingMean(const PlotSeries& s, int window, const std::string& label,
                        const unsigned char (&rgb)[3]);

// Writes the panels one above the other, width x (height per panel) pixels, atomically.
void WritePlotPng(const std::string& path, const std::vector<PlotPanel>& panels, int width = 900,
                  int panel_height = 300);

}  // namespace semdp
