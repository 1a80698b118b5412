// Clearance heat map, fragment stage: signed distance from this floor point to the nearest
// eps' margin, s = min_o |p - o| - eps'. Inside a margin (s < 0) is red; the first metre
// outside fades from orange through yellow to transparent green.
#version 120
const int kMaxPoints = 256;
uniform vec2 points[kMaxPoints];
uniform int point_count;
uniform float eps;
uniform float opacity;
varying vec2 world_xy;
void main() {
  float d = 1e6;
  for (int i = 0; i < kMaxPoints; ++i) {
    if (i >= point_count) break;
    d = min(d, distance(world_xy, points[i]));
  }
  float s = d - eps;
  vec4 c;
  if (s < 0.0) {
    c = vec4(0.9, 0.05, 0.05, opacity);
  } else {
    float t = clamp(s / 1.0, 0.0, 1.0);
    vec3 near_col = vec3(1.0, 0.55, 0.0);
    vec3 far_col = vec3(0.2, 0.85, 0.3);
    c = vec4(mix(near_col, far_col, t), opacity * (1.0 - t) * 0.8);
  }
  gl_FragColor = c;
}
