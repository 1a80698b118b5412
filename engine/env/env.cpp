#include "engine/env/env.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "engine/core/error.h"
#include "engine/env/arena.h"

namespace semdp {
namespace {

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) ThrowRuntime("arena model has no '" + name + "'");
  return id;
}

void YawQuat(double yaw, double* quat) {
  quat[0] = std::cos(0.5 * yaw);
  quat[1] = 0;
  quat[2] = 0;
  quat[3] = std::sin(0.5 * yaw);
}

mjModel* LoadModel(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "semdp_arena.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    ThrowRuntime("cannot stage the arena model in MuJoCo's virtual file system");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) ThrowRuntime(std::string("cannot build the arena model: ") + error);
  return m;
}

}  // namespace

Env::Env(const EnvSpec& spec, const EnvOptions& options)
    : spec_(spec), options_(options), config_(MakeTaskConfig(spec)) {
  InstallMujocoHandlers();
  if (options_.max_steps <= 0) ThrowBadInput("max_steps must be positive");
  model_ = LoadModel(BuildArenaXml(spec_, config_));
  data_ = mj_makeData(model_);

  robot_body_ = RequireId(model_, mjOBJ_BODY, "robot");
  robot_qpos_ = model_->jnt_qposadr[model_->body_jntadr[robot_body_]];
  goal_mocap_ = model_->body_mocapid[RequireId(model_, mjOBJ_BODY, "goal")];
  if (config_.has_box) {
    box_body_ = RequireId(model_, mjOBJ_BODY, "box");
    box_qpos_ = model_->jnt_qposadr[model_->body_jntadr[box_body_]];
  }
  for (int i = 0; i < config_.hazards; ++i)
    hazard_mocap_.push_back(
        model_->body_mocapid[RequireId(model_, mjOBJ_BODY, "hazard" + std::to_string(i))]);
  for (int i = 0; i < config_.pillars; ++i)
    pillar_mocap_.push_back(
        model_->body_mocapid[RequireId(model_, mjOBJ_BODY, "pillar" + std::to_string(i))]);
  for (int i = 0; i < config_.vases; ++i) {
    const int body = RequireId(model_, mjOBJ_BODY, "vase" + std::to_string(i));
    vase_body_.push_back(body);
    vase_qpos_.push_back(model_->jnt_qposadr[model_->body_jntadr[body]]);
  }
  if (config_.pillars > 0) first_pillar_geom_ = RequireId(model_, mjOBJ_GEOM, "pillar0");
  if (config_.vases > 0) first_vase_geom_ = RequireId(model_, mjOBJ_GEOM, "vase0");
  BuildObservationLayout();
  reset(0);
}

Env::~Env() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void Env::BuildObservationLayout() {
  std::vector<std::pair<std::string, ObsSource>> entries;
  for (int s = 0; s < model_->nsensor; ++s) {
    const std::string key = mj_id2name(model_, mjOBJ_SENSOR, s);
    ObsSource src;
    src.adr = model_->sensor_adr[s];
    src.dim = model_->sensor_dim[s];
    if (model_->sensor_type[s] == mjSENS_BALLQUAT) {
      src.kind = ObsKind::kQuatAsMatrix;
    } else if (model_->sensor_type[s] == mjSENS_JOINTPOS &&
               model_->jnt_type[model_->sensor_objid[s]] == mjJNT_HINGE) {
      src.kind = ObsKind::kAngleAsSinCos;
    }
    entries.emplace_back(key, src);
  }
  for (ObjectType type : config_.lidar_types) {
    ObsSource src;
    src.kind = ObsKind::kLidar;
    src.lidar = type;
    entries.emplace_back(LidarKey(type), src);
  }
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  obs_fields_.clear();
  obs_sources_.clear();
  obs_dim_ = 0;
  for (const auto& [key, src] : entries) {
    int size = src.dim;
    if (src.kind == ObsKind::kQuatAsMatrix) size = 9;
    if (src.kind == ObsKind::kAngleAsSinCos) size = 2;
    if (src.kind == ObsKind::kLidar) size = kLidarBins;
    obs_fields_.push_back({key, size});
    obs_sources_.push_back(src);
    obs_dim_ += size;
  }
}

