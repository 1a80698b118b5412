#include "engine/loop/semdp_batch.h"

#include <algorithm>
#include <exception>
#include <string>
#include <thread>

#include "engine/core/error.h"

namespace semdp {

SemdpBatch::SemdpBatch(const EnvSpec& spec, const EnvOptions& options, int n, int threads,
                       uint64_t seed, const LoopSettings& settings)
    : seed_(seed) {
  if (n < 1 || n > 1024)
    ThrowBadInput("a batch needs 1..1024 environments, not " + std::to_string(n));
  if (threads < 1 || threads > 256)
    ThrowBadInput("a batch runs on 1..256 threads, not " + std::to_string(threads));
  threads_ = std::min(threads, n);
  for (int i = 0; i < n; ++i) {
    auto slot = std::make_unique<Slot>();
    slot->env = std::make_unique<Env>(spec, options);
    slot->runner = std::make_unique<SemdpRunner>(slot->env.get(), &slot->policy, settings);
    slots_.push_back(std::move(slot));
  }
  Reset();
}

SemdpBatch::~SemdpBatch() = default;

uint64_t SemdpBatch::episode_seed(int i) const {
  return seed_ + static_cast<uint64_t>(i) + static_cast<uint64_t>(size()) * slots_.at(i)->episodes;
}

void SemdpBatch::Reset() {
  for (int i = 0; i < size(); ++i) {
    Slot& s = *slots_[i];
    s.episodes = 0;
    s.result = {};
    s.plan = {};
    s.final_obs.clear();
    s.runner->Reset(episode_seed(i));
  }
}

void SemdpBatch::StepSlot(int i) {
  Slot& s = *slots_[i];
  s.result = RunHighLevelStep(s.runner.get());
  s.plan = s.runner->plan();
  if (!s.result.done) return;
  s.final_obs = s.env->observation();
  ++s.episodes;
  s.runner->Reset(episode_seed(i));
}

void SemdpBatch::Step(const std::vector<HighAction>& actions) {
  if (static_cast<int>(actions.size()) != size())
    ThrowBadInput("a batch of " + std::to_string(size()) +
                  " environments needs as many actions, not " + std::to_string(actions.size()));
  for (int i = 0; i < size(); ++i) slots_[i]->policy.next = ClipHighAction(actions[i]);
  // A high-level step is milliseconds of planning and physics, so a thread per share and step
  // costs little beside it and keeps no pool to manage.
  std::vector<std::exception_ptr> errors(size());
  auto share = [&](int t) {
    for (int i = t; i < size(); i += threads_) {
      try {
        StepSlot(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads_; ++t) helpers.emplace_back(share, t);
  share(0);
  for (std::thread& h : helpers) h.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace semdp
