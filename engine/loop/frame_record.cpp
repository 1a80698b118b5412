#include "engine/loop/frame_record.h"

namespace semdp {
namespace {

// `method`: what chose the actions ("semdp" for the loop; a baseline's method; null for the
// caller's own).
Json Common(int frame, const Env& env, const Json& method, double reward, double cost,
            double episode_reward, double episode_cost) {
  Json j = Json::Object();
  j.Set("frame", frame)
      .Set("method", method)
      .Set("episode_seed", static_cast<unsigned long long>(env.seed()))
      .Set("step", env.step_count())
      .Set("time_s", env.data()->time)
      .Set("reward", reward)
      .Set("cost", cost)
      .Set("episode_reward", episode_reward)
      .Set("episode_cost", episode_cost);
  // Where the robot is and how it stands: enough to see when and how an Ant falls
  // (robot_up_z is the torso's up axis against the world's, 1 upright, below 0 upside down).
  const std::array<double, 3> pos = env.robot_pos();
  j.Set("robot", Json(std::vector<double>{pos[0], pos[1], pos[2]}))
      .Set("robot_yaw", env.robot_yaw())
      .Set("robot_up_z", env.robot_mat()[8])
      .Set("goal", Json(std::vector<double>{env.goal_xy().x, env.goal_xy().y}));
  if (env.config().has_box)
    j.Set("box", Json(std::vector<double>{env.box_xy().x, env.box_xy().y}));
  else
    j.Set("box", nullptr);
  return j;
}

void NoPlan(Json* j) {
  j->Set("lambda", nullptr).Set("rounds", 0).Set("min_clearance", nullptr).Set("plan_ms", nullptr);
}

}  // namespace

Json LoopFrameRecord(int frame, const SemdpRunner& r) {
  const LoopStep& last = r.last_step();
  Json j = Common(frame, r.env(), Json("semdp"), last.env.reward, last.env.cost, r.episode_reward(),
                  r.episode_cost());
  if (!r.has_plan()) {
    NoPlan(&j);
    return j;
  }
  const PlanResult& p = r.plan();
  j.Set("lambda", p.lambda)
      .Set("rounds", static_cast<int>(p.trace.rounds.size()))
      .Set("min_clearance", p.clearance.min_m)
      .Set("feasible", p.feasible)
      .Set("plan_ms", p.trace.ms_total)
      .Set("planned", last.planned)
      .Set("subgoal", Json(std::vector<double>{p.subgoal_world.x(), p.subgoal_world.y()}))
      .Set("target", Json(std::vector<double>{last.target.world.x(), last.target.world.y()}))
      .Set("target_waypoint", last.target.waypoint)
      .Set("target_last", last.target.last)
      .Set("action", Json(last.action))
      .Set("flipped", last.env.info.flipped);
  return j;
}

Json EnvFrameRecord(int frame, const Env& env, double reward, double cost, double episode_reward,
                    double episode_cost) {
  Json j = Common(frame, env, Json(nullptr), reward, cost, episode_reward, episode_cost);
  NoPlan(&j);
  return j;
}

std::string SidecarPath(const std::string& video_path) {
  const std::string ext = ".mp4";
  const bool mp4 = video_path.size() > ext.size() &&
                   video_path.compare(video_path.size() - ext.size(), ext.size(), ext) == 0;
  return (mp4 ? video_path.substr(0, video_path.size() - ext.size()) : video_path) + ".jsonl";
}

}  // namespace semdp
