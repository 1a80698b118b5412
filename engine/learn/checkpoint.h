// SAC checkpoints: a versioned binary file with a JSON header.
//
//   "SEMDPCKPT\n"                      magic (10 bytes)
//   uint32 version (= kCheckpointVersion), uint64 header length
//   header: JSON {format_version, env, method, seed, env_steps, high_steps, episodes,
//                 config {...}, tensors [[rows, cols], ...], scalars, counters, extra {...}}
//   payload: every tensor as float32 column-major, then scalars as float64, counters as int64
//   uint64 FNV-1a hash of everything before it
//
// Written atomically. Loading checks the magic, version, hash, sizes and the configuration, and
// says which one failed. The replay buffer is not in here (1e6 transitions are 0.6 GB, and a
// shipped policy does not need it): the trainer saves it beside, see ReplayBuffer::Save.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "engine/core/json.h"
#include "engine/learn/sac.h"

namespace semdp::learn {

constexpr uint32_t kCheckpointVersion = 1;

// Hard limits a checkpoint header is checked against before anything is allocated from it.
constexpr long long kMaxObsDim = 1024, kMaxActDim = 64, kMaxHidden = 4096, kMaxBatch = 65536;
constexpr long long kMaxReplay = 20000000, kMaxTensorDim = 1 << 20;

// A training checkpoint holds everything a resumed run needs; an exported policy (header
// "contents": "actor") only the actor, which is all that acting needs.
enum class CheckpointContents { kFull, kActor };

struct CheckpointInfo {
  std::string env, method;
  bool actor_only = false;
  uint64_t seed = 0;
  long long env_steps = 0, high_steps = 0, episodes = 0;
  Json extra = Json::Object();  // trainer state (e.g. the Lagrange multiplier)
};

Json SacConfigToJson(const SacConfig& c);
SacConfig SacConfigFromJson(const Json& j);  // throws on missing fields

void SaveCheckpoint(const std::string& path, SacAgent* agent, const CheckpointInfo& info,
                    CheckpointContents contents = CheckpointContents::kFull);

// Reads only the header (to build the agent before loading its weights), validated against the
// limits above. Throws semdp::Error (bad input) for anything out of bounds.
Json ReadCheckpointHeader(const std::string& path);

// The dynamics a checkpoint was trained on: its extra.physics, or "" for checkpoints written
// before semdp recorded it (those learned the arenas before issue 12's faithful models).
std::string CheckpointPhysics(const Json& header);
// "" when the checkpoint was trained on this build's physics, else a one-line note saying so.
std::string OtherPhysicsNote(const std::string& path);
// The same for a header already read (ReadCheckpointHeader(path)).
std::string OtherPhysicsNote(const std::string& path, const Json& header);

// A follower path recorded in a high-level checkpoint (extra.follower) as a file that exists
// here: as recorded, under the project root, or by its file name in assets/policies; "" if none.
std::string FindRecordedFollower(const std::string& recorded);

// Whether a checkpoint of training method `method` (its header's) is an SE-MDP policy: its
// subgoals go through the planner and a follower. The baselines (sac, sac-lagrangian) act on the
// env's raw actions.
bool IsSemdpMethod(const std::string& method);
// Whether it is a baseline's (sac, sac-lagrangian): an actor on the env's raw actions. A
// follower's checkpoint is neither.
bool IsBaselineMethod(const std::string& method);

// The follower a high-level checkpoint was trained with, read from its header (extra.follower).
struct RecordedFollower {
  bool recorded = false;  // the header names one (checkpoints of other methods do not)
  bool analytic = false;  // recorded as "analytic"
  std::string name;       // as recorded
  std::string found;      // FindRecordedFollower(name); "" for the analytic one or when not here
};
RecordedFollower RecordedFollowerOf(const Json& header);
// The follower file to drive `policy` with: "" for the analytic follower (or none recorded), else
// the file found here. Throws semdp::Error (bad input) when the recorded file is not here; the
// message ends with `override_hint` (how the caller names another follower, e.g. "--follower
// PATH").
std::string RecordedFollowerPath(const RecordedFollower& f, const std::string& policy,
                                 const std::string& override_hint);

// Loads into `agent`, whose config must match the file's (an exported policy: the actor only,
// the rest of `agent` is left as it was; info.actor_only says so). Throws semdp::Error (bad input)
// for a missing, truncated, corrupt or mismatched file.
CheckpointInfo LoadCheckpoint(const std::string& path, SacAgent* agent);

// A trained actor as every reader of one builds it: a SacAgent made from the header's config
// (`header` is the file's, read by the caller; its rng seeded with `seed`), then the file's
// networks loaded into it.
struct LoadedActor {
  std::unique_ptr<SacAgent> agent;
  CheckpointInfo info;
};
LoadedActor LoadActor(const std::string& path, const Json& header, uint64_t seed = 0);

// How pictures and sidecars name a checkpoint: its folder and file, "actors/actor_0002000000.bin".
std::string CheckpointLabel(const std::string& path);

// The training method of a high-level policy: its checkpoint header's, or "semdp" for the
// built-in scripted and random subgoals (`header` null), which drive the SE-MDP loop.
std::string PolicyMethodOf(const Json* header);

// Throws semdp::Error (bad input) unless `header` (the file at `path`'s) is a policy that
// `semdp train` made: an SE-MDP policy or a baseline. A follower's checkpoint is neither.
void RequireTrainedPolicy(const std::string& path, const Json& header);

}  // namespace semdp::learn
