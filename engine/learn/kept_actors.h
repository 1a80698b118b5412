// The actors a training run keeps at its checkpoints (DIR/actors/actor_STEPS.bin, see
// `semdp train`), found and thinned for an evaluation across training.
#pragma once
#include <string>
#include <vector>

#include "engine/core/json.h"

namespace semdp::learn {

struct KeptActor {
  std::string path;
  long long env_steps = 0;  // from the file's header, not its name
  std::string method;       // the header's training method ("semdp", "sac", ...)
  Json header;              // ReadCheckpointHeader(path), read once for all who need it
};

// Every actor_*.bin in `dir`, by env steps (ascending). Each header is read and checked
// (ReadCheckpointHeader). Throws semdp::Error (bad input) for a missing directory, one without
// actors, a file that is not a checkpoint, or two actors of different environments or methods.
std::vector<KeptActor> ListKeptActors(const std::string& dir);

// `every` <= 0: all of them. Else, for each multiple k * every (k >= 1), the first actor at or
// past it and before the next multiple, and always the last actor (the run's end). Sorted input.
std::vector<KeptActor> ThinKeptActors(const std::vector<KeptActor>& actors, long long every);

}  // namespace semdp::learn
