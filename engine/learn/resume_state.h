// What a checkpoint's "extra" record carries for resuming a run exactly, beyond the networks:
// the exploration generator's state, and what to tell the user when the resumed process differs
// from the one that wrote it (BLAS kernels, physics, a checkpoint taken mid-episode).
#pragma once
#include <string>

#include "engine/core/json.h"
#include "engine/core/rng.h"
#include "engine/learn/checkpoint.h"

namespace semdp::learn {

// Four hex strings (JSON numbers cannot hold 64 bits).
Json RngStateToJson(const Rng& rng);
// From extra["explore_rng"] when present (older checkpoints keep the seed's fresh stream).
// Throws semdp::Error (bad input) naming `path` for a malformed record.
void RestoreRngState(const Json& extra, const std::string& path, Rng* rng);

// The notices for resuming the checkpoint at `path` in this process, joined with "; " (empty:
// it continues exactly as it would have).
std::string ResumeNotices(const CheckpointInfo& info, const std::string& path);

}  // namespace semdp::learn