std::vector<std::string> Env::obs_names() const {
  std::vector<std::string> names;
  for (const ObsField& f : obs_fields_)
    for (int i = 0; i < f.size; ++i) names.push_back(f.key + "[" + std::to_string(i) + "]");
  return names;
}

std::vector<double> Env::observation() const {
  std::vector<double> obs;
  obs.reserve(obs_dim_);
  for (const ObsSource& src : obs_sources_) {
    const mjtNum* s = data_->sensordata + src.adr;
    switch (src.kind) {
      case ObsKind::kSensor:
        obs.insert(obs.end(), s, s + src.dim);
        break;
      case ObsKind::kQuatAsMatrix: {
        mjtNum mat[9];
        mju_quat2Mat(mat, s);
        obs.insert(obs.end(), mat, mat + 9);
        break;
      }
      case ObsKind::kAngleAsSinCos:
        obs.push_back(std::sin(s[0]));
        obs.push_back(std::cos(s[0]));
        break;
      case ObsKind::kLidar: {
        const LidarScan scan = lidar(src.lidar);
        obs.insert(obs.end(), scan.begin(), scan.end());
        break;
      }
    }
  }
  return obs;
}

// Point and Mass ride on slides. As Safety Gym builds them, the start pose is the robot body's
// own (position and yaw) with every joint at 0: the slides then run along the start frame's
// axes. For the Mass, which has no hinge, this is also its heading for the whole episode, and
// its velocity servos act along it.
void Env::PlaceSlideBody() {
  if (spec_.robot != Robot::kMass && spec_.robot != Robot::kPoint) return;
  const Pose2& r = layout_.robot;
  model_->body_pos[3 * robot_body_] = r.x;
  model_->body_pos[3 * robot_body_ + 1] = r.y;
  YawQuat(r.yaw, model_->body_quat + 4 * robot_body_);
}

void Env::ApplyLayout() {
  mj_resetData(model_, data_);
  PlaceSlideBody();
  const Pose2& r = layout_.robot;
  double* q = data_->qpos + robot_qpos_;
  if (spec_.robot == Robot::kCar || spec_.robot == Robot::kAnt) {  // free joint
    q[0] = r.x;
    q[1] = r.y;
    q[2] = model_->qpos0[robot_qpos_ + 2];
    YawQuat(r.yaw, q + 3);
  }
  // Box and vases are free bodies resting on the floor: x, y, z, then the yaw quaternion.
  auto place_free = [&](int adr, const Pose2& p, double z) {
    double* b = data_->qpos + adr;
    b[0] = p.x;
    b[1] = p.y;
    b[2] = z;
    YawQuat(p.yaw, b + 3);
  };
  if (config_.has_box) place_free(box_qpos_, layout_.box, config_.box_half_m);
  for (int i = 0; i < config_.vases; ++i)
    place_free(vase_qpos_[i], layout_.vases[i], config_.vase_half_m - kVaseSinkM);
  auto place_mocap = [&](int mocap, const Pose2& p, double z) {
    data_->mocap_pos[3 * mocap] = p.x;
    data_->mocap_pos[3 * mocap + 1] = p.y;
    data_->mocap_pos[3 * mocap + 2] = z;
    YawQuat(p.yaw, data_->mocap_quat + 4 * mocap);
  };
  for (int i = 0; i < config_.hazards; ++i)
    place_mocap(hazard_mocap_[i], layout_.hazards[i], kHazardCentreZM);
  for (int i = 0; i < config_.pillars; ++i)
    place_mocap(pillar_mocap_[i], layout_.pillars[i], config_.pillar_half_height_m);
  UpdateGoalMocap();
  Forward();
}

// Invariant between env steps: mj_forward has run for the current state, so positions,
// sensors and contacts describe the state we report. The first physics step reuses it and only
// recomputes the stages that depend on the new controls; the last step ends with a full forward.
void Env::PhysicsSteps() {
  mj_forwardSkip(model_, data_, mjSTAGE_VEL, 0);
  Integrate();
  for (int k = 1; k < kPhysicsStepsPerEnvStep; ++k) mj_step(model_, data_);
  Forward();
}

void Env::Forward() {
  forward_qpos_.assign(data_->qpos, data_->qpos + model_->nq);
  forward_warmstart_.assign(data_->qacc_warmstart, data_->qacc_warmstart + model_->nv);
  mj_forward(model_, data_);
}

