#include "engine/learn/raw_action_driver.h"

namespace semdp::learn {

RawActionDriver::RawActionDriver(Env* env, const std::string& path, const Json& header)
    : runner_(env, path, header) {}

RawActionDriver::RawActionDriver(Env* env, const std::string& path) : runner_(env, path) {}

void RawActionDriver::Reset(uint64_t seed) {
  runner_.Reset(seed);
  history_.Clear();
  timeline_.Clear();
}

void RawActionDriver::Step() {
  runner_.Step();
  history_.AppendStep(runner_.episode_reward(), runner_.episode_cost());
}

bool RawActionDriver::GoOnFrom(EpisodeDriver* before) {
  auto* other = dynamic_cast<RawActionDriver*>(before);
  if (other == nullptr || &other->env() != &env()) return false;
  runner_.Restore(other->runner_.Snapshot());  // the trail and the episode's sums so far
  history_ = std::move(other->history_);
  timeline_ = std::move(other->timeline_);
  return true;
}

void RawActionDriver::RestoreRecorded(int step) {
  runner_.Restore(timeline_.at(step));
  history_.TruncateSteps(static_cast<size_t>(step));
}

}  // namespace semdp::learn
