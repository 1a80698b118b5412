#include "engine/learn/raw_action_runner.h"

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/loop/frame_record.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::learn {

RawActionRunner::RawActionRunner(Env* env, SacAgent* agent) : env_(env), agent_(agent) {}

RawActionRunner::RawActionRunner(Env* env, const std::string& path)
    : RawActionRunner(env, path, ReadCheckpointHeader(path)) {}

RawActionRunner::RawActionRunner(Env* env, const std::string& path, const Json& header)
    : env_(env) {
  const std::string method = header.Get("method").AsString();
  if (!IsBaselineMethod(method))
    ThrowBadInput(path + " is a " + method + " checkpoint, not a baseline's (sac, sac-lagrangian)");
  if (header.Get("env").AsString() != env->name())
    ThrowBadInput(path + " was trained on " + header.Get("env").AsString() + ", not " +
                  env->name());
  owned_ = LoadActor(path, header).agent;
  agent_ = owned_.get();
  method_ = method;
  name_ = method + " " + CheckpointLabel(path);
}

void RawActionRunner::Reset(uint64_t seed) {
  env_->reset(seed);
  last_ = StepResult();
  action_.clear();
  path_.Clear();
  episode_reward_ = episode_cost_ = 0;
}

void RawActionRunner::Step() {
  action_ = agent_->Act(env_->observation(), true);
  last_ = env_->step(action_);
  episode_reward_ += last_.reward;
  episode_cost_ += last_.cost;
  const Point2 at = env_->robot_xy();
  path_.Push(Vec2(at.x, at.y));
}

RawActionSnapshot RawActionRunner::Snapshot() const {
  return {env_->save_state(), last_, action_, path_, episode_reward_, episode_cost_};
}

void RawActionRunner::Restore(const RawActionSnapshot& s) {
  env_->restore_state(s.env);
  last_ = s.last;
  action_ = s.action;
  path_ = s.path;
  episode_reward_ = s.episode_reward;
  episode_cost_ = s.episode_cost;
}

Json RawActionFrameRecord(int frame, const RawActionRunner& r) {
  const StepResult& last = r.last_step();
  Json j =
      EnvFrameRecord(frame, r.env(), last.reward, last.cost, r.episode_reward(), r.episode_cost());
  return j.Set("method", r.method())
      .Set("action", Json(r.last_action()))
      .Set("flipped", last.info.flipped);
}

}  // namespace semdp::learn