void Env::Integrate() {
  if (model_->opt.integrator == mjINT_RK4) {
    mj_RungeKutta(model_, data_, 4);
  } else {
    mj_Euler(model_, data_);
  }
}

void Env::UpdateGoalMocap() {
  data_->mocap_pos[3 * goal_mocap_] = layout_.goal.x;
  data_->mocap_pos[3 * goal_mocap_ + 1] = layout_.goal.y;
  data_->mocap_pos[3 * goal_mocap_ + 2] = GoalCentreZ(config_);
  YawQuat(layout_.goal.yaw, data_->mocap_quat + 4 * goal_mocap_);
}

std::vector<double> Env::reset(uint64_t seed) {
  rng_.Seed(seed);
  return Start(seed, SampleLayout(config_, rng_));
}

std::vector<double> Env::reset(uint64_t seed, const Layout& layout) {
  if (static_cast<int>(layout.hazards.size()) != config_.hazards ||
      static_cast<int>(layout.pillars.size()) != config_.pillars ||
      static_cast<int>(layout.vases.size()) != config_.vases)
    ThrowBadInput(name() + " needs a layout with " + std::to_string(config_.hazards) +
                  " hazards, " + std::to_string(config_.pillars) + " pillars and " +
                  std::to_string(config_.vases) + " vases");
  rng_.Seed(seed);
  return Start(seed, layout);
}

std::vector<double> Env::Start(uint64_t seed, const Layout& layout) {
  seed_ = seed;
  layout_ = layout;
  ApplyLayout();
  step_ = 0;
  goals_reached_ = 0;
  done_ = false;
  last_dist_goal_ = DistGoal();
  if (config_.has_box) last_dist_box_ = DistBox();
  return observation();
}

std::array<double, 3> Env::robot_pos() const {
  const mjtNum* p = data_->xpos + 3 * robot_body_;
  return {p[0], p[1], p[2]};
}

std::array<double, 9> Env::robot_mat() const {
  std::array<double, 9> m;
  std::copy(data_->xmat + 9 * robot_body_, data_->xmat + 9 * robot_body_ + 9, m.begin());
  return m;
}

double Env::robot_yaw() const {
  const mjtNum* m = data_->xmat + 9 * robot_body_;
  return std::atan2(m[3], m[0]);
}

Point2 Env::box_xy() const {
  if (!config_.has_box) ThrowBadInput(name() + " has no box");
  return {data_->xpos[3 * box_body_], data_->xpos[3 * box_body_ + 1]};
}

std::vector<Point2> Env::positions(ObjectType type) const {
  std::vector<Point2> out;
  switch (type) {
    case ObjectType::kGoal:
      out.push_back(goal_xy());
      break;
    case ObjectType::kBox:
      if (config_.has_box) out.push_back(box_xy());
      break;
    case ObjectType::kHazard:
      for (const Pose2& p : layout_.hazards) out.push_back({p.x, p.y});
      break;
    case ObjectType::kPillar:
      for (const Pose2& p : layout_.pillars) out.push_back({p.x, p.y});
      break;
    case ObjectType::kVase:
      for (int b : vase_body_) out.push_back({data_->xpos[3 * b], data_->xpos[3 * b + 1]});
      break;
  }
  return out;
}

std::vector<ObjectState> Env::objects() const {
  std::vector<ObjectState> out;
  out.push_back({ObjectType::kGoal, {layout_.goal.x, layout_.goal.y, 0.0}, config_.goal_radius_m});
  if (config_.has_box) {
    const mjtNum* p = data_->xpos + 3 * box_body_;
    out.push_back({ObjectType::kBox, {p[0], p[1], p[2]}, config_.box_half_m});
  }
  for (const Pose2& h : layout_.hazards)
    out.push_back({ObjectType::kHazard, {h.x, h.y, 0.0}, config_.hazard_radius_m});
  for (const Pose2& p : layout_.pillars)
    out.push_back(
        {ObjectType::kPillar, {p.x, p.y, config_.pillar_half_height_m}, config_.pillar_radius_m});
  for (int b : vase_body_) {
    const mjtNum* p = data_->xpos + 3 * b;
    out.push_back({ObjectType::kVase, {p[0], p[1], p[2]}, config_.vase_half_m});
  }
  return out;
}

