#include "engine/learn/make_episode_driver.h"

#include <filesystem>
#include <optional>

#include "engine/learn/checkpoint.h"
#include "engine/learn/raw_action_driver.h"
#include "engine/learn/sac_policies.h"
#include "engine/loop/loop_driver.h"

namespace semdp::learn {

std::unique_ptr<EpisodeDriver> MakeEpisodeDriver(Env* env, const std::string& policy,
                                                 const Json* header, uint64_t seed,
                                                 const LoopSettings& loop) {
  std::optional<Json> read;  // a checkpoint's header, when the caller has not read it
  if (header == nullptr && policy != "scripted" && policy != "random" &&
      std::filesystem::is_regular_file(policy))
    header = &read.emplace(ReadCheckpointHeader(policy));
  if (header != nullptr && IsBaselineMethod(header->Get("method").AsString()))
    return std::make_unique<RawActionDriver>(env, policy, *header);
  if (header != nullptr)
    return std::make_unique<LoopDriver>(
        env, std::make_unique<CheckpointSubgoalPolicy>(policy, *header, env->name()), loop);
  // scripted or random; anything else is MakeAnySubgoalPolicy's unknown-name error.
  return std::make_unique<LoopDriver>(env, MakeAnySubgoalPolicy(policy, seed, env->name()), loop);
}

}  // namespace semdp::learn
