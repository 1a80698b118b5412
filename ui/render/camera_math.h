// The view and projection MuJoCo uses for a scene camera, as plain matrices, so extra GL
// passes (the heat map) line up with mjr_render and tests can project world points to pixels.
#pragma once
#include <mujoco/mujoco.h>

#include <array>

namespace semdp::ui {

using Mat4 = std::array<float, 16>;  // column-major, as glLoadMatrixf takes it

struct CameraMatrices {
  Mat4 view{}, projection{};
};

// From the scene's (averaged) camera and the viewport aspect ratio (width / height).
CameraMatrices CameraMatricesOf(const mjvScene& scn, double aspect);

// World point -> pixel (x from the left, y from the bottom) in a viewport of w x h. Returns
// false if the point is behind the camera.
bool ProjectToPixel(const CameraMatrices& m, const double world[3], int w, int h, double* px,
                    double* py);

}  // namespace semdp::ui
