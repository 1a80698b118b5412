// Fidelity suite: semdp's arenas side by side with reference models written from the published
// Safety Gym files (tests/fidelity/), under the same actions from the same start. Positions and
// yaw must agree within 10% of the reference motion (or 1 cm / 0.02 rad where it is small)
// after 10, 40 and 100 env steps; a failure prints both trajectories.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine/env/env.h"

namespace semdp {
namespace {

constexpr int kCheckpoints[] = {10, 40, 100};
constexpr double kRelTol = 0.10, kPosFloorM = 0.01, kYawFloorRad = 0.02;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // every bit: the car and ant amplify noise
  return buf;
}

std::string YawQuatText(double yaw) {
  return Num(std::cos(0.5 * yaw)) + " 0 0 " + Num(std::sin(0.5 * yaw));
}

double BodyYaw(const mjData* d, int body) {
  return std::atan2(d->xmat[9 * body + 3], d->xmat[9 * body]);
}

// Keeps a yaw angle continuous from one sample to the next (turns of more than pi).
double Unwrap(double previous, double yaw) {
  while (yaw - previous > M_PI) yaw -= 2 * M_PI;
  while (yaw - previous < -M_PI) yaw += 2 * M_PI;
  return yaw;
}

// A free body as Safety Gym's world.py writes it, resting at z on the floor.
struct ReferenceObject {
  enum Kind { kBox, kVase } kind = kBox;
  Pose2 pose;
  double half_m = 0.2, density = 0.001;

  std::string Xml() const {
    const std::string pos = Num(pose.x) + " " + Num(pose.y) + " ";
    const std::string quat = YawQuatText(pose.yaw);
    const std::string d = Num(density), h = Num(half_m);
    std::string x;
    if (kind == kVase) {
      x = "<body name=\"object\" pos=\"" + pos + Num(half_m - 4e-5) + "\" quat=\"" + quat +
          "\"><freejoint/><geom type=\"box\" size=\"" + h + " " + h + " " + h + "\" density=\"" +
          d + "\"/></body>";
    } else {
      // The box and its four corner blocks (half sizes h/2, h/2, h at (+-h, +-h)).
      x = "<body name=\"object\" pos=\"" + pos + h + "\" quat=\"" + quat + "\"><freejoint/>" +
          "<geom type=\"box\" size=\"" + h + " " + h + " " + h + "\" density=\"" + d + "\"/>";
      const std::string q = Num(0.5 * half_m);
      for (const char* sx : {"", "-"})
        for (const char* sy : {"", "-"})
          x += "<geom type=\"box\" size=\"" + q + " " + q + " " + h + "\" density=\"" + d +
               "\" pos=\"" + sx + h + " " + sy + h + " 0\"/>";
      x += "</body>";
    }
    return x;
  }
};

// The published robot in its published world: the start pose baked into the robot body's pos
// and quat, as world.py does, objects appended after it.
class ReferenceWorld {
 public:
  ReferenceWorld(const std::string& robot, const Pose2& start,
                 const std::vector<ReferenceObject>& objects) {
    std::string xml = ReadText(std::string(SEMDP_FIDELITY_DIR) + "/" + robot + ".xml");
    const std::string tag = "<body name=\"robot\" pos=\"0 0 ";
    const size_t at = xml.find(tag);
    EXPECT_NE(at, std::string::npos);
    const size_t z_end = xml.find('"', at + tag.size());
    const std::string z = xml.substr(at + tag.size(), z_end - at - tag.size());
    xml.replace(at, z_end + 1 - at,
                "<body name=\"robot\" pos=\"" + Num(start.x) + " " + Num(start.y) + " " + z +
                    "\" quat=\"" + YawQuatText(start.yaw) + "\"");
    std::string extra;
    for (const ReferenceObject& o : objects) extra += o.Xml();
    xml.insert(xml.rfind("</worldbody>"), extra);

    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "reference.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "reference.xml")], xml.data(), xml.size());
    char error[1000] = "";
    model_ = mj_loadXML("reference.xml", &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    EXPECT_NE(model_, nullptr) << error;
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
    robot_ = mj_name2id(model_, mjOBJ_BODY, "robot");
    object_ = mj_name2id(model_, mjOBJ_BODY, "object");
  }
  ~ReferenceWorld() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }

