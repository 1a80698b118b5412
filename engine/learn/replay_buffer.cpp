#include "engine/learn/replay_buffer.h"

#include <cmath>
#include <cstring>

#include "engine/core/files.h"
#include "engine/core/hash.h"

namespace semdp::learn {
namespace {

constexpr char kMagic[] = "SEMDPRPLY\n";
constexpr size_t kMagicLen = 10;
constexpr uint32_t kVersion = 1;

template <typename V>
void Append(std::string* out, const V& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(V));
}

void AppendColumns(std::string* out, const float* data, long long rows, int cols) {
  out->append(reinterpret_cast<const char*>(data), sizeof(float) * rows * cols);
}

}  // namespace

void ReplayBuffer::Save(const std::string& path, long long tag) const {
  std::string out(kMagic, kMagicLen);
  out.reserve(kMagicLen + 64 + sizeof(float) * size_t(2 * obs_dim_ + act_dim_ + 2) * size_);
  Append(&out, kVersion);
  for (int32_t v : {obs_dim_, act_dim_, capacity_, size_, next_index_}) Append(&out, v);
  Append(&out, static_cast<int64_t>(tag));
  // Column-major storage: the first `size_` columns are contiguous.
  AppendColumns(&out, obs_.data(), obs_dim_, size_);
  AppendColumns(&out, next_.data(), obs_dim_, size_);
  AppendColumns(&out, act_.data(), act_dim_, size_);
  AppendColumns(&out, rew_.data(), 1, size_);
  AppendColumns(&out, done_.data(), 1, size_);
  Append(&out, Fnv1a(out.data(), out.size()));
  WriteFileAtomic(path, out);
}

long long ReplayBuffer::Load(const std::string& path) {
  const std::string data = ReadUserFile(path, 16LL << 30);  // 1e6 transitions: about 0.6 GB
  if (data.size() < kMagicLen + 4 + 20 + 8 + 8 || std::memcmp(data.data(), kMagic, kMagicLen) != 0)
    ThrowBadInput(path + ": not a semdp replay buffer");
  uint64_t stored;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  if (Fnv1a(data.data(), data.size() - 8) != stored)
    ThrowBadInput(path + ": replay buffer is corrupt (hash mismatch)");
  size_t pos = kMagicLen;
  auto read = [&](void* dst, size_t n) {
    if (pos + n > data.size() - 8) ThrowBadInput(path + ": truncated replay buffer");
    std::memcpy(dst, data.data() + pos, n);
    pos += n;
  };
  uint32_t version;
  read(&version, 4);
  if (version != kVersion)
    ThrowBadInput(path + ": replay format version " + std::to_string(version) +
                  ", this build reads " + std::to_string(kVersion));
  int32_t obs_dim, act_dim, capacity, size, next_index;
  for (int32_t* v : {&obs_dim, &act_dim, &capacity, &size, &next_index}) read(v, 4);
  int64_t tag;
  read(&tag, 8);
  if (obs_dim != obs_dim_ || act_dim != act_dim_ || capacity != capacity_)
    ThrowBadInput(path + ": replay buffer holds observation " + std::to_string(obs_dim) +
                  ", action " + std::to_string(act_dim) + ", capacity " + std::to_string(capacity) +
                  "; this run has " + std::to_string(obs_dim_) + ", " + std::to_string(act_dim_) +
                  ", " + std::to_string(capacity_));
  if (size < 0 || size > capacity || next_index < 0 || next_index >= capacity ||
      (size < capacity && next_index != size))
    ThrowBadInput(path + ": replay buffer has inconsistent counters");
  const size_t floats = size_t(2 * obs_dim + act_dim + 2) * size_t(size);
  if (data.size() != pos + sizeof(float) * floats + 8)
    ThrowBadInput(path + ": replay buffer has the wrong length");
  // Check every value before touching the buffer, so a bad file leaves it as it was.
  for (size_t i = 0; i < floats; ++i) {
    float v;
    std::memcpy(&v, data.data() + pos + sizeof(float) * i, sizeof(float));
    if (!std::isfinite(v)) ThrowBadInput(path + ": replay buffer holds non-finite values");
  }
  read(obs_.data(), sizeof(float) * size_t(obs_dim) * size);
  read(next_.data(), sizeof(float) * size_t(obs_dim) * size);
  read(act_.data(), sizeof(float) * size_t(act_dim) * size);
  read(rew_.data(), sizeof(float) * size);
  read(done_.data(), sizeof(float) * size);
  size_ = size;
  next_index_ = next_index;
  return tag;
}

}  // namespace semdp::learn
