#include "engine/learn/checkpoint.h"

#include <cstring>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/hash.h"
#include "engine/env/env.h"

namespace semdp::learn {
namespace {

constexpr char kMagic[] = "SEMDPCKPT\n";
constexpr size_t kMagicLen = 10;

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
  p.header = Json::Parse(data.substr(r.pos, len));
  p.payload_pos = r.pos + len;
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
  SacConfig c;
  c.obs_dim = static_cast<int>(j.Get("obs_dim").AsNumber());
  c.act_dim = static_cast<int>(j.Get("act_dim").AsNumber());
  c.hidden = static_cast<int>(j.Get("hidden").AsNumber());
  c.gamma = j.Get("gamma").AsNumber();
  c.tau = j.Get("tau").AsNumber();
  c.lr = j.Get("lr").AsNumber();
  c.initial_alpha = j.Get("initial_alpha").AsNumber();
  c.target_entropy = j.Get("target_entropy").AsNumber();
  c.batch = static_cast<int>(j.Get("batch").AsNumber());
  c.replay_capacity = static_cast<int>(j.Get("replay_capacity").AsNumber());
  c.random_steps = static_cast<int>(j.Get("random_steps").AsNumber());
  return c;
}

void SaveCheckpoint(const std::string& path, SacAgent* agent, const CheckpointInfo& info) {
  const std::vector<Mat<float>*> mats = agent->StateMatrices();
  const std::vector<Vec<float>*> vecs = agent->StateVectors();
  const std::vector<double*> scalars = agent->StateScalars();
  const std::vector<long long*> counters = agent->StateCounters();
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
  const std::string data = ReadFile(path);
  return Parse(data, path).header;
}

CheckpointInfo LoadCheckpoint(const std::string& path, SacAgent* agent) {
  const std::string data = ReadFile(path);
  const Parsed p = Parse(data, path);
  const Json& h = p.header;
  const SacConfig file_cfg = SacConfigFromJson(h.Get("config"));
  const SacConfig& c = agent->config();
  if (file_cfg.obs_dim != c.obs_dim || file_cfg.act_dim != c.act_dim || file_cfg.hidden != c.hidden)
    ThrowBadInput(path + ": checkpoint is for observation " + std::to_string(file_cfg.obs_dim) +
                  ", action " + std::to_string(file_cfg.act_dim) + ", hidden " +
                  std::to_string(file_cfg.hidden) + "; this run has " + std::to_string(c.obs_dim) +
                  ", " + std::to_string(c.act_dim) + ", " + std::to_string(c.hidden));
  const std::vector<Mat<float>*> mats = agent->StateMatrices();
  const std::vector<Vec<float>*> vecs = agent->StateVectors();
  const std::vector<double*> scalars = agent->StateScalars();
  const std::vector<long long*> counters = agent->StateCounters();
  const std::vector<Json>& shapes = h.Get("tensors").AsArray();
  if (shapes.size() != mats.size() + vecs.size() ||
      static_cast<size_t>(h.Get("scalars").AsNumber()) != scalars.size() ||
      static_cast<size_t>(h.Get("counters").AsNumber()) != counters.size())
    ThrowBadInput(path + ": checkpoint holds a different set of tensors");
  Reader r{data, p.payload_pos, path};
  size_t k = 0;
  auto read_floats = [&](float* dst, long long n, long long rows, long long cols) {
    const auto& s = shapes[k++].AsArray();
    if (static_cast<long long>(s[0].AsNumber()) != rows ||
        static_cast<long long>(s[1].AsNumber()) != cols)
      ThrowBadInput(path + ": tensor " + std::to_string(k - 1) + " has the wrong shape");
    for (long long i = 0; i < n; ++i) dst[i] = r.Read<float>();
  };
  for (Mat<float>* m : mats) read_floats(m->data(), m->size(), m->rows(), m->cols());
  for (Vec<float>* v : vecs) read_floats(v->data(), v->size(), v->size(), 1);
  for (double* s : scalars) *s = r.Read<double>();
  for (long long* c2 : counters) *c2 = r.Read<int64_t>();
  if (r.pos != data.size() - 8) ThrowBadInput(path + ": checkpoint has trailing data");
  for (const Mat<float>* m : mats)
    if (!m->allFinite()) ThrowBadInput(path + ": checkpoint holds non-finite weights");
  for (const Vec<float>* v : vecs)
    if (!v->allFinite()) ThrowBadInput(path + ": checkpoint holds non-finite weights");
  CheckpointInfo info;
  info.env = h.Get("env").AsString();
  info.method = h.Get("method").AsString();
  info.seed = static_cast<uint64_t>(h.Get("seed").AsNumber());
  info.env_steps = static_cast<long long>(h.Get("env_steps").AsNumber());
  info.high_steps = static_cast<long long>(h.Get("high_steps").AsNumber());
  info.episodes = static_cast<long long>(h.Get("episodes").AsNumber());
  info.extra = h.Get("extra");
  return info;
}

std::string CheckpointPhysics(const Json& header) {
  if (!header.Has("extra") || !header.Get("extra").Has("physics")) return "";
  return header.Get("extra").Get("physics").AsString();
}

std::string OtherPhysicsNote(const std::string& path) {
  const std::string physics = CheckpointPhysics(ReadCheckpointHeader(path));
  if (physics == kPhysicsId) return "";
  return path + " was trained on " +
         (physics.empty() ? std::string("the arenas before the faithful Safety Gym models")
                          : "physics '" + physics + "'") +
         ", not this build's '" + kPhysicsId + "': it will not act as it did in training";
}

}  // namespace semdp::learn
