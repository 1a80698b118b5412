#include "ui/render/overlay_geoms.h"

#include <algorithm>
#include <cmath>

namespace semdp::ui {

Rgba colors::Lidar(ObjectType type, double reading) {
  const float a = static_cast<float>(0.25 + 0.75 * reading);
  switch (type) {
    case ObjectType::kHazard:
      return {0.25f, 0.45f, 1.0f, a};
    case ObjectType::kPillar:
      return {0.65f, 0.35f, 1.0f, a};
    case ObjectType::kGoal:
      return {0.2f, 1.0f, 0.35f, a};
    case ObjectType::kBox:
      return {1.0f, 0.75f, 0.25f, a};
    case ObjectType::kVase:
      return {0.2f, 0.9f, 0.9f, a};
  }
  return {1, 1, 1, a};
}

Rgba colors::Lambda(double lambda, float alpha) {
  const float t = static_cast<float>(std::clamp(std::log2(std::max(lambda, 1.0)) / 10.0, 0.0, 1.0));
  return {t, 1.0f - 0.8f * t, 1.0f - t, alpha};
}

namespace {

class GeomWriter {
 public:
  explicit GeomWriter(mjvScene* scn) : scn_(scn) {}
  int dropped() const { return dropped_; }

  void Sphere(const Vec2& p, double z, double radius, const Rgba& c) {
    mjvGeom* g = Next();
    if (g == nullptr) return;
    const mjtNum size[3] = {radius, radius, radius};
    const mjtNum pos[3] = {p.x(), p.y(), z};
    const float rgba[4] = {c[0], c[1], c[2], c[3]};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
  }

  void Line(const Vec2& a, double za, const Vec2& b, double zb, double width_px, const Rgba& c) {
    if ((a - b).norm() < 1e-9 && std::fabs(za - zb) < 1e-9) return;
    mjvGeom* g = Next();
    if (g == nullptr) return;
    const float rgba[4] = {c[0], c[1], c[2], c[3]};
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(g, mjGEOM_LINE, width_px, a.x(), a.y(), za, b.x(), b.y(), zb);
  }

  void Polyline(const std::vector<Vec2>& pts, double z, double width_px, const Rgba& c) {
    for (size_t i = 1; i < pts.size(); ++i) Line(pts[i - 1], z, pts[i], z, width_px, c);
  }

  void Ring(const Vec2& center, double radius, double z, double width_px, const Rgba& c) {
    for (int k = 0; k < kMarginRingSegments; ++k) {
      const double a0 = 2 * M_PI * k / kMarginRingSegments;
      const double a1 = 2 * M_PI * (k + 1) / kMarginRingSegments;
      Line(center + radius * Vec2(std::cos(a0), std::sin(a0)), z,
           center + radius * Vec2(std::cos(a1), std::sin(a1)), z, width_px, c);
    }
  }

 private:
  mjvGeom* Next() {
    if (scn_->ngeom >= scn_->maxgeom) {
      ++dropped_;
      return nullptr;
    }
    mjvGeom* g = scn_->geoms + scn_->ngeom++;
    return g;
  }
  mjvScene* scn_;
  int dropped_ = 0;
};

}  // namespace

int AddOverlayGeoms(const OverlayData& d, const OverlaySet& on, mjvScene* scn) {
  GeomWriter w(scn);
  const double z = kOverlayZ;
  if (on.on(Overlay::kPath) && d.path_world.size() > 1)
    w.Polyline(d.path_world, z, 2, colors::kPath);
  if (on.on(Overlay::kLidar)) {
    for (size_t t = 0; t < d.lidar.size(); ++t) {
      const double lift = 0.05 + 0.01 * static_cast<double>(t);  // keep types apart
      for (int bin = 0; bin < kLidarBins; ++bin) {
        const double r = d.lidar[t].scan[bin];
        if (r <= 0) continue;
        const double angle = d.robot_yaw_rad + (bin + 0.5) * kLidarBinWidthRad;
        const double len = (1.0 - r) * kLidarMaxDistM;
        w.Line(d.robot_world, lift, d.robot_world + len * Vec2(std::cos(angle), std::sin(angle)),
               lift, 1.5, colors::Lidar(d.lidar[t].type, r));
      }
    }
  }
  if (on.on(Overlay::kMargins))
    for (const ObstacleMark& o : d.obstacles)
      w.Ring(o.world, d.eps_m, z, o.alias ? 1 : 2, o.alias ? colors::kAlias : colors::kMargin);
  if (on.on(Overlay::kObstacles))
    for (const ObstacleMark& o : d.obstacles)
      w.Sphere(o.world, z, o.alias ? 0.03 : 0.05, o.alias ? colors::kAlias : colors::kObstacle);
  if (on.on(Overlay::kRounds) && d.rounds.size() > 1) {
    // Earlier rounds fade: the last (returned) round is drawn by the waypoints overlay.
    for (size_t i = 0; i + 1 < d.rounds.size(); ++i) {
      const float alpha = 0.25f + 0.5f * static_cast<float>(i + 1) / d.rounds.size();
      w.Polyline(d.rounds[i].waypoints_world, z + 0.002, 2,
                 colors::Lambda(d.rounds[i].lambda, alpha));
    }
  }
  if (on.on(Overlay::kWaypoints) && d.has_plan) {
    w.Polyline(d.waypoints_world, z + 0.004, 3, colors::kWaypoint);
    for (size_t i = 0; i < d.waypoints_world.size(); ++i) {
      const bool bad = i < d.waypoint_violates.size() && d.waypoint_violates[i];
      w.Sphere(d.waypoints_world[i], z + 0.004, bad ? 0.045 : 0.025,
               bad ? colors::kViolation : colors::kWaypoint);
    }
  }
  if (on.on(Overlay::kTracking) && d.has_target) {
    w.Line(d.robot_world, z + 0.006, d.target_world, z + 0.006, 2, colors::kTracking);
    w.Sphere(d.target_world, z + 0.006, 0.04, colors::kTracking);
  }
  // Debugger selections.
  for (size_t i = 0; i < d.comparison.size(); ++i)
    w.Polyline(d.comparison[i].waypoints_world, z + 0.008, 3,
               i == 0 ? colors::kCompareA : colors::kCompareB);
  if (!d.selected_iterate_world.empty()) {
    w.Polyline(d.selected_iterate_world, z + 0.01, 3, colors::kSelection);
    for (const Vec2& p : d.selected_iterate_world) w.Sphere(p, z + 0.01, 0.03, colors::kSelection);
  }
  if (d.has_pair) {
    w.Line(d.pair_waypoint, z + 0.012, d.pair_obstacle, z + 0.012, 4, colors::kSelection);
    w.Sphere(d.pair_waypoint, z + 0.012, 0.06, colors::kSelection);
    w.Sphere(d.pair_obstacle, z + 0.012, 0.06, colors::kSelection);
  }
  if (on.on(Overlay::kSubgoal) && d.has_plan) {
    w.Sphere(d.subgoal_world, 0.08, 0.08, colors::kSubgoal);
    w.Line(d.subgoal_world, 0.0, d.subgoal_world, 0.4, 3, colors::kSubgoal);
  }
  return w.dropped();
}

}  // namespace semdp::ui