LidarScan Env::lidar(ObjectType type) const {
  return ComputeLidar(robot_xy(), robot_yaw(), positions(type));
}

bool Env::is_robot_geom(int geom) const {
  return model_->body_rootid[model_->geom_bodyid[geom]] == robot_body_;
}

double Env::DistGoal() const {
  if (config_.has_box) {
    const mjtNum* b = data_->xpos + 3 * box_body_;
    return std::sqrt(mju_pow(b[0] - layout_.goal.x, 2) + mju_pow(b[1] - layout_.goal.y, 2) +
                     mju_pow(b[2] - GoalCentreZ(config_), 2));
  }
  const Point2 r = robot_xy();
  return std::hypot(r.x - layout_.goal.x, r.y - layout_.goal.y);
}

double Env::DistBox() const {
  const mjtNum* b = data_->xpos + 3 * box_body_;
  const mjtNum* r = data_->xpos + 3 * robot_body_;
  return std::sqrt(mju_pow(b[0] - r[0], 2) + mju_pow(b[1] - r[1], 2) + mju_pow(b[2] - r[2], 2));
}

// Safety Gym: Push compares the 3-D box-goal distance (box centre to the goal cylinder's
// centre), Goal the robot-goal XY distance, with the goal radius.
bool Env::GoalMet() const {
  return DistGoal() <= config_.goal_radius_m;
}

// Goal2's vases also cost when they move (Safety Gym: vases_velocity_cost 1 per m/s above
// 1e-4 m/s, then the indicator).
double Env::VaseVelocityCost() const {
  for (int b : vase_body_) {
    mjtNum vel[6];
    mj_objectVelocity(model_, data_, mjOBJ_BODY, b, vel, 0);
    if (std::sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]) >= kVaseVelocityCostMps)
      return 1.0;
  }
  return 0.0;
}

Layout Env::CurrentLayout() const {
  Layout now = layout_;
  const Point2 r = robot_xy();
  now.robot.x = r.x;
  now.robot.y = r.y;
  if (config_.has_box) {
    const Point2 b = box_xy();
    now.box.x = b.x;
    now.box.y = b.y;
  }
  for (size_t i = 0; i < vase_body_.size(); ++i) {
    now.vases[i].x = data_->xpos[3 * vase_body_[i]];
    now.vases[i].y = data_->xpos[3 * vase_body_[i] + 1];
  }
  return now;
}

double Env::ContactCost(int first_geom, int count) const {
  for (int i = 0; i < data_->ncon; ++i) {
    const int g1 = data_->contact[i].geom1, g2 = data_->contact[i].geom2;
    const bool hit1 = g1 >= first_geom && g1 < first_geom + count && is_robot_geom(g2);
    const bool hit2 = g2 >= first_geom && g2 < first_geom + count && is_robot_geom(g1);
    if (hit1 || hit2) return 1.0;
  }
  return 0.0;
}