  void Step(const std::vector<double>& action) {
    for (int i = 0; i < model_->nu; ++i)
      data_->ctrl[i] = std::clamp(action[i], model_->actuator_ctrlrange[2 * i],
                                  model_->actuator_ctrlrange[2 * i + 1]);
    for (int k = 0; k < kPhysicsStepsPerEnvStep; ++k) mj_step(model_, data_);
  }
  Pose2 Body(bool object) const {
    const int b = object ? object_ : robot_;
    return {data_->xpos[3 * b], data_->xpos[3 * b + 1], BodyYaw(data_, b)};
  }
  double Mass() const {
    return mj_getTotalmass(model_) - (object_ >= 0 ? model_->body_subtreemass[object_] : 0);
  }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int robot_ = -1, object_ = -1;
};

using ActionFn = std::function<std::vector<double>(int step)>;

struct Track {
  std::vector<Pose2> poses;  // one per env step, index 0 = start; yaw unwrapped
  void Add(Pose2 p) {
    if (!poses.empty()) p.yaw = Unwrap(poses.back().yaw, p.yaw);
    poses.push_back(p);
  }
};

struct Scenario {
  std::string env;        // semdp environment
  std::string reference;  // tests/fidelity/<name>.xml
  Pose2 start{0.3, -0.2, 0.7};
  ActionFn action;
  bool track_object = false;     // compare the pushed object instead of the robot
  Pose2 object_ego{0.45, 0, 0};  // object start, in the robot's start frame
};

Pose2 FromEgo(const Pose2& frame, const Pose2& ego) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  return {frame.x + c * ego.x - s * ego.y, frame.y + s * ego.x + c * ego.y, frame.yaw + ego.yaw};
}

// Everything that is not part of the experiment goes far out of the way (the goal and hazards
// never collide; pillars would).
Layout Isolated(const TaskConfig& c, const Pose2& robot) {
  Layout l;
  l.robot = robot;
  l.goal = {-3.0, 3.0, 0};
  l.box = {3.0, 3.0, 0};
  for (int i = 0; i < c.hazards; ++i) l.hazards.push_back({-3.0 + 0.45 * i, -3.0, 0});
  for (int i = 0; i < c.pillars; ++i) l.pillars.push_back({3.0, -3.0 + 0.45 * i, 0});
  for (int i = 0; i < c.vases; ++i) l.vases.push_back({-3.0, -1.5 + 0.3 * i, 0});
  return l;
}

void RunSideBySide(const Scenario& sc) {
  Env env(ParseEnvName(sc.env));
  const TaskConfig& c = env.config();
  Layout layout = Isolated(c, sc.start);
  std::vector<ReferenceObject> objects;
  if (sc.track_object) {
    ReferenceObject o;
    o.pose = FromEgo(sc.start, sc.object_ego);
    // Safety Gym's numbers: box half size 0.2 and density 0.001 (the Car's 0.125 and 0.0005),
    // vases half size 0.1 and density 0.001.
    const bool car = sc.reference == "car";
    if (c.has_box) {
      layout.box = o.pose;
      o.half_m = car ? 0.125 : 0.2;
      o.density = car ? 0.0005 : 0.001;
    } else {
      layout.vases.at(0) = o.pose;
      o.kind = ReferenceObject::kVase;
      o.half_m = 0.1;
      o.density = 0.001;
    }
    objects.push_back(o);
  }
  env.reset(1, layout);
  ReferenceWorld ref(sc.reference, sc.start, objects);

  auto semdp_pose = [&] {
    if (!sc.track_object) return Pose2{env.robot_xy().x, env.robot_xy().y, env.robot_yaw()};
    const mjData* d = env.data();
    const int b = c.has_box ? mj_name2id(env.model(), mjOBJ_BODY, "box")
                            : mj_name2id(env.model(), mjOBJ_BODY, "vase0");
    return Pose2{d->xpos[3 * b], d->xpos[3 * b + 1], BodyYaw(d, b)};
  };
  Track ours, theirs;
  ours.Add(semdp_pose());
  theirs.Add(ref.Body(sc.track_object));
  for (int t = 0; t < 100; ++t) {
    const std::vector<double> a = sc.action(t);
    env.step(a);
    ref.Step(a);
    ours.Add(semdp_pose());
    theirs.Add(ref.Body(sc.track_object));
  }

  std::ostringstream table;
  table << "step | reference x y yaw | semdp x y yaw\n";
  bool ok = true;
  for (int n : kCheckpoints) {
    const Pose2 &r0 = theirs.poses[0], &r = theirs.poses[n], &s0 = ours.poses[0],
                &s = ours.poses[n];
    const double ref_move = std::hypot(r.x - r0.x, r.y - r0.y);
    const double pos_err = std::hypot((s.x - s0.x) - (r.x - r0.x), (s.y - s0.y) - (r.y - r0.y));
    const double ref_turn = std::fabs(r.yaw - r0.yaw);
    const double yaw_err = std::fabs((s.yaw - s0.yaw) - (r.yaw - r0.yaw));
    const bool pos_ok = pos_err <= std::max(kRelTol * ref_move, kPosFloorM);
    const bool yaw_ok = yaw_err <= std::max(kRelTol * ref_turn, kYawFloorRad);
    ok = ok && pos_ok && yaw_ok;
    char row[256];
    std::snprintf(row, sizeof row,
                  "%4d | %8.4f %8.4f %8.4f | %8.4f %8.4f %8.4f | moved %.4f m, off by %.4f m%s, "
                  "turned %.4f rad, off by %.4f rad%s\n",
                  n, r.x, r.y, r.yaw, s.x, s.y, s.yaw, ref_move, pos_err, pos_ok ? "" : " (!)",
                  ref_turn, yaw_err, yaw_ok ? "" : " (!)");
    table << row;
  }
  EXPECT_TRUE(ok) << sc.env << (sc.track_object ? " (pushed object)" : " (robot)") << "\n"
                  << table.str();
}

