#include "engine/learn/resume_state.h"

#include <cstdio>
#include <cstdlib>

#include "engine/core/error.h"
#include "engine/env/env.h"
#include "engine/learn/gemm.h"

namespace semdp::learn {

Json RngStateToJson(const Rng& rng) {
  Json a = Json::Array();
  for (int i = 0; i < 4; ++i) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng.state()[i]));
    a.Push(Json(std::string(buf)));
  }
  return a;
}

void RestoreRngState(const Json& extra, const std::string& path, Rng* rng) {
  if (!extra.Has("explore_rng")) return;
  const std::vector<Json>& a = extra.Get("explore_rng").AsArray();
  if (a.size() != 4) ThrowBadInput(path + ": explore_rng needs 4 words");
  for (int i = 0; i < 4; ++i) {
    const std::string& h = a[i].AsString();
    char* end = nullptr;
    const unsigned long long v = std::strtoull(h.c_str(), &end, 16);
    if (h.size() != 16 || *end != '\0')
      ThrowBadInput(path + ": malformed explore_rng word '" + h + "'");
    rng->state()[i] = v;
  }
}

std::string ResumeNotices(const CheckpointInfo& info, const std::string& path) {
  std::string notice;
  auto add = [&](const std::string& text) { notice += (notice.empty() ? "" : "; ") + text; };
  const Json& extra = info.extra;
  if (extra.Has("blas_core") && extra.Get("blas_core").AsString() != BlasKernels())
    add("the run so far used OpenBLAS's " + extra.Get("blas_core").AsString() +
        " kernels, this process has " + BlasKernels() +
        " (OPENBLAS_CORETYPE): it continues, but not bit for bit as it would have");
  // A run continues on this build's dynamics; say so when the file does not vouch for them.
  const std::string physics = extra.Has("physics") ? extra.Get("physics").AsString() : "";
  if (physics != kPhysicsId)
    add("the run so far " +
        (physics.empty() ? std::string("has no physics record (written before semdp kept one)")
                         : "was on physics '" + physics + "'") +
        "; it continues on '" + kPhysicsId + "'");
  // semdp before session 10 stored a high-level step's transition before that step's update.
  const std::string order = extra.Has("update_order") ? extra.Get("update_order").AsString() : "";
  if (IsSemdpMethod(info.method) && order != kSemdpUpdateOrder)
    add("the run so far stored each high-level transition before that step's update (an older "
        "semdp); it continues with the update first (" +
        std::string(kSemdpUpdateOrder) + "), so not bit for bit as it would have");
  if (extra.Has("mid_episode") && extra.Get("mid_episode").AsBool())
    add(path + " was written in the middle of episode " + std::to_string(info.episodes) +
        ": that episode starts again");
  return notice;
}

}  // namespace semdp::learn
