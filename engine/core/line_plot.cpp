#include "engine/core/line_plot.h"

#include <stb_easy_font.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/core/error.h"
#include "engine/core/files.h"

namespace semdp {
namespace {

struct Canvas {
  int w, h;
  std::vector<unsigned char> px;
  Canvas(int w_, int h_) : w(w_), h(h_), px(3 * static_cast<size_t>(w_) * h_, 255) {}
  void Set(int x, int y, const unsigned char* c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    unsigned char* p = &px[3 * (static_cast<size_t>(y) * w + x)];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  void Line(double x0, double y0, double x1, double y1, const unsigned char* c, int thick = 1) {
    const int n = static_cast<int>(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      for (int dy = 0; dy < thick; ++dy)
        for (int dx = 0; dx < thick; ++dx) Set(x + dx, y + dy, c);
    }
  }
  void Dot(double cx, double cy, const unsigned char* c, int radius = 4) {
    const int x0 = static_cast<int>(std::lround(cx)), y0 = static_cast<int>(std::lround(cy));
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
        if (dx * dx + dy * dy <= radius * radius) Set(x0 + dx, y0 + dy, c);
  }
  // Text with stb_easy_font (quads of a 1-pixel-stroke font), scaled by `scale`.
  void Text(int x, int y, const std::string& s, int scale = 1) {
    static char buffer[99999];
    const int quads =
        stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buffer, sizeof(buffer));
    const unsigned char black[3] = {30, 30, 30};
    const float* v = reinterpret_cast<const float*>(buffer);  // x, y, z, color (16 bytes)
    for (int q = 0; q < quads; ++q) {
      const float* a = v + q * 16;  // four vertices of 4 floats
      const int qx0 = static_cast<int>(a[0]), qy0 = static_cast<int>(a[1]);
      const int qx1 = static_cast<int>(a[8]), qy1 = static_cast<int>(a[9]);
      for (int yy = qy0 * scale; yy < qy1 * scale; ++yy)
        for (int xx = qx0 * scale; xx < qx1 * scale; ++xx) Set(x + xx, y + yy, black);
    }
  }
};

std::string Tick(double v) {
  char buf[32];
  const double a = std::fabs(v);
  if (a >= 1e6)
    std::snprintf(buf, sizeof(buf), "%.3gM", v / 1e6);
  else if (a >= 1e3)
    std::snprintf(buf, sizeof(buf), "%.3gk", v / 1e3);
  else
    std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

}  // namespace

std::vector<double> RoundTicks(double lo, double hi) {
  const double span = hi - lo;
  const double rough = span / 6;
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  double step = 10 * decade;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= rough * (1 - 1e-9)) {
      step = m * decade;
      break;
    }
  std::vector<double> ticks;
  // Integer multiples (k * step, not a running sum), so 0.3 + 0.1 does not drift; -0 is 0.
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * span; ++k)
    ticks.push_back(k == 0 ? 0.0 : k * step);
  return ticks;
}

