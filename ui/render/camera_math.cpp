#include "ui/render/camera_math.h"

#include <cmath>

namespace semdp::ui {
namespace {

void Cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

void Normalize(double v[3]) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0)
    for (int i = 0; i < 3; ++i) v[i] /= n;
}

}  // namespace

CameraMatrices CameraMatricesOf(const mjvScene& scn, double aspect) {
  const mjvGLCamera cam = mjv_averageCamera(scn.camera, scn.camera + 1);
  CameraMatrices m;
  // Projection: glFrustum with left/right set from the aspect ratio, as mjr_render does.
  const double n = cam.frustum_near, f = cam.frustum_far;
  const double b = cam.frustum_bottom, t = cam.frustum_top;
  const double half_w = 0.5 * aspect * (t - b);
  const double l = cam.frustum_center - half_w, r = cam.frustum_center + half_w;
  Mat4& P = m.projection;
  P.fill(0);
  P[0] = static_cast<float>(2 * n / (r - l));
  P[5] = static_cast<float>(2 * n / (t - b));
  P[8] = static_cast<float>((r + l) / (r - l));
  P[9] = static_cast<float>((t + b) / (t - b));
  P[10] = static_cast<float>(-(f + n) / (f - n));
  P[11] = -1;
  P[14] = static_cast<float>(-2 * f * n / (f - n));
  // View: look along `forward` with `up`.
  double fw[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  double up[3] = {cam.up[0], cam.up[1], cam.up[2]};
  Normalize(fw);
  double s[3], u[3];
  Cross(fw, up, s);
  Normalize(s);
  Cross(s, fw, u);
  const double eye[3] = {cam.pos[0], cam.pos[1], cam.pos[2]};
  Mat4& V = m.view;
  V.fill(0);
  for (int i = 0; i < 3; ++i) {
    V[4 * i + 0] = static_cast<float>(s[i]);
    V[4 * i + 1] = static_cast<float>(u[i]);
    V[4 * i + 2] = static_cast<float>(-fw[i]);
  }
  V[12] = static_cast<float>(-(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]));
  V[13] = static_cast<float>(-(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]));
  V[14] = static_cast<float>(fw[0] * eye[0] + fw[1] * eye[1] + fw[2] * eye[2]);
  V[15] = 1;
  return m;
}

bool ProjectToPixel(const CameraMatrices& m, const double p[3], int w, int h, double* px,
                    double* py) {
  double eye[4], clip[4];
  for (int r = 0; r < 4; ++r)
    eye[r] = m.view[r] * p[0] + m.view[4 + r] * p[1] + m.view[8 + r] * p[2] + m.view[12 + r];
  for (int r = 0; r < 4; ++r)
    clip[r] = m.projection[r] * eye[0] + m.projection[4 + r] * eye[1] +
              m.projection[8 + r] * eye[2] + m.projection[12 + r] * eye[3];
  if (clip[3] <= 0) return false;
  *px = (clip[0] / clip[3] * 0.5 + 0.5) * w;
  *py = (clip[1] / clip[3] * 0.5 + 0.5) * h;
  return true;
}

}  // namespace semdp::ui
