// Training curves as a PNG: stacked panels of y against x with axes, ticks and labels, drawn
// in software (no GL) so a headless training run can write them.
#pragma once
#include <string>
#include <vector>

namespace semdp {

struct PlotSeries {
  std::string label;  // in the legend, right of the panel's title; "" for none
  std::vector<double> x, y;
  unsigned char rgb[3] = {40, 90, 200};
  bool line = true;                         // join the points
  bool dots = false;                        // a dot at each point
  std::vector<std::string> point_labels{};  // text right of point i (one per point, or none)
};

struct PlotPanel {
  std::string title, x_label;
  std::vector<PlotSeries> series;
};

// The series' trailing mean over the last `window` points (fewer at the start), at the same x:
// point i is the mean of y[max(0, i - window + 1) .. i]. Precondition: window >= 1.
PlotSeries TrailingMean(const PlotSeries& s, int window, const std::string& label,
                        const unsigned char (&rgb)[3]);

// Tick values for an axis spanning lo..hi (lo < hi): the multiples of a round step (1, 2 or 5
// times a power of ten, the smallest that gives at most 6 intervals over the span) that lie in
// lo..hi, at least two of them. The axis ends themselves need not be round.
std::vector<double> RoundTicks(double lo, double hi);

// Writes the panels one above the other, width x (height per panel) pixels, atomically. In each
// panel the plot area spans x from 70 px to width - 20 px and y from 30 px below the panel's top
// to 40 px above its bottom; y spans the data padded by 5% of its range each way, x the data (a
// panel with a series without lines, a scatter, pads x the same way); grid lines and labels at
// RoundTicks of each axis.
void WritePlotPng(const std::string& path, const std::vector<PlotPanel>& panels, int width = 900,
                  int panel_height = 300);

}  // namespace semdp
