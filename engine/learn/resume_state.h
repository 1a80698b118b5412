// What a checkpoint's "extra" record carries for resuming a run exactly, beyond the networks:
// the exploration generator's state, and what to tell the user when the resumed process differs
// from the one that wrote it (BLAS kernels, physics, the SE-MDP's update order, a checkpoint
// taken mid-episode).
#pragma once
#include <string>

#include "engine/core/json.h"
#include "engine/core/rng.h"
#include "engine/learn/checkpoint.h"

namespace semdp::learn {

// How an SE-MDP step orders its SAC update and the storing of its transition, recorded in the
// checkpoint (extra.update_order): "update_first" draws the step's minibatch from the
// transitions stored before the step (so the update can run beside it, train --threads 2).
inline constexpr const char* kSemdpUpdateOrder = "update_first";

// Four hex strings (JSON numbers cannot hold 64 bits).
Json RngStateToJson(const Rng& rng);
// From extra["explore_rng"] when present (older checkpoints keep the seed's fresh stream).
// Throws semdp::Error (bad input) naming `path` for a malformed record.
void RestoreRngState(const Json& extra, const std::string& path, Rng* rng);

// The notices for resuming the checkpoint at `path` in this process, joined with "; " (empty:
// it continues exactly as it would have).
std::string ResumeNotices(const CheckpointInfo& info, const std::string& path);

}  // namespace semdp::learn
