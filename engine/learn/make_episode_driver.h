// The episode driver for a policy by name: a baseline's checkpoint (sac, sac-lagrangian) on raw
// actions, else the SE-MDP loop with an SE-MDP checkpoint or a built-in subgoal policy. Shared
// by the viewer and the headless renderer, so the two pick a driver by the same rule.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "engine/core/json.h"
#include "engine/loop/episode_driver.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::learn {

// `policy` is "scripted", "random" or a checkpoint path; `header` is that checkpoint's, if the
// caller has read it (else it is read here). Throws semdp::Error for an unknown name, a
// checkpoint of another environment or a bad follower in `loop`.
std::unique_ptr<EpisodeDriver> MakeEpisodeDriver(Env* env, const std::string& policy,
                                                 const Json* header, uint64_t seed,
                                                 const LoopSettings& loop);

}  // namespace semdp::learn
