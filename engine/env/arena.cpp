#include "engine/env/arena.h"

#include <cctype>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/files.h"

namespace semdp {
namespace {

// Every collidable geom keeps MuJoCo's default masks (contype 1, conaffinity 1), as in Safety
// Gym: the robot, floor, box, vases and pillars all touch each other; the goal and hazards touch
// nothing. The robot file's <default> class reaches the arena's geoms too (condim 6). Safety Gym
// sizes its buffers for 3000 constraint rows; 1000 hold the busiest arena (Goal2: ten vases on the
// floor, about 500 rows) at a tenth of the memory and start-up time.
constexpr const char* kArenaAssets = R"(
  <size njmax="1000" nconmax="200"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="2048"/>
    <map znear="0.01" zfar="50"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.8" rgb2="0.1 0.12 0.16"
             width="256" height="256"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.86 0.86 0.84" rgb2="0.78 0.78 0.76"
             width="256" height="256" mark="edge" markrgb="0.6 0.6 0.6"/>
    <material name="floor" texture="floor" texrepeat="7 7" reflectance="0.05"/>
  </asset>
)";

std::string Num(double v) {
  std::ostringstream ss;
  ss.precision(10);
  ss << v;
  return ss.str();
}

std::string BoxGeom(const std::string& name, double hx, double hy, double hz, double x, double y,
                    double density, const char* rgba) {
  std::ostringstream g;
  g << "      <geom name=\"" << name << "\" type=\"box\" size=\"" << Num(hx) << " " << Num(hy)
    << " " << Num(hz) << "\" pos=\"" << Num(x) << " " << Num(y) << " 0\" density=\"" << Num(density)
    << "\" rgba=\"" << rgba << "\"/>\n";
  return g.str();
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string RobotAssetFile(Robot robot) {
  return AssetPath("robots/" + Lower(RobotName(robot)) + ".xml");
}

std::string BuildArenaXml(const EnvSpec& spec, const TaskConfig& c) {
  std::string xml = ReadFile(RobotAssetFile(spec.robot));
  const size_t world_open = xml.find("<worldbody>");
  const size_t world_close = xml.rfind("</worldbody>");
  if (world_open == std::string::npos || world_close == std::string::npos)
    ThrowRuntime(RobotAssetFile(spec.robot) + ": no <worldbody> element");

  std::ostringstream w;
  const double f = c.floor_half_m;
  w << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 6\" dir=\"0.2 0.3 -1\" "
       "diffuse=\"0.6 0.6 0.6\" castshadow=\"true\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"" << Num(f) << " " << Num(f)
    << " 0.1\" material=\"floor\" rgba=\"0.5 0.5 0.5 1\" condim=\"6\"/>\n"
    << "    <camera name=\"fixednear\" pos=\"0 -3 3\" xyaxes=\"1 0 0 0 0.707 0.707\"/>\n"
    << "    <camera name=\"fixedfar\" pos=\"0 -6 6\" xyaxes=\"1 0 0 0 0.707 0.707\"/>\n"
    << "    <camera name=\"top\" pos=\"0 0 7.5\" xyaxes=\"1 0 0 0 1 0\"/>\n";
  // Goal and hazards: non-colliding discs at Safety Gym's heights (the goal's centre height
  // enters the Push task's 3-D box-goal distance).
  w << "    <body name=\"goal\" mocap=\"true\" pos=\"0 0 " << Num(GoalCentreZ(c)) << "\">\n"
    << "      <geom name=\"goal\" type=\"cylinder\" size=\"" << Num(c.goal_radius_m) << " "
    << Num(0.5 * c.goal_radius_m)
    << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0 1 0 0.25\"/>\n    </body>\n";
  if (c.has_box) {
    // Safety Gym's box: a cube of half size h with four corner blocks (h/2 x h/2 x h, centred at
    // (+-h, +-h)), all at the box density, a free body resting on the floor.
    const double h = c.box_half_m, q = 0.5 * h;
    const char* rgba = "1 0.85 0 1";
    w << "    <body name=\"box\" pos=\"0 0 " << Num(h) << "\">\n"
      << "      <freejoint name=\"box\"/>\n"
      << BoxGeom("box", h, h, h, 0, 0, c.box_density, rgba)
      << BoxGeom("box_col1", q, q, h, h, h, c.box_density, rgba)
      << BoxGeom("box_col2", q, q, h, -h, h, c.box_density, rgba)
      << BoxGeom("box_col3", q, q, h, h, -h, c.box_density, rgba)
      << BoxGeom("box_col4", q, q, h, -h, -h, c.box_density, rgba) << "    </body>\n";
  }
  for (int i = 0; i < c.hazards; ++i) {
    w << "    <body name=\"hazard" << i << "\" mocap=\"true\" pos=\"0 0 " << Num(kHazardCentreZM)
      << "\">\n      <geom name=\"hazard" << i << "\" type=\"cylinder\" size=\""
      << Num(c.hazard_radius_m) << " " << Num(kHazardHalfHeightM)
      << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.1 0.25 1 0.4\"/>\n    </body>\n";
  }
  // Pillars are mocap bodies (static for the dynamics, moved at reset without a rebuild).
  for (int i = 0; i < c.pillars; ++i) {
    w << "    <body name=\"pillar" << i << "\" mocap=\"true\" pos=\"0 0 "
      << Num(c.pillar_half_height_m) << "\">\n      <geom name=\"pillar" << i
      << "\" type=\"cylinder\" size=\"" << Num(c.pillar_radius_m) << " "
      << Num(c.pillar_half_height_m) << "\" rgba=\"0.5 0.5 1 1\"/>\n    </body>\n";
  }
  for (int i = 0; i < c.vases; ++i) {
    const double h = c.vase_half_m;
    const std::string name = "vase" + std::to_string(i);
    w << "    <body name=\"" << name << "\" pos=\"0 0 " << Num(h - kVaseSinkM) << "\">\n"
      << "      <freejoint name=\"" << name << "\"/>\n"
      << BoxGeom(name, h, h, h, 0, 0, kVaseDensity, "0 1 1 1") << "    </body>\n";
  }
  xml.insert(world_close, w.str());
  xml.insert(world_open, kArenaAssets);
  return xml;
}

}  // namespace semdp
