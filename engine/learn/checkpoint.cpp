#include "engine/learn/checkpoint.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/hash.h"
#include "engine/env/env.h"

namespace semdp::learn {
namespace {

constexpr char kMagic[] = "SEMDPCKPT\n";
constexpr size_t kMagicLen = 10;

// A header number as an integer within [lo, hi], else a one-line bad-input error naming it.
long long IntIn(const Json& j, const std::string& key, long long lo, long long hi) {
  if (!j.Has(key) || !j.Get(key).is_number())
    ThrowBadInput("checkpoint header: '" + key + "' is missing or not a number");
  long long v = 0;
  try {
    v = j.Get(key).AsInt64();
  } catch (const Error&) {
    ThrowBadInput("checkpoint header: '" + key + "' is not an integer");
  }
  if (v < lo || v > hi)
    ThrowBadInput("checkpoint header: '" + key + "' is " + std::to_string(v) +
                  ", outside its limits " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

double RealIn(const Json& j, const std::string& key, double lo, double hi) {
  if (!j.Has(key) || !j.Get(key).is_number())
    ThrowBadInput("checkpoint header: '" + key + "' is missing or not a number");
  const double v = j.Get(key).AsNumber();
  if (!(v >= lo && v <= hi))
    ThrowBadInput("checkpoint header: '" + key + "' is " + FormatNumber(v) +
                  ", outside its limits " + FormatNumber(lo) + ".." + FormatNumber(hi));
  return v;
}

template <typename V>
void Append(std::string* out, const V& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(V));
}

struct Reader {
  const std::string& data;
  size_t pos;
  const std::string& path;
  template <typename V>
  V Read() {
    if (pos + sizeof(V) > data.size()) ThrowBadInput(path + ": truncated checkpoint");
    V v;
    std::memcpy(&v, data.data() + pos, sizeof(V));
    pos += sizeof(V);
    return v;
  }
};

struct Parsed {
  Json header;
  size_t payload_pos = 0;
};

// Every header field against hard limits, before anything is allocated from it: the
// configuration, the method and environment, the counters, and tensor shapes whose sizes add
// up to exactly the payload that follows.
void ValidateHeader(const Json& h, size_t payload_bytes) {
  if (!h.is_object()) ThrowBadInput("checkpoint header is not a JSON object");
  if (IntIn(h, "format_version", 0, 1000) != kCheckpointVersion)
    ThrowBadInput("checkpoint header: format_version is not " + std::to_string(kCheckpointVersion));
  for (const char* key : {"env", "method"})
    if (!h.Has(key) || !h.Get(key).is_string())
      ThrowBadInput(std::string("checkpoint header: '") + key + "' is missing or not a string");
  const std::string method = h.Get("method").AsString();
  if (method != "semdp" && method != "sac" && method != "sac-lagrangian" && method != "follower")
    ThrowBadInput("checkpoint header: unknown method '" + method.substr(0, 40) + "'");
  ParseEnvName(h.Get("env").AsString());  // bad input for an unknown environment
  if (!h.Has("seed") || !h.Get("seed").is_number())
    ThrowBadInput("checkpoint header: 'seed' is missing or not a number");
  try {
    h.Get("seed").AsUint64();
  } catch (const Error&) {
    ThrowBadInput("checkpoint header: 'seed' is not an unsigned 64-bit integer");
  }
  for (const char* key : {"env_steps", "high_steps", "episodes"}) IntIn(h, key, 0, 1000000000000LL);
  const SacConfig c = SacConfigFromJson(h.Has("config") ? h.Get("config") : Json());
  (void)c;
  const long long scalars = IntIn(h, "scalars", 0, 64), counters = IntIn(h, "counters", 0, 64);
  if (!h.Has("tensors") || !h.Get("tensors").is_array() || h.Get("tensors").size() > 256)
    ThrowBadInput("checkpoint header: 'tensors' is not a list of at most 256 shapes");
  unsigned long long bytes = 8ULL * static_cast<unsigned long long>(scalars + counters);
  for (const Json& shape : h.Get("tensors").AsArray()) {
    if (!shape.is_array() || shape.size() != 2)
      ThrowBadInput("checkpoint header: a tensor shape is not [rows, cols]");
    long long dims[2];
    for (int d = 0; d < 2; ++d) {
      const Json& n = shape[d];
      if (!n.is_number()) ThrowBadInput("checkpoint header: a tensor shape is not numbers");
      try {
        dims[d] = n.AsInt64();
      } catch (const Error&) {
        ThrowBadInput("checkpoint header: a tensor dimension is not an integer");
      }
      if (dims[d] < 1 || dims[d] > kMaxTensorDim)
        ThrowBadInput("checkpoint header: a tensor dimension is outside 1.." +
                      std::to_string(kMaxTensorDim));
    }
    bytes += 4ULL * static_cast<unsigned long long>(dims[0] * dims[1]);
    if (bytes > payload_bytes) break;
  }
  if (bytes != payload_bytes)
    ThrowBadInput("checkpoint header: its tensors do not match the " +
                  std::to_string(payload_bytes) + " bytes that follow");
  if (!h.Has("extra") || !h.Get("extra").is_object())
    ThrowBadInput("checkpoint header: 'extra' is missing or not an object");
  if (h.Has("contents") &&
      (!h.Get("contents").is_string() || h.Get("contents").AsString() != "actor"))
    ThrowBadInput("checkpoint header: 'contents' is not \"actor\"");
}

Parsed Parse(const std::string& data, const std::string& path) {
  if (data.size() < kMagicLen + 12 + 8 || std::memcmp(data.data(), kMagic, kMagicLen) != 0)
    ThrowBadInput(path + ": not a semdp checkpoint");
  const uint64_t stored = [&] {
    uint64_t h;
    std::memcpy(&h, data.data() + data.size() - 8, 8);
    return h;
  }();
  if (Fnv1a(data.data(), data.size() - 8) != stored)
    ThrowBadInput(path + ": checkpoint is corrupt (hash mismatch)");
  Reader r{data, kMagicLen, path};
  const uint32_t version = r.Read<uint32_t>();
  if (version != kCheckpointVersion)
    ThrowBadInput(path + ": checkpoint format version " + std::to_string(version) +
                  ", this build reads " + std::to_string(kCheckpointVersion));
  const uint64_t len = r.Read<uint64_t>();
  if (r.pos + len > data.size() - 8) ThrowBadInput(path + ": truncated checkpoint header");
  Parsed p;
  try {
    p.header = Json::Parse(data.substr(r.pos, len));
    p.payload_pos = r.pos + len;
    ValidateHeader(p.header, data.size() - 8 - p.payload_pos);
  } catch (const Error& e) {
    ThrowBadInput(path + ": " + e.what());
  }
  return p;
}

}  // namespace

Json SacConfigToJson(const SacConfig& c) {
  Json j = Json::Object();
  j.Set("obs_dim", c.obs_dim)
      .Set("act_dim", c.act_dim)
      .Set("hidden", c.hidden)
      .Set("gamma", c.gamma)
      .Set("tau", c.tau)
      .Set("lr", c.lr)
      .Set("initial_alpha", c.initial_alpha)
      .Set("target_entropy", c.TargetEntropy())
      .Set("batch", c.batch)
      .Set("replay_capacity", c.replay_capacity)
      .Set("random_steps", c.random_steps);
  return j;
}

SacConfig SacConfigFromJson(const Json& j) {
  if (!j.is_object()) ThrowBadInput("checkpoint header: 'config' is not an object");
  SacConfig c;
  c.obs_dim = static_cast<int>(IntIn(j, "obs_dim", 1, kMaxObsDim));
  c.act_dim = static_cast<int>(IntIn(j, "act_dim", 1, kMaxActDim));
  c.hidden = static_cast<int>(IntIn(j, "hidden", 1, kMaxHidden));
  c.gamma = RealIn(j, "gamma", 0, 1);
  c.tau = RealIn(j, "tau", 0, 1);
  c.lr = RealIn(j, "lr", 0, 1);
  c.initial_alpha = RealIn(j, "initial_alpha", 0, 1e3);
  c.target_entropy = RealIn(j, "target_entropy", -1e3, 1e3);
  c.batch = static_cast<int>(IntIn(j, "batch", 1, kMaxBatch));
  c.replay_capacity = static_cast<int>(IntIn(j, "replay_capacity", 1, kMaxReplay));
  c.random_steps = static_cast<int>(IntIn(j, "random_steps", 0, 2000000000));
  return c;
}

namespace {

struct AgentState {
  std::vector<Mat<float>*> mats;
  std::vector<Vec<float>*> vecs;
  std::vector<double*> scalars;
  std::vector<long long*> counters;
};

AgentState StateOf(SacAgent* agent, CheckpointContents contents) {
  if (contents == CheckpointContents::kActor)
    return {agent->ActorMatrices(), agent->ActorVectors(), {}, {}};
  return {agent->StateMatrices(), agent->StateVectors(), agent->StateScalars(),
          agent->StateCounters()};
}

}  // namespace

void SaveCheckpoint(const std::string& path, SacAgent* agent, const CheckpointInfo& info,
                    CheckpointContents contents) {
  const AgentState st = StateOf(agent, contents);
  const std::vector<Mat<float>*>& mats = st.mats;
  const std::vector<Vec<float>*>& vecs = st.vecs;
  const std::vector<double*>& scalars = st.scalars;
  const std::vector<long long*>& counters = st.counters;
  Json shapes = Json::Array();
  for (const Mat<float>* m : mats)
    shapes.Push(Json(std::vector<double>{double(m->rows()), double(m->cols())}));
  for (const Vec<float>* v : vecs) shapes.Push(Json(std::vector<double>{double(v->size()), 1.0}));
  Json h = Json::Object();
  h.Set("format_version", static_cast<int>(kCheckpointVersion))
      .Set("env", info.env)
      .Set("method", info.method)
      .Set("seed", static_cast<unsigned long long>(info.seed))
      .Set("env_steps", info.env_steps)
      .Set("high_steps", info.high_steps)
      .Set("episodes", info.episodes)
      .Set("updates", agent->updates())
      .Set("config", SacConfigToJson(agent->config()))
      .Set("tensors", shapes)
      .Set("scalars", static_cast<int>(scalars.size()))
      .Set("counters", static_cast<int>(counters.size()))
      .Set("extra", Json(info.extra).Set("physics", kPhysicsId));
  if (contents == CheckpointContents::kActor) h.Set("contents", "actor");
  const std::string header = h.Dump();
  std::string out(kMagic, kMagicLen);
  Append(&out, kCheckpointVersion);
  Append(&out, static_cast<uint64_t>(header.size()));
  out += header;
  for (const Mat<float>* m : mats)
    out.append(reinterpret_cast<const char*>(m->data()), sizeof(float) * m->size());
  for (const Vec<float>* v : vecs)
    out.append(reinterpret_cast<const char*>(v->data()), sizeof(float) * v->size());
  for (const double* s : scalars) Append(&out, *s);
  for (const long long* c : counters) Append(&out, static_cast<int64_t>(*c));
  Append(&out, Fnv1a(out.data(), out.size()));
  WriteFileAtomic(path, out);
}

Json ReadCheckpointHeader(const std::string& path) {
  const std::string data = ReadUserFile(path);
  return Parse(data, path).header;
}

CheckpointInfo LoadCheckpoint(const std::string& path, SacAgent* agent) {
  const std::string data = ReadUserFile(path);
  const Parsed p = Parse(data, path);
  const Json& h = p.header;
  const SacConfig file_cfg = SacConfigFromJson(h.Get("config"));
  const SacConfig& c = agent->config();
  if (file_cfg.obs_dim != c.obs_dim || file_cfg.act_dim != c.act_dim || file_cfg.hidden != c.hidden)
    ThrowBadInput(path + ": checkpoint is for observation " + std::to_string(file_cfg.obs_dim) +
                  ", action " + std::to_string(file_cfg.act_dim) + ", hidden " +
                  std::to_string(file_cfg.hidden) + "; this run has " + std::to_string(c.obs_dim) +
                  ", " + std::to_string(c.act_dim) + ", " + std::to_string(c.hidden));
  const bool actor_only = h.Has("contents") && h.Get("contents").AsString() == "actor";
  const AgentState st =
      StateOf(agent, actor_only ? CheckpointContents::kActor : CheckpointContents::kFull);
  const std::vector<Mat<float>*>& mats = st.mats;
  const std::vector<Vec<float>*>& vecs = st.vecs;
  const std::vector<double*>& scalars = st.scalars;
  const std::vector<long long*>& counters = st.counters;
  const std::vector<Json>& shapes = h.Get("tensors").AsArray();
  if (shapes.size() != mats.size() + vecs.size() ||
      static_cast<size_t>(h.Get("scalars").AsInt64()) != scalars.size() ||
      static_cast<size_t>(h.Get("counters").AsInt64()) != counters.size())
    ThrowBadInput(path + ": checkpoint holds a different set of tensors");
  Reader r{data, p.payload_pos, path};
  size_t k = 0;
  auto read_floats = [&](float* dst, long long n, long long rows, long long cols) {
    const auto& s = shapes[k++].AsArray();
    if (s[0].AsInt64() != rows || s[1].AsInt64() != cols)
      ThrowBadInput(path + ": tensor " + std::to_string(k - 1) + " has the wrong shape");
    for (long long i = 0; i < n; ++i) dst[i] = r.Read<float>();
  };
  for (Mat<float>* m : mats) read_floats(m->data(), m->size(), m->rows(), m->cols());
  for (Vec<float>* v : vecs) read_floats(v->data(), v->size(), v->size(), 1);
  for (double* s : scalars) {
    *s = r.Read<double>();
    if (!std::isfinite(*s)) ThrowBadInput(path + ": checkpoint holds a non-finite scalar");
  }
  for (long long* c2 : counters) *c2 = r.Read<int64_t>();
  if (r.pos != data.size() - 8) ThrowBadInput(path + ": checkpoint has trailing data");
  for (const Mat<float>* m : mats)
    if (!m->allFinite()) ThrowBadInput(path + ": checkpoint holds non-finite weights");
  for (const Vec<float>* v : vecs)
    if (!v->allFinite()) ThrowBadInput(path + ": checkpoint holds non-finite weights");
  CheckpointInfo info;
  info.actor_only = actor_only;
  info.env = h.Get("env").AsString();
  info.method = h.Get("method").AsString();
  info.seed = h.Get("seed").AsUint64();
  info.env_steps = h.Get("env_steps").AsInt64();
  info.high_steps = h.Get("high_steps").AsInt64();
  info.episodes = h.Get("episodes").AsInt64();
  info.extra = h.Get("extra");
  return info;
}

std::string CheckpointPhysics(const Json& header) {
  if (!header.Has("extra") || !header.Get("extra").Has("physics")) return "";
  return header.Get("extra").Get("physics").AsString();
}

std::string OtherPhysicsNote(const std::string& path) {
  return OtherPhysicsNote(path, ReadCheckpointHeader(path));
}

std::string OtherPhysicsNote(const std::string& path, const Json& header) {
  const std::string physics = CheckpointPhysics(header);
  if (physics == kPhysicsId) return "";
  return path + " was trained on " +
         (physics.empty() ? std::string("the arenas before the faithful Safety Gym models")
                          : "physics '" + physics + "'") +
         ", not this build's '" + kPhysicsId + "': it will not act as it did in training";
}

std::string FindRecordedFollower(const std::string& recorded) {
  namespace fs = std::filesystem;
  if (recorded.empty()) return "";
  const fs::path p(recorded);
  for (const fs::path& candidate :
       {p, fs::path(ProjectRoot()) / p, fs::path(AssetPath("policies")) / p.filename()})
    if (fs::is_regular_file(candidate)) return candidate.string();
  return "";
}

LoadedActor LoadActor(const std::string& path, const Json& header, uint64_t seed) {
  LoadedActor a;
  a.agent = std::make_unique<SacAgent>(SacConfigFromJson(header.Get("config")), seed);
  a.info = LoadCheckpoint(path, a.agent.get());
  return a;
}

std::string CheckpointLabel(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path().filename() / p.filename()).string();
}

std::string PolicyMethodOf(const Json* header) {
  return header != nullptr ? header->Get("method").AsString() : "semdp";
}

void RequireTrainedPolicy(const std::string& path, const Json& header) {
  const std::string method = header.Get("method").AsString();
  if (!IsSemdpMethod(method) && !IsBaselineMethod(method))
    ThrowBadInput(path + " is a " + method +
                  " checkpoint, not a policy of semdp train (semdp, sac, sac-lagrangian)");
}

bool IsSemdpMethod(const std::string& method) {
  return method == "semdp";
}

bool IsBaselineMethod(const std::string& method) {
  return method == "sac" || method == "sac-lagrangian";
}

RecordedFollower RecordedFollowerOf(const Json& header) {
  RecordedFollower f;
  if (!header.Has("extra") || !header.Get("extra").Has("follower")) return f;
  f.recorded = true;
  f.name = header.Get("extra").Get("follower").AsString();
  f.analytic = f.name == "analytic";
  if (!f.analytic) f.found = FindRecordedFollower(f.name);
  return f;
}

std::string RecordedFollowerPath(const RecordedFollower& f, const std::string& policy,
                                 const std::string& override_hint) {
  if (!f.recorded || f.analytic) return "";
  if (f.found.empty())
    ThrowBadInput(policy + " was trained with follower " + f.name +
                  ", which is not here (nor in assets/policies): pass " + override_hint);
  return f.found;
}

}  // namespace semdp::learn