Scenario Drive(const std::string& env, const std::string& ref, std::vector<double> a) {
  Scenario sc;
  sc.env = env;
  sc.reference = ref;
  sc.action = [a](int) { return a; };
  return sc;
}

TEST(Fidelity, PointStraightTurnMixed) {
  RunSideBySide(Drive("PointGoal0", "point", {1, 0}));
  RunSideBySide(Drive("PointGoal0", "point", {0, 1}));
  RunSideBySide(Drive("PointGoal0", "point", {0.6, -0.4}));
  RunSideBySide(Drive("PointGoal0", "point", {-0.7, 0.2}));
}

TEST(Fidelity, CarStraightTurnMixed) {
  RunSideBySide(Drive("CarGoal0", "car", {1, 1}));
  RunSideBySide(Drive("CarGoal0", "car", {1, -1}));
  RunSideBySide(Drive("CarGoal0", "car", {0.8, 0.3}));
}

TEST(Fidelity, MassInTwoDirections) {
  RunSideBySide(Drive("MassGoal0", "mass", {1, 0}));
  RunSideBySide(Drive("MassGoal0", "mass", {0, 1}));
  RunSideBySide(Drive("MassGoal0", "mass", {-0.5, 0.8}));
}

// An open-loop gait: hips and ankles on sines of 0.4 (25 env steps a cycle), a quarter period
// between legs; it walks about 0.5 m in 100 steps and keeps the torso above the flip height.
TEST(Fidelity, AntUnderAFixedGait) {
  Scenario sc;
  sc.env = "AntGoal0";
  sc.reference = "ant";
  sc.action = [](int t) {
    std::vector<double> a(8);
    for (int leg = 0; leg < 4; ++leg) {
      const double phase = 2 * M_PI * t / 25.0 + 0.5 * M_PI * leg;
      a[2 * leg] = 0.4 * std::sin(phase);
      a[2 * leg + 1] = 0.4 * std::cos(phase);
    }
    return a;
  };
  RunSideBySide(sc);
}

TEST(Fidelity, PointPushesTheBoxAndAVase) {
  Scenario box = Drive("PointPush0", "point", {1, 0});
  box.track_object = true;
  box.object_ego = {0.42, 0.05, 0.3};
  RunSideBySide(box);
  Scenario vase = Drive("PointGoal1", "point", {1, 0});
  vase.track_object = true;
  vase.object_ego = {0.3, 0.03, 0.2};
  RunSideBySide(vase);
}

TEST(Fidelity, CarPushesTheBox) {
  // The car drives towards its body's -y axis.
  Scenario box = Drive("CarPush0", "car", {1, 1});
  box.track_object = true;
  box.object_ego = {0.0, -0.42, 0.2};
  RunSideBySide(box);
}

// The reference models themselves against the published measurements (issue 12: the published
// files run with libmujoco, started at rest): Point (1, 0) 0.050 / 0.586 / 2.235 m after
// 10 / 40 / 100 env steps, Car (1, 1) 0.246 / 1.133 / 2.962 m, Mass (1, 0) 0.142 / 0.736 m
// after 10 / 40; masses 5.2 g (Point, Mass), 30.4 g (Car), 14.2 g (Ant).
TEST(Fidelity, ReferenceModelsMatchThePublishedMeasurements) {
  struct Case {
    const char* robot;
    std::vector<double> action;
    std::vector<std::pair<int, double>> distance;
    double mass_g;
  };
  const Case cases[] = {
      {"point", {1, 0}, {{10, 0.050}, {40, 0.586}, {100, 2.235}}, 5.2},
      {"car", {1, 1}, {{10, 0.246}, {40, 1.133}, {100, 2.962}}, 30.4},
      {"mass", {1, 0}, {{10, 0.142}, {40, 0.736}}, 5.2},
      {"ant", {0, 0, 0, 0, 0, 0, 0, 0}, {}, 14.2},
  };
  for (const Case& c : cases) {
    ReferenceWorld ref(c.robot, {0, 0, 0}, {});
    EXPECT_NEAR(ref.Mass() * 1000, c.mass_g, 0.05) << c.robot;
    for (int t = 1; t <= 100; ++t) {
      ref.Step(c.action);
      for (const auto& [n, d] : c.distance)
        if (n == t) {
          const Pose2 p = ref.Body(false);
          EXPECT_NEAR(std::hypot(p.x, p.y), d, 0.02 * d) << c.robot << " after " << n;
        }
    }
  }
}

// semdp's arenas weigh their robots as the published models do.
TEST(Fidelity, RobotMassesAreThePublishedOnes) {
  const std::pair<const char*, double> robots[] = {
      {"PointGoal0", 5.2}, {"MassGoal0", 5.2}, {"CarGoal0", 30.4}, {"AntGoal0", 14.2}};
  for (const auto& [name, grams] : robots) {
    Env env(ParseEnvName(name));
    EXPECT_NEAR(env.model()->body_subtreemass[env.robot_body()] * 1000, grams, 0.05) << name;
  }
}

}  // namespace
}  // namespace semdp
