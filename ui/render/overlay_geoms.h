// Overlay geoms appended to a mjvScene after mjv_updateScene. No GL: this only fills the
// scene's geom list, so it runs (and is tested) without a context.
#pragma once
#include <mujoco/mujoco.h>

#include <array>

#include "ui/render/overlay_data.h"
#include "ui/render/overlay_set.h"

namespace semdp::ui {

using Rgba = std::array<float, 4>;

// The overlay colours; tests look for them in rendered pixels.
namespace colors {
constexpr Rgba kSubgoal = {1.0f, 0.0f, 1.0f, 1.0f};
constexpr Rgba kWaypoint = {0.1f, 0.9f, 0.2f, 1.0f};
constexpr Rgba kViolation = {1.0f, 0.05f, 0.05f, 1.0f};
constexpr Rgba kObstacle = {1.0f, 0.55f, 0.0f, 1.0f};
constexpr Rgba kAlias = {0.75f, 0.75f, 0.75f, 1.0f};
constexpr Rgba kMargin = {1.0f, 0.85f, 0.1f, 1.0f};
constexpr Rgba kTracking = {1.0f, 1.0f, 0.0f, 1.0f};
constexpr Rgba kPath = {0.95f, 0.95f, 0.95f, 0.8f};
constexpr Rgba kSelection = {0.2f, 1.0f, 1.0f, 1.0f};  // picked iterate, hovered pair
constexpr Rgba kCompareA = {1.0f, 0.6f, 0.1f, 0.9f};   // solver comparison, first plan
constexpr Rgba kCompareB = {0.6f, 0.3f, 1.0f, 0.9f};   // second plan
Rgba Lidar(ObjectType type, double reading);
Rgba Lambda(double lambda, float alpha);  // cyan at lambda 1 to red at 1024
}  // namespace colors

constexpr double kOverlayZ = 0.02;  // lines and markers float just above the floor
constexpr int kMarginRingSegments = 32;

// Appends the enabled overlays; stops quietly at scn->maxgeom and returns how many geoms it
// could not add (0 when everything fit).
int AddOverlayGeoms(const OverlayData& data, const OverlaySet& overlays, mjvScene* scn);

}  // namespace semdp::ui
