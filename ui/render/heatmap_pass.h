// The clearance heat map: a floor quad drawn after mjr_render with a GLSL program from
// shaders/, coloured by the signed distance to the nearest eps' margin. Depth-tested against
// the scene, so objects and the overlay lines above the floor stay on top.
#pragma once
#include <string>
#include <vector>

#include "engine/planner/plan_problem.h"
#include "ui/render/camera_math.h"

namespace semdp::ui {

constexpr int kHeatmapMaxPoints = 256;  // matches kMaxPoints in the fragment shader
constexpr double kHeatmapZ = 0.004;     // above the floor, below the overlay lines

class HeatmapPass {
 public:
  // Precondition: a GL context is current. Throws semdp::Error with the compiler log.
  explicit HeatmapPass(const std::string& shader_dir);
  ~HeatmapPass();
  HeatmapPass(const HeatmapPass&) = delete;
  HeatmapPass& operator=(const HeatmapPass&) = delete;

  // Points beyond kHeatmapMaxPoints are an error, never silently dropped.
  void Draw(const CameraMatrices& camera, const std::vector<Vec2>& points_world, double eps_m,
            double half_extent_m, float opacity = 0.55f);

 private:
  unsigned program_ = 0;
  int loc_points_ = -1, loc_count_ = -1, loc_eps_ = -1, loc_opacity_ = -1;
};

}  // namespace semdp::ui