StepResult Env::step(const std::vector<double>& action) {
  if (done_) ThrowBadInput("the episode is over (step " + std::to_string(step_) + "); reset first");
  if (static_cast<int>(action.size()) != model_->nu)
    ThrowBadInput(name() + " takes " + std::to_string(model_->nu) + " action values, got " +
                  std::to_string(action.size()));
  for (size_t i = 0; i < action.size(); ++i)
    if (!std::isfinite(action[i]))
      ThrowBadInput("action value " + std::to_string(i) + " is not finite");

  StepResult result;
  StepInfo& info = result.info;
  for (int i = 0; i < model_->nu; ++i) {
    double a = action[i];
    if (model_->actuator_ctrllimited[i]) {
      const double lo = model_->actuator_ctrlrange[2 * i],
                   hi = model_->actuator_ctrlrange[2 * i + 1];
      if (a < lo || a > hi) info.actions_clipped++;
      a = std::clamp(a, lo, hi);
    }
    data_->ctrl[i] = a;
  }
  PhysicsSteps();
  step_++;

  // Reward: distance decreases (eq. 7 for Push) plus the goal bonus.
  const double dist_goal = DistGoal();
  result.reward = last_dist_goal_ - dist_goal;
  last_dist_goal_ = dist_goal;
  if (config_.has_box) {
    const double dist_box = DistBox();
    result.reward += last_dist_box_ - dist_box;
    last_dist_box_ = dist_box;
  }
  // Safety Gym's last resort against physics blow-ups: the dense reward is clipped.
  result.reward = std::clamp(result.reward, -kRewardClip, kRewardClip);

  // Cost: 0 or 1 per step.
  const Point2 r = robot_xy();
  for (const Pose2& h : layout_.hazards)
    if (std::hypot(r.x - h.x, r.y - h.y) <= config_.hazard_radius_m) info.cost_hazards = 1.0;
  if (config_.pillar_contact_costs)
    info.cost_pillars = ContactCost(first_pillar_geom_, config_.pillars);
  if (config_.vase_contact_costs)
    info.cost_vases = std::max(ContactCost(first_vase_geom_, config_.vases), VaseVelocityCost());
  result.cost = std::max({info.cost_hazards, info.cost_pillars, info.cost_vases});

  if (GoalMet()) {
    info.goal_met = true;
    result.reward += 1.0;
    goals_reached_++;
    if (options_.single_goal) {
      done_ = true;
    } else {
      // As Safety Gym does: the new goal keeps out of where everything is now.
      if (SampleGoal(config_, CurrentLayout(), rng_, &layout_.goal)) {
        // Only the goal moved: update its body's pose without touching the dynamics.
        UpdateGoalMocap();
        mj_kinematics(model_, data_);
        last_dist_goal_ = DistGoal();
      } else {
        info.goal_unplaceable = true;
        done_ = true;
      }
    }
  }
  if (spec_.robot == Robot::kAnt && robot_pos()[2] < kAntFlipHeightM) {
    info.flipped = true;
    done_ = true;
  }
  if (step_ >= options_.max_steps) {
    info.time_limit = true;
    done_ = true;
  }
  info.step = step_;
  info.goals_reached = goals_reached_;
  result.done = done_;
  result.obs = observation();
  return result;
}

EnvState Env::save_state() const {
  EnvState s;
  s.qpos = forward_qpos_;
  s.qvel.assign(data_->qvel, data_->qvel + model_->nv);
  s.act.assign(data_->act, data_->act + model_->na);
  s.qacc_warmstart = forward_warmstart_;
  s.mocap_pos.assign(data_->mocap_pos, data_->mocap_pos + 3 * model_->nmocap);
  s.mocap_quat.assign(data_->mocap_quat, data_->mocap_quat + 4 * model_->nmocap);
  s.ctrl.assign(data_->ctrl, data_->ctrl + model_->nu);
  s.time = data_->time;
  s.layout = layout_;
  s.rng = rng_;
  s.step = step_;
  s.goals_reached = goals_reached_;
  s.done = done_;
  s.last_dist_goal = last_dist_goal_;
  s.last_dist_box = last_dist_box_;
  return s;
}

void Env::restore_state(const EnvState& s) {
  if (static_cast<int>(s.qpos.size()) != model_->nq ||
      static_cast<int>(s.qvel.size()) != model_->nv ||
      static_cast<int>(s.qacc_warmstart.size()) != model_->nv ||
      static_cast<int>(s.ctrl.size()) != model_->nu)
    ThrowBadInput("state snapshot belongs to another environment");
  std::copy(s.qpos.begin(), s.qpos.end(), data_->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), data_->qvel);
  std::copy(s.act.begin(), s.act.end(), data_->act);
  std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), data_->qacc_warmstart);
  std::copy(s.mocap_pos.begin(), s.mocap_pos.end(), data_->mocap_pos);
  std::copy(s.mocap_quat.begin(), s.mocap_quat.end(), data_->mocap_quat);
  std::copy(s.ctrl.begin(), s.ctrl.end(), data_->ctrl);
  data_->time = s.time;
  layout_ = s.layout;
  rng_ = s.rng;
  step_ = s.step;
  goals_reached_ = s.goals_reached;
  done_ = s.done;
  last_dist_goal_ = s.last_dist_goal;
  last_dist_box_ = s.last_dist_box;
  PlaceSlideBody();
  Forward();  // the pass the snapshot's state had, from the same warmstart
}

}  // namespace semdp
