#include "engine/loop/loop_driver.h"

#include "engine/loop/frame_record.h"

namespace semdp {

LoopDriver::LoopDriver(Env* env, SubgoalPolicy* policy, const LoopSettings& settings)
    : policy_(policy), runner_(env, policy, settings) {}

LoopDriver::LoopDriver(Env* env, std::unique_ptr<SubgoalPolicy> policy,
                       const LoopSettings& settings)
    : owned_(std::move(policy)), policy_(owned_.get()), runner_(env, policy_, settings) {}

void LoopDriver::Reset(uint64_t seed) {
  runner_.Reset(seed);
  history_.Clear();
  timeline_.Clear();
}

void LoopDriver::Step() {
  runner_.Step();
  history_.Append(runner_);
}

void LoopDriver::Record() {
  timeline_.Record(runner_);
}

void LoopDriver::RestoreRecorded(int step) {
  runner_.Restore(timeline_.at(step));
  history_.TruncateSteps(static_cast<size_t>(step));
}

bool LoopDriver::GoOnFrom(EpisodeDriver* before) {
  auto* other = dynamic_cast<LoopDriver*>(before);
  if (other == nullptr || &other->env() != &env()) return false;
  // The plan, the path and the episode's sums so far; the next plan is this policy's.
  runner_.Restore(other->runner_.Snapshot());
  history_ = std::move(other->history_);
  timeline_ = std::move(other->timeline_);
  return true;
}

Json LoopDriver::FrameRecord(int frame) const {
  return LoopFrameRecord(frame, runner_);
}

}  // namespace semdp
