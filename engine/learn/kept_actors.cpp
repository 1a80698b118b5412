#include "engine/learn/kept_actors.h"

#include <algorithm>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"

namespace semdp::learn {

std::vector<KeptActor> ListKeptActors(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) ThrowBadInput("--checkpoints: no such directory '" + dir + "'");
  std::vector<KeptActor> actors;
  std::string env, method;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("actor_", 0) != 0 || e.path().extension() != ".bin") continue;
    if (!e.is_regular_file(ec)) ThrowBadInput("--checkpoints: not a regular file: " + name);
    const Json h = ReadCheckpointHeader(e.path().string());
    const std::string this_env = h.Get("env").AsString();
    if (!env.empty() && this_env != env)
      ThrowBadInput("--checkpoints: " + name + " is a " + this_env + " actor, the others " + env);
    env = this_env;
    // The evaluation's settings and follower follow the method, so one folder is one method's.
    const std::string this_method = h.Get("method").AsString();
    if (!method.empty() && this_method != method)
      ThrowBadInput("--checkpoints: " + name + " is a " + this_method + " actor, the others " +
                    method);
    method = this_method;
    actors.push_back(
        {e.path().string(), static_cast<long long>(h.Get("env_steps").AsNumber()), this_method, h});
  }
  if (ec) ThrowBadInput("--checkpoints: cannot read '" + dir + "': " + ec.message());
  if (actors.empty()) ThrowBadInput("--checkpoints: no actor_*.bin in '" + dir + "'");
  std::sort(actors.begin(), actors.end(), [](const KeptActor& a, const KeptActor& b) {
    return a.env_steps != b.env_steps ? a.env_steps < b.env_steps : a.path < b.path;
  });
  return actors;
}

std::vector<KeptActor> ThinKeptActors(const std::vector<KeptActor>& actors, long long every) {
  if (every <= 0 || actors.empty()) return actors;
  std::vector<KeptActor> kept;
  long long taken = 0;  // the last multiple that has its actor
  for (size_t i = 0; i < actors.size(); ++i) {
    const long long k = actors[i].env_steps / every;
    const bool last = i + 1 == actors.size();
    if ((k >= 1 && k > taken) || last) kept.push_back(actors[i]);
    if (k >= 1) taken = std::max(taken, k);
  }
  return kept;
}

}  // namespace semdp::learn