void WritePlotPng(const std::string& path, const std::vector<PlotPanel>& panels, int width,
                  int panel_height) {
  if (panels.empty()) ThrowBadInput("a plot needs at least one panel");
  Canvas c(width, panel_height * static_cast<int>(panels.size()));
  const unsigned char axis[3] = {90, 90, 90}, grid[3] = {225, 225, 225};
  for (size_t p = 0; p < panels.size(); ++p) {
    const PlotPanel& panel = panels[p];
    const int top = static_cast<int>(p) * panel_height;
    const int left = 70, right = width - 20, y0 = top + 30, y1 = top + panel_height - 40;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const PlotSeries& s : panel.series)
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        xmin = std::min(xmin, s.x[i]);
        xmax = std::max(xmax, s.x[i]);
        ymin = std::min(ymin, s.y[i]);
        ymax = std::max(ymax, s.y[i]);
      }
    if (xmin > xmax) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    // One x (a sweep of one actor, say): centre it on an axis 10% of its size wide (at least 1),
    // so the ticks have round values to name rather than one value repeated.
    if (xmax - xmin < 1e-12) {
      const double half = std::max(0.5, 0.05 * std::fabs(xmin));
      xmin -= half;
      xmax += half;
    }
    if (ymax - ymin < 1e-12) ymin -= 0.5, ymax += 0.5;
    const double pad = 0.05 * (ymax - ymin);
    ymin -= pad;
    ymax += pad;
    // Points alone (no line) would sit on the axes at the ends: pad x too.
    const bool scatter = std::any_of(panel.series.begin(), panel.series.end(),
                                     [](const PlotSeries& s) { return !s.line; });
    if (scatter) {
      const double xpad = 0.05 * (xmax - xmin);
      xmin -= xpad;
      xmax += xpad;
    }
    auto X = [&](double x) { return left + (x - xmin) / (xmax - xmin) * (right - left); };
    auto Y = [&](double y) { return y1 - (y - ymin) / (ymax - ymin) * (y1 - y0); };
    for (double yv : RoundTicks(ymin, ymax)) {
      c.Line(left, Y(yv), right, Y(yv), grid);
      c.Text(5, static_cast<int>(Y(yv)) - 4, Tick(yv));
    }
    for (double xv : RoundTicks(xmin, xmax)) {
      c.Line(X(xv), y0, X(xv), y1, grid);
      c.Text(static_cast<int>(X(xv)) - 10, y1 + 6, Tick(xv));
    }
    c.Line(left, y1, right, y1, axis);
    c.Line(left, y0, left, y1, axis);
    c.Text(left, top + 8, panel.title, 2);
    c.Text(right - 8 * static_cast<int>(panel.x_label.size()), y1 + 22, panel.x_label);
    int legend_x = left + 12 * static_cast<int>(panel.title.size()) + 40;
    for (const PlotSeries& s : panel.series) {
      const size_t n = std::min(s.x.size(), s.y.size());
      auto finite = [&](size_t i) { return std::isfinite(s.x[i]) && std::isfinite(s.y[i]); };
      for (size_t i = 1; s.line && i < n; ++i)
        if (finite(i - 1) && finite(i))
          c.Line(X(s.x[i - 1]), Y(s.y[i - 1]), X(s.x[i]), Y(s.y[i]), s.rgb, 2);
      for (size_t i = 0; i < n; ++i) {
        if (!finite(i)) continue;
        if (s.dots) c.Dot(X(s.x[i]), Y(s.y[i]), s.rgb);
        if (i < s.point_labels.size())  // to the right of the point
          c.Text(static_cast<int>(X(s.x[i])) + 8, static_cast<int>(Y(s.y[i])) - 4,
                 s.point_labels[i]);
      }
      if (s.label.empty()) continue;  // drawn, not in the legend
      if (s.dots && !s.line)
        c.Dot(legend_x + 10, top + 14, s.rgb);
      else
        c.Line(legend_x, top + 14, legend_x + 20, top + 14, s.rgb, 3);
      c.Text(legend_x + 26, top + 10, s.label);
      legend_x += 40 + 7 * static_cast<int>(s.label.size());
    }
  }
  std::string png;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(sink, &png, c.w, c.h, 3, c.px.data(), 3 * c.w))
    ThrowRuntime("could not encode the plot " + path);
  WriteFileAtomic(path, png);
}

PlotSeries TrailingMean(const PlotSeries& s, int window, const std::string& label,
                        const unsigned char (&rgb)[3]) {
  if (window < 1) ThrowBadInput("a trailing mean needs a window of at least 1 point");
  PlotSeries m;
  m.label = label;
  for (int c = 0; c < 3; ++c) m.rgb[c] = rgb[c];
  m.x = s.x;
  m.y.resize(s.y.size());
  double sum = 0;  // running sum of the window; fine for plotting precision
  for (size_t i = 0; i < s.y.size(); ++i) {
    sum += s.y[i];
    if (i >= static_cast<size_t>(window)) sum -= s.y[i - window];
    m.y[i] = sum / static_cast<double>(std::min(i + 1, static_cast<size_t>(window)));
  }
  return m;
}

}  // namespace semdp
