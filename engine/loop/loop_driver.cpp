#include "engine/loop/loop_driver.h"

#include "engine/loop/frame_record.h"

namespace semdp {

LoopDriver::LoopDriver(Env* env, SubgoalPolicy* policy, const LoopSettings& settings)
    : RunnerDriver(env, policy, settings), policy_(policy) {}

LoopDriver::LoopDriver(Env* env, std::unique_ptr<SubgoalPolicy> policy,
                       const LoopSettings& settings)
    : OwnedSubgoalPolicy{std::move(policy)},
      RunnerDriver(env, owned_policy.get(), settings),
      policy_(owned_policy.get()) {}

void LoopDriver::Step() {
  runner_.Step();
  history_.Append(runner_);
}

Json LoopDriver::FrameRecord(int frame) const {
  return LoopFrameRecord(frame, runner_);
}

}  // namespace semdp
