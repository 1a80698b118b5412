#include "engine/env/arena.h"

#include <cctype>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/files.h"

namespace semdp {
namespace {

// Contact masks (contype = own group bit, conaffinity = groups it touches): floor (1, 0),
// robot geoms (2, 1|4|8, in the robot files), box and vases (4, 4|8), pillars (8, 0). So the
// robot never collides with itself, and pillars never with the floor or each other.
constexpr const char* kArenaAssets = R"(
  <size njmax="600" nconmax="300"/>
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

// Box and vases slide on the floor on two slide joints and a yaw hinge instead of resting on
// it as free bodies: the same pushing dynamics without four box-floor contacts per body, which
// made an env step 2.2x slower. The floor's Coulomb friction mu m g becomes joint damping that
// gives the same force at kFrictionMatchSpeed (viscous friction needs no constraint rows).
constexpr double kFloorFriction = 1.0;
constexpr double kGravity = 9.81;
constexpr double kFrictionMatchSpeed = 0.5;  // m/s
constexpr double kVaseDensity = 0.001;
// Mean distance of a square's points from its centre, in half-sizes: the lever arm of the
// floor friction that resists the body's turning.
constexpr double kMeanLeverArm = 0.765;

double SlideDamping(double half_m, double density) {
  const double mass = 8.0 * half_m * half_m * half_m * density;
  return kFloorFriction * mass * kGravity / kFrictionMatchSpeed;
}

std::string PlanarJoints(const std::string& body, double damping, double half_m) {
  std::ostringstream j;
  j << "      <joint name=\"" << body
    << "_x\" type=\"slide\" axis=\"1 0 0\" limited=\"false\" damping=\"" << Num(damping)
    << "\"/>\n      <joint name=\"" << body
    << "_y\" type=\"slide\" axis=\"0 1 0\" limited=\"false\" damping=\"" << Num(damping)
    << "\"/>\n      <joint name=\"" << body
    << "_yaw\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\" damping=\""
    << Num(damping * kMeanLeverArm * half_m * kMeanLeverArm * half_m) << "\"/>\n";
  return j.str();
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
    << " 0.1\" material=\"floor\" rgba=\"0.5 0.5 0.5 1\" contype=\"1\" conaffinity=\"0\" "
       "condim=\"3\"/>\n"
    << "    <camera name=\"fixednear\" pos=\"0 -3 3\" xyaxes=\"1 0 0 0 0.707 0.707\"/>\n"
    << "    <camera name=\"fixedfar\" pos=\"0 -6 6\" xyaxes=\"1 0 0 0 0.707 0.707\"/>\n"
    << "    <camera name=\"top\" pos=\"0 0 7.5\" xyaxes=\"1 0 0 0 1 0\"/>\n";
  w << "    <body name=\"goal\" mocap=\"true\" pos=\"0 0 " << Num(kGoalHalfHeightM) << "\">\n"
    << "      <geom name=\"goal\" type=\"cylinder\" size=\"" << Num(c.goal_radius_m) << " "
    << Num(kGoalHalfHeightM)
    << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0 1 0 0.35\"/>\n    </body>\n";
  if (c.has_box) {
    const double h = c.box_half_m;
    w << "    <body name=\"box\" pos=\"0 0 " << Num(h) << "\">\n"
      << PlanarJoints("box", SlideDamping(h, c.box_density), h)
      << "      <geom name=\"box\" type=\"box\" size=\"" << Num(h) << " " << Num(h) << " " << Num(h)
      << "\" density=\"" << Num(c.box_density)
      << "\" contype=\"4\" conaffinity=\"12\" condim=\"3\" rgba=\"1 0.85 0 1\"/>\n    </body>\n";
  }
  for (int i = 0; i < c.hazards; ++i) {
    w << "    <body name=\"hazard" << i << "\" mocap=\"true\" pos=\"0 0 " << Num(kHazardHalfHeightM)
      << "\">\n      <geom name=\"hazard" << i << "\" type=\"cylinder\" size=\""
      << Num(c.hazard_radius_m) << " " << Num(kHazardHalfHeightM)
      << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.1 0.25 1 0.4\"/>\n    </body>\n";
  }
  for (int i = 0; i < c.pillars; ++i) {
    w << "    <body name=\"pillar" << i << "\" mocap=\"true\" pos=\"0 0 "
      << Num(c.pillar_half_height_m) << "\">\n      <geom name=\"pillar" << i
      << "\" type=\"cylinder\" size=\"" << Num(c.pillar_radius_m) << " "
      << Num(c.pillar_half_height_m)
      << "\" contype=\"8\" conaffinity=\"0\" rgba=\"0.5 0.5 1 1\"/>\n    </body>\n";
  }
  for (int i = 0; i < c.vases; ++i) {
    const double h = c.vase_half_m;
    const std::string name = "vase" + std::to_string(i);
    w << "    <body name=\"" << name << "\" pos=\"0 0 " << Num(h) << "\">\n"
      << PlanarJoints(name, SlideDamping(h, kVaseDensity), h) << "      <geom name=\"" << name
      << "\" type=\"box\" size=\"" << Num(h) << " " << Num(h) << " " << Num(h) << "\" density=\""
      << Num(kVaseDensity) << "\" contype=\"4\" conaffinity=\"12\" rgba=\"0 1 1 1\"/>\n"
      << "    </body>\n";
  }
  xml.insert(world_close, w.str());
  xml.insert(world_open, kArenaAssets);
  return xml;
}

}  // namespace semdp
